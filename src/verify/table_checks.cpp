// The atmosphere, geodesy and Beard & McLain checks of `uavdyn verify` (uavdyn/verify/table_checks.hpp).

#include "uavdyn/verify/table_checks.hpp"

#include <fmt/format.h>

#include <cmath>
#include <functional>
#include <map>
#include <set>

#include "uavdyn/assembly/build_model.hpp"
#include "uavdyn/core/error.hpp"
#include "uavdyn/dynamics/model.hpp"
#include "uavdyn/env/atmosphere.hpp"
#include "uavdyn/forces/propulsion.hpp"
#include "uavdyn/frames/geodetic.hpp"
#include "uavdyn/io/airframe_path.hpp"
#include "uavdyn/io/scenario.hpp"
#include "uavdyn/math/quaternion.hpp"
#include "uavdyn/math/types.hpp"
#include "verify/internal/csv_table.hpp"
#include "verify/internal/fold.hpp"

namespace uavdyn {

namespace {

using verify_detail::CsvTable;
using verify_detail::fold;
using verify_detail::read_csv_table;

/// Runs `body` on a fresh result named `id`; a ConfigError (a digest that cannot be read) becomes
/// the result's error.
CheckResult run_guarded(const std::string& id, const std::string& reference,
                        const std::function<void(CheckResult&)>& body) {
  CheckResult r;
  r.id = id;
  r.reference = reference;
  try {
    body(r);
  } catch (const ConfigError& e) {
    r.error = e.what();
  }
  return r;
}

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) {
    s.pop_back();
  }
  const std::size_t first = s.find_first_not_of(" \t");
  return first == std::string::npos ? std::string() : s.substr(first);
}

/// The unit of the last printed digit of "288.1", "1.013E+5" or "18.51".
double last_digit_unit(const std::string& text) {
  std::string mantissa = text;
  int exponent = 0;
  const auto e = text.find_first_of("eE");
  if (e != std::string::npos) {
    mantissa = text.substr(0, e);
    exponent = std::atoi(text.c_str() + e + 1);
  }
  const auto dot = mantissa.find('.');
  const int decimals = dot == std::string::npos ? 0 : static_cast<int>(mantissa.size() - dot - 1);
  return std::pow(10.0, exponent - decimals);
}

/// Earth radius of the PDAS program (m): REARTH = 6369.0 km in Carmichael's Atmosphere routine.
constexpr double kPdasEarthRadius = 6369000.0;

}  // namespace

CheckResult check_us1976_atmosphere(const VerifyData& data) {
  return run_guarded(
      "atmosphere.us1976_pdas", "U.S. Standard Atmosphere 1976, PDAS table (R. L. Carmichael)", [&](CheckResult& r) {
        const CsvTable t = read_csv_table(data.reference("us_standard_atmosphere_1976.csv"));
        using Get = double (*)(const AtmosphereState&);
        // sigma and delta with the table's own sea-level values; theta is T_M / T0.
        const std::vector<std::pair<std::string, Get>> columns = {
            {"sigma_rho_ratio", [](const AtmosphereState& s) { return s.density / 1.225; }},
            {"delta_p_ratio", [](const AtmosphereState& s) { return s.pressure / kUs1976P0; }},
            {"theta_T_ratio", [](const AtmosphereState& s) { return s.molecular_scale_temperature / kUs1976T0; }},
            {"T_K", [](const AtmosphereState& s) { return s.temperature; }},
            {"p_Pa", [](const AtmosphereState& s) { return s.pressure; }},
            {"rho_kg_m3", [](const AtmosphereState& s) { return s.density; }},
            {"a_m_s", [](const AtmosphereState& s) { return s.speed_of_sound; }},
            {"mu_1e-6_kg_m_s", [](const AtmosphereState& s) { return s.dynamic_viscosity * 1e6; }},
            {"nu_m2_s", [](const AtmosphereState& s) { return s.kinematic_viscosity; }},
        };
        const std::size_t zcol = t.column("z_geometric_km");
        std::vector<std::size_t> cols;
        for (const auto& c : columns) {
          cols.push_back(t.column(c.first));
        }
        const Us1976Atmosphere atm;
        for (const CsvTable::Row& row : t.rows) {
          const double z = t.number(row, zcol) * 1000.0;
          if (!(z >= kUs1976MinAltitude && z <= kUs1976MaxAltitude)) {
            throw ConfigError(fmt::format("{}:{}: z_geometric_km = {}: must be in [-5, 86]", t.file, row.line, z / 1e3));
          }
          if (z >= kUs1976MaxAltitude) {
            continue;  // past the model's end at PDAS's geopotential altitude (see the header)
          }
          const AtmosphereState s =
              atm.calc(calc_geometric_altitude(kPdasEarthRadius * z / (kPdasEarthRadius + z)));
          for (std::size_t i = 0; i < columns.size(); ++i) {
            const double ref = t.number(row, cols[i]);
            const double unit = last_digit_unit(trimmed(t.text(row, cols[i])));
            const double units = std::abs(columns[i].second(s) - ref) / unit;
            fold(r, units, 1.0, [&] {
              return fmt::format("{} at {:g} km (units of the last digit, {:g})", columns[i].first, z / 1e3, unit);
            });
          }
        }
      });
}

CheckResult check_wgs84_geodesy(const VerifyData& data) {
  return run_guarded("geodesy.wgs84_geographiclib", "GeographicLib 2.1.2 CartConvert (C. F. F. Karney), WGS-84",
                     [&](CheckResult& r) {
                       constexpr double kPositionTol = 1e-8;  // m
                       constexpr double kAngleTol = 1e-12;    // deg
                       const CsvTable t = read_csv_table(data.reference("geodesy_wgs84_geographiclib.csv"));
                       const std::size_t c[6] = {t.column("lat_deg"), t.column("lon_deg"), t.column("h_m"),
                                                 t.column("x_m"),     t.column("y_m"),     t.column("z_m")};
                       for (const CsvTable::Row& row : t.rows) {
                         double v[6];
                         for (int i = 0; i < 6; ++i) {
                           v[i] = t.number(row, c[i]);
                         }
                         if (!(std::abs(v[0]) <= 90.0 && std::abs(v[1]) <= 180.0)) {
                           throw ConfigError(fmt::format("{}:{}: lat_deg = {}, lon_deg = {}: out of range", t.file,
                                                         row.line, v[0], v[1]));
                         }
                         const Geodetic geo{v[0] * kRadPerDeg, v[1] * kRadPerDeg, v[2]};
                         const Vec3 ref_E(v[3], v[4], v[5]);
                         const std::string where = fmt::format("({}, {}, {} m)", t.text(row, c[0]),
                                                               t.text(row, c[1]), t.text(row, c[2]));
                         fold(r, (calc_p_EoP_E(geo) - ref_E).norm(), kPositionTol,
                              [&] { return "ECEF position (m) of " + where; });
                         const Geodetic back = calc_geodetic(ref_E);
                         fold(r, std::abs(back.lat * kDegPerRad - v[0]), kAngleTol,
                              [&] { return "latitude (deg) of " + where; });
                         if (std::abs(v[0]) < 90.0) {
                           const double dlon = std::remainder(back.lon * kDegPerRad - v[1], 360.0);
                           fold(r, std::abs(dlon), kAngleTol, [&] { return "longitude (deg) of " + where; });
                         }
                         fold(r, std::abs(back.h - v[2]), kPositionTol, [&] { return "height (m) of " + where; });
                       }
                     });
}

namespace {

const char* const kStateNames[13] = {"pn", "pe", "pd", "u", "v", "w", "e0", "e1", "e2", "e3", "p", "q", "r"};

/// One case of the Beard & McLain digest, by name.
struct MavsimCase {
  std::map<std::string, double> values;
  const std::string* file = nullptr;
  double at(const std::string& name, const std::string& case_name) const {
    const auto it = values.find(name);
    if (it == values.end()) {
      throw ConfigError(fmt::format("{}: case '{}' has no value '{}'", *file, case_name, name));
    }
    return it->second;
  }
};

/// The check's scenario: the bundled airframe over mavsim's flat Earth, with the wind v_NA_N and
/// no actuator dynamics (mavsim has none; the file's limits do not bind at these deflections).
Scenario mavsim_scenario(const Vec3& wind_N) {
  Scenario s;
  s.vehicle = load_vehicle(resolve_airframe("aerosonde", ""));
  for (ActuatorParams& a : s.vehicle.controls.actuators) {
    a.time_constant = 0.0;
    a.rate_limit = ActuatorParams{}.rate_limit;
  }
  s.earth = EarthModel{};
  FlatGravityParams g;
  g.kind = FlatGravityKind::constant;
  g.g = 9.81;
  s.gravity = g;
  ConstantAtmosphereParams air;
  air.density = 1.2682;
  s.atmosphere = air;
  s.wind.steady_N = wind_N;
  return s;
}

void compare_mavsim_case(CheckResult& r, const std::string& name, const MavsimCase& c, bool wind) {
  StateVector x13(13);
  for (int i = 0; i < 13; ++i) {
    x13[i] = c.at(kStateNames[i], name);
  }
  const Quat q_NB = Quat(x13[6], x13[7], x13[8], x13[9]).normalized();
  const Mat3 R_NB = calc_R_from_q(q_NB);
  const Vec3 gust_B(c.at("gust_u", name), c.at("gust_v", name), c.at("gust_w", name));
  const Scenario scenario = mavsim_scenario(R_NB * gust_B);
  const Model model = build_model(scenario);
  if (model.state_count() != 13 || model.components().size() != 2) {
    throw ConfigError("the bundled aerosonde has other states or components than the Beard & McLain model");
  }
  const auto* prop = dynamic_cast<const MotorPropeller*>(model.components()[1].get());
  if (prop == nullptr) {
    throw ConfigError("the bundled aerosonde's propulsion unit is not a motor_propeller");
  }
  const Controls u{c.at("delta_e", name), c.at("delta_a", name), c.at("delta_r", name), c.at("delta_t", name), 0.0};
  const StateVector x = x13;
  const FlightCondition fc = model.calc_flight_condition(0.0, x, u);
  const Wrench total = model.calc_total_wrench(fc, u, x);
  const PropulsionOperatingPoint op = prop->calc_operating_point(fc, x);
  StateVector xdot = StateVector::Zero(13);
  model.calc_derivative(0.0, x, u, StepInputs{}, xdot);
  const Vec3 F = total.F_B + R_NB.transpose() * Vec3(0.0, 0.0, scenario.vehicle.mass.mass * 9.81);

  constexpr double kExact = 1e-10;         // see table_checks.hpp
  constexpr double kUnitQuaternion = 1e-6;  // the wind case's non-unit printed quaternion
  auto compare = [&](const std::string& quantity, double ours, double tolerance) {
    fold(r, std::abs(ours - c.at(quantity, name)), tolerance, [&] { return fmt::format("{} of {}", quantity, name); });
  };
  compare("T_p", op.thrust, kExact);
  compare("Q_p", op.torque, kExact);
  const double tol_forces = wind ? kUnitQuaternion : kExact;
  compare("fx", F.x(), tol_forces);
  compare("fz", F.z(), tol_forces);
  compare("My", total.M_B.y(), tol_forces);
  if (!wind) {
    compare("fy", F.y(), kExact);
    compare("Mx", total.M_B.x(), kExact);
    compare("Mz", total.M_B.z(), kExact);
  } else {
    compare("Va", fc.air.airspeed, kExact);
    compare("alpha", fc.air.alpha, kExact);
  }
  // beta enters v_dot, p_dot and r_dot (index 4, 10, 12): left out of the wind case.
  const std::set<int> beta_dependent = {4, 10, 12};
  for (int i = 0; i < 13; ++i) {
    if (wind && beta_dependent.count(i) > 0) {
      continue;
    }
    compare(std::string(kStateNames[i]) + "_dot", xdot[i], wind ? kUnitQuaternion : kExact);
  }
}

}  // namespace

CheckResult check_beard_mclain_chap4(const VerifyData& data) {
  return run_guarded("beard_mclain.mavsim_chap4", "Beard & McLain, mavsim_public a514cf1 chap4_check.py",
                     [&](CheckResult& r) {
                       const CsvTable t = read_csv_table(data.reference("beard_mclain_mavsim_chap4.csv"));
                       const std::size_t cc = t.column("case"), cn = t.column("name"), cv = t.column("value");
                       std::map<std::string, MavsimCase> cases;
                       for (const CsvTable::Row& row : t.rows) {
                         MavsimCase& c = cases[t.text(row, cc)];
                         c.file = &t.file;
                         if (!c.values.emplace(t.text(row, cn), t.number(row, cv)).second) {
                           throw ConfigError(fmt::format("{}:{}: {} of case {} given twice", t.file, row.line,
                                                         t.text(row, cn), t.text(row, cc)));
                         }
                       }
                       for (const char* name : {"case1", "wind"}) {
                         if (cases.count(name) == 0) {
                           throw ConfigError(fmt::format("{}: no case '{}'", t.file, name));
                         }
                         compare_mavsim_case(r, name, cases.at(name), std::string(name) == "wind");
                       }
                     });
}

}  // namespace uavdyn
