// The NESC check-cases that ship with uavdyn and their tolerances (uavdyn/verify/nesc.hpp).

#include <initializer_list>
#include <map>
#include <string>
#include <vector>

#include "uavdyn/verify/nesc.hpp"

namespace uavdyn {

namespace {

constexpr double kFt = 0.3048;                                     // m per ft (exact)
constexpr double kSlugPerFt3 = 14.5939029372 / (kFt * kFt * kFt);  // kg/m^3 per slug/ft^3
constexpr double kPsf = 4.4482216152605 / (kFt * kFt);             // Pa per lbf/ft^2
constexpr double kKnot = 1852.0 / 3600.0;                          // m/s per kt
constexpr double kLbf = 4.4482216152605;                           // N per lbf

const std::map<std::string, NescVariableRule>& ballistic_rules() {
  // Tolerances in NESC units, each with its reason.
  static const std::string kAltitude =
      "1e-3 ft = 0.3 mm: the tools print altitude to 1e-4..1e-7 ft; gravitation and GM differences between the "
      "tools already spread it by 2e-3 ft in 30 s";
  static const std::string kLatLon =
      "1e-9 deg = 0.1 mm on the Earth; several tools print 3-6 significant digits of tiny values";
  static const std::string kVelocity = "1e-4 ft/s: a thousandth of the Coriolis drift of the cannonballs";
  static const std::string kAttitude =
      "1e-3 deg of attitude and 1e-4 deg/s of rate: far below the tools' own disagreement where they disagree "
      "(degrees, in the tumbling cases) and at their printing precision elsewhere";
  static const std::string kGravity = "1e-6 ft/s^2 (3e-8 relative): J2 gravitation is a closed formula";
  static const std::string kAir =
      "2e-6 relative: the level at which the tools' own constants differ (one implies R = 287.05242, 2.3e-6 below "
      "the standard's, in both p / (rho T) and a^2 / T)";
  static const std::string kTemperature = "1e-4 degR: the tools print 4-7 decimals of a closed formula";
  static const std::string kAirspeed = "1e-3 kt: the tools print 3-6 decimals";
  static const std::map<std::string, NescVariableRule> rules = {
      {"altitudeMsl_ft", {"h_m", kFt, 1e-3, false, 0.0, kAltitude}},
      {"latitude_deg", {"lat_deg", 1.0, 1e-9, false, 0.0, kLatLon}},
      {"longitude_deg", {"lon_deg", 1.0, 1e-9, false, 0.0, kLatLon}},
      {"feVelocity_ft_s_X", {"v_north_mps", kFt, 1e-4, false, 0.0, kVelocity}},
      {"feVelocity_ft_s_Y", {"v_east_mps", kFt, 1e-4, false, 0.0, kVelocity}},
      {"feVelocity_ft_s_Z", {"v_down_mps", kFt, 1e-4, false, 0.0, kVelocity}},
      {"eulerAngle_deg_Roll", {"roll_deg", 1.0, 1e-3, true, 0.0, kAttitude}},
      {"eulerAngle_deg_Pitch", {"pitch_deg", 1.0, 1e-3, true, 0.0, kAttitude}},
      {"eulerAngle_deg_Yaw", {"yaw_deg", 1.0, 1e-3, true, 0.0, kAttitude}},
      {"bodyAngularRateWrtEi_deg_s_Roll", {"p_dps", 1.0, 1e-4, false, 0.0, kAttitude}},
      {"bodyAngularRateWrtEi_deg_s_Pitch", {"q_dps", 1.0, 1e-4, false, 0.0, kAttitude}},
      {"bodyAngularRateWrtEi_deg_s_Yaw", {"r_dps", 1.0, 1e-4, false, 0.0, kAttitude}},
      {"localGravity_ft_s2", {"gravity_mps2", kFt, 1e-6, false, 0.0, kGravity}},
      {"speedOfSound_ft_s", {"speed_of_sound_mps", kFt, 0.0, false, 2e-6, kAir}},
      {"airDensity_slug_ft3", {"density_kgpm3", kSlugPerFt3, 0.0, false, 2e-6, kAir}},
      {"ambientPressure_lbf_ft2", {"pressure_pa", kPsf, 0.0, false, 2e-6, kAir}},
      {"ambientTemperature_dgR", {"temperature_K", 5.0 / 9.0, 1e-4, false, 0.0, kTemperature}},
      {"mach", {"mach", 1.0, 0.0, false, 2e-6, kAir}},
      {"dynamicPressure_lbf_ft2", {"qbar_pa", kPsf, 0.0, false, 2e-6, kAir}},
      {"trueAirspeed_nmi_h", {"airspeed_mps", kKnot, 1e-3, false, 0.0, kAirspeed}},
  };
  return rules;
}

/// The F-16 cases: the ballistic rules where the tools agree to their printing precision, widened
/// to the effect of the 0.01 s RK4 step of the F-16's scenarios (found by halving the step), and
/// the aerodynamic loads and the climb rate, which only these cases log.
const std::map<std::string, NescVariableRule>& f16_rules() {
  static const std::string kStep =
      "the effect of the F-16 scenarios' 0.01 s RK4 step (found by halving it): 1e-2 ft of altitude, 1e-7 deg "
      "(1 cm) of position, 1e-3 ft/s of velocity";
  static const std::string kLoads =
      "0.1 lbf of force (5e-6 of the weight) and 1 ft lbf of moment: the tools print the loads to 0.01 lbf and "
      "agree to a few tenths where the flight is steady";
  static const std::string kClimb = "0.1 ft/min (1.7e-3 ft/s): the vertical velocity's tolerance, in ft/min";
  static const std::map<std::string, NescVariableRule> rules = [&] {
    std::map<std::string, NescVariableRule> r = ballistic_rules();
    r["altitudeMsl_ft"] = {"h_m", kFt, 1e-2, false, 0.0, kStep};
    r["latitude_deg"] = {"lat_deg", 1.0, 1e-7, false, 0.0, kStep};
    r["longitude_deg"] = {"lon_deg", 1.0, 1e-7, false, 0.0, kStep};
    r["feVelocity_ft_s_X"] = {"v_north_mps", kFt, 1e-3, false, 0.0, kStep};
    r["feVelocity_ft_s_Y"] = {"v_east_mps", kFt, 1e-3, false, 0.0, kStep};
    r["feVelocity_ft_s_Z"] = {"v_down_mps", kFt, 1e-3, false, 0.0, kStep};
    r["aero_bodyForce_lbf_X"] = {"Fx_aero_N", kLbf, 1e-1, false, 0.0, kLoads};
    r["aero_bodyForce_lbf_Y"] = {"Fy_aero_N", kLbf, 1e-1, false, 0.0, kLoads};
    r["aero_bodyForce_lbf_Z"] = {"Fz_aero_N", kLbf, 1e-1, false, 0.0, kLoads};
    r["aero_bodyMoment_ftlbf_L"] = {"Mx_aero_Nm", kLbf * kFt, 1.0, false, 0.0, kLoads};
    r["aero_bodyMoment_ftlbf_M"] = {"My_aero_Nm", kLbf * kFt, 1.0, false, 0.0, kLoads};
    r["aero_bodyMoment_ftlbf_N"] = {"Mz_aero_Nm", kLbf * kFt, 1.0, false, 0.0, kLoads};
    r["altitudeRateWrtMsl_ft_min"] = {"v_down_mps", -kFt / 60.0, 1e-1, false, 0.0, kClimb};
    return r;
  }();
  return rules;
}

/// Excuses of `variables` over the whole flight, for one reason.
std::vector<NescExcuse> whole_flight(std::initializer_list<const char*> variables, const std::string& why) {
  std::vector<NescExcuse> out;
  for (const char* v : variables) {
    out.push_back({v, 0, 1e9, why});
  }
  return out;
}

// The known differences of the closed-loop F-16 cases (13 to 16), each compared and reported with
// its worst excess (NescComparison::excused); the first two are explained, the third is not yet.
const std::vector<NescExcuse>& lateral_at_start() {
  static const std::string kWhy =
      "lateral start, explained: at t = 0 the tools log the loads of the first trim's surfaces (SAS and autopilot "
      "off: aileron and rudder 0), before their law's first output; uavdyn logs them after it, when the SAS has "
      "answered the body rates of the start (zero relative to the local NED, as sim 05's; at the pole, case 15, "
      "1.764 deg/s of yaw). With the lateral surfaces at zero, uavdyn's loads at t = 0 are sim 05's to 0.001 lbf "
      "and 0.01 ft lbf (tests/reference/test_nesc_f16.cpp); with the law's first output they are up to 216 lbf "
      "and 3,580 ft lbf (case 15) outside the envelope";
  static const std::vector<NescExcuse> e = {{"aero_bodyForce_lbf_Y", 0, 0, kWhy},
                                            {"aero_bodyMoment_ftlbf_L", 0, 0, kWhy},
                                            {"aero_bodyMoment_ftlbf_N", 0, 0, kWhy}};
  return e;
}
const std::vector<NescExcuse>& airspeed_hold() {
  static const std::string kWhy =
      "airspeed hold, explained: before any command each tool's flight leaves its own start (sim 05's true "
      "airspeed falls 0.0017 kt, 5e-6, in its first 0.2 s and its dynamic pressure 0.0028 lbf/ft^2; sim 04's "
      "dynamic pressure falls 0.13 lbf/ft^2; sim 02's airspeed rises), while uavdyn's starts at its law's "
      "equilibrium (the two-stage trim) and holds the start's airspeed, sim 05's at t = 0; uavdyn then stays "
      "above sim 05 by that fall, 0.0019 lbf/ft^2 (7e-6) of dynamic pressure, and the position along the path "
      "follows (2e-7 deg in 20 s; tests/reference/test_nesc_f16.cpp)";
  static const std::vector<NescExcuse> e =
      whole_flight({"dynamicPressure_lbf_ft2", "trueAirspeed_nmi_h", "mach", "feVelocity_ft_s_X", "feVelocity_ft_s_Y",
                    "airDensity_slug_ft3", "latitude_deg", "longitude_deg"},
                   kWhy);
  return e;
}
const std::vector<NescExcuse>& lateral_path() {
  static const std::string kWhy =
      "lateral path, unexplained: small differences of the lateral path (yaw 0.005-0.02 deg, position 1e-6 deg, "
      "climb rate 9 ft/min) that the step's effect does not cover; in 13p4 uavdyn measures the lateral deviation "
      "from a line in the tangent plane of the start, and the tools' definition is not known";
  static const std::vector<NescExcuse> e = whole_flight(
      {"eulerAngle_deg_Yaw", "eulerAngle_deg_Roll", "bodyAngularRateWrtEi_deg_s_Roll", "bodyAngularRateWrtEi_deg_s_Yaw",
       "latitude_deg", "longitude_deg", "altitudeRateWrtMsl_ft_min", "altitudeMsl_ft", "aero_body"},
      kWhy);
  return e;
}

/// A case of the spheres, bricks and cannonballs (1 to 10).
NescCase ballistic_case(const char* id, const char* scenario, const char* title) {
  return {id, scenario, std::string("nesc/") + id + "_samples.csv", title, NescRuleSet::ballistic, false, {}};
}

/// An F-16 case: its rules, the step's effect and the known differences of the closed loop.
NescCase f16_case(const char* id, const char* scenario, const char* title, bool closed_loop, bool lateral) {
  NescCase c{id, scenario, std::string("nesc/") + id + "_samples.csv", title, NescRuleSet::f16, closed_loop, {}};
  if (closed_loop) {
    for (const auto* list : {&lateral_at_start(), &airspeed_hold()}) {
      c.excuses.insert(c.excuses.end(), list->begin(), list->end());
    }
  }
  if (lateral) {
    c.excuses.insert(c.excuses.end(), lateral_path().begin(), lateral_path().end());
  }
  return c;
}

}  // namespace

const std::vector<NescCase>& nesc_cases() {
  static const std::vector<NescCase> cases = {
      ballistic_case("Atmos_01", "atmos_01_dropped_sphere.yaml", "dropped sphere, no drag"),
      ballistic_case("Atmos_02", "atmos_02_tumbling_brick_no_damping.yaml", "tumbling brick, no damping"),
      ballistic_case("Atmos_03", "atmos_03_tumbling_brick_damping.yaml", "tumbling brick, damping"),
      ballistic_case("Atmos_04", "atmos_04_dropped_sphere_round_nonrotating.yaml",
                     "dropped sphere, drag, round non-rotating Earth"),
      ballistic_case("Atmos_05", "atmos_05_dropped_sphere_round_rotating.yaml",
                     "dropped sphere, drag, round rotating Earth"),
      ballistic_case("Atmos_06", "atmos_06_dropped_sphere_ellipsoidal.yaml",
                     "dropped sphere, drag, WGS-84 rotating Earth"),
      ballistic_case("Atmos_07", "atmos_07_dropped_sphere_steady_wind.yaml", "dropped sphere, steady wind"),
      ballistic_case("Atmos_08", "atmos_08_dropped_sphere_wind_shear.yaml", "dropped sphere, wind shear"),
      ballistic_case("Atmos_09", "atmos_09_eastward_cannonball.yaml", "eastward cannonball"),
      ballistic_case("Atmos_10", "atmos_10_northward_cannonball.yaml", "northward cannonball"),
      f16_case("Atmos_11", "atmos_11_f16_trim_subsonic.yaml", "F-16 trimmed, subsonic", false, false),
      f16_case("Atmos_12", "atmos_12_f16_trim_supersonic.yaml", "F-16 trimmed, supersonic", false, false),
      f16_case("Atmos_13p1", "atmos_13p1_f16_altitude_change.yaml", "F-16 altitude change", true, false),
      f16_case("Atmos_13p2", "atmos_13p2_f16_airspeed_change.yaml", "F-16 airspeed change", true, false),
      f16_case("Atmos_13p3", "atmos_13p3_f16_heading_change.yaml", "F-16 heading change", true, true),
      f16_case("Atmos_13p4", "atmos_13p4_f16_lateral_side_step.yaml", "F-16 lateral side-step", true, true),
      f16_case("Atmos_15", "atmos_15_f16_circle_north_pole.yaml", "F-16 circling the North Pole", true, true),
      f16_case("Atmos_16", "atmos_16_f16_circle_equator_date_line.yaml", "F-16 circling at the equator and date line",
               true, true),
  };
  return cases;
}

const std::map<std::string, NescVariableRule>& nesc_variable_rules(NescRuleSet set) {
  return set == NescRuleSet::f16 ? f16_rules() : ballistic_rules();
}

}  // namespace uavdyn
