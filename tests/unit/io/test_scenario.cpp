// Tests of uavdyn/io/scenario.hpp: the NESC example scenarios load, their SI values match the
// US-customary definitions converted independently here, a Model builds from each, and every
// error rule gives a located message (file, line, key path, reason).

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <string>
#include <vector>

#include "uavdyn/assembly/build_model.hpp"
#include "uavdyn/core/error.hpp"
#include "uavdyn/io/scenario.hpp"
#include "temp_files.hpp"
#include "uavdyn/dynamics/model.hpp"
#include "uavdyn/forces/constant_aero.hpp"

namespace uavdyn {
namespace {

namespace fs = std::filesystem;

// Exact conversion factors (../shared/refdata/README.md).
constexpr double kFt = 0.3048;                 // m per ft, exact
constexpr double kSlug = 14.5939029372;        // kg per slug
constexpr double kSlugFt2 = 1.3558179483;      // kg m^2 per slug ft^2
constexpr double kDegPerRadTest = 180.0 / 3.14159265358979323846;

// The files write SI values with 15 to 17 significant digits: they parse back to within a few
// ulp of the product computed here in double precision.
constexpr double kRelTol = 1e-14;

void expect_rel_near(double actual, double expected, const char* what) {
  EXPECT_NEAR(actual, expected, kRelTol * std::abs(expected)) << what;
}

const fs::path kNescDir = fs::path(UAVDYN_SOURCE_DIR) / "examples" / "nesc";

std::string nesc(const std::string& name) { return (kNescDir / name).string(); }

/// Cases 1 to 10 (the sphere and the brick); the F-16 cases 11 to 16 are tested by
/// tests/reference/test_nesc_f16.cpp.
bool is_case_1_to_10(const fs::path& p) {
  const std::string n = p.filename().string();
  return n.rfind("atmos_0", 0) == 0 || n.rfind("atmos_10_", 0) == 0;
}

std::vector<std::string> nesc_scenarios() {
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(kNescDir)) {
    if (entry.path().extension() == ".yaml" && is_case_1_to_10(entry.path())) {
      files.push_back(entry.path().string());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

// ------------------------------------------------------------------------------------------------
// The NESC example scenarios
// ------------------------------------------------------------------------------------------------

TEST(NescScenarios, AllTenLoadAndBuildAModelWith13States) {
  const std::vector<std::string> files = nesc_scenarios();
  ASSERT_EQ(files.size(), 10u);
  for (const std::string& f : files) {
    SCOPED_TRACE(f);
    const Scenario s = load_scenario(f);
    EXPECT_EQ(s.file, f);
    const Model m = build_model(s);
    EXPECT_EQ(m.state_count(), 13);
    EXPECT_EQ(m.components().size(), 1u);
    // The run settings asked for: 30 s, dp45 with tight tolerances, 10 Hz output.
    EXPECT_EQ(s.simulation.duration, 30.0);
    EXPECT_EQ(s.simulation.integrator, IntegratorKind::dp45);
    EXPECT_LE(s.simulation.rtol, 1e-9);
    EXPECT_DOUBLE_EQ(s.simulation.output_interval, 0.1);
    // All NESC cases 1-10 start at lat 0, lon 0 over a round Earth, with US 1976 air.
    EXPECT_EQ(s.earth.kind, EarthKind::ellipsoidal);
    EXPECT_EQ(s.initial.position_kind, InitialCondition::Position::geodetic);
    EXPECT_EQ(s.initial.geodetic.lat, 0.0);
    EXPECT_EQ(s.initial.geodetic.lon, 0.0);
    EXPECT_TRUE(std::holds_alternative<Us1976Params>(s.atmosphere));
    // A state vector can be made from the initial condition.
    EXPECT_EQ(m.make_state(s.initial).size(), 13);
  }
}

TEST(NescScenarios, SphereVehicleFileMatchesTheDaveMlModel) {
  const VehicleConfig v = load_vehicle(nesc("vehicles/sphere.yaml"));
  EXPECT_EQ(v.name, "NESC sphere");
  EXPECT_FALSE(v.source.empty());
  EXPECT_EQ(v.file, nesc("vehicles/sphere.yaml"));
  expect_rel_near(v.mass.mass, 1.0 * kSlug, "mass 1 slug");
  const Mat3 I = v.mass.I_Bo_B;
  for (int i = 0; i < 3; ++i) {
    expect_rel_near(I(i, i), 3.6 * kSlugFt2, "moment 3.6 slug ft^2");
  }
  EXPECT_EQ(I(0, 1), 0.0);
  EXPECT_EQ(I(0, 2), 0.0);
  EXPECT_EQ(I(1, 2), 0.0);
  expect_rel_near(v.reference.area, 0.1963495 * kFt * kFt, "S 0.1963495 ft^2");
  expect_rel_near(v.reference.span, 0.5 * kFt, "diameter 0.5 ft");
  EXPECT_EQ(v.aero.params<ConstantAeroParams>().C_D, 0.1);
  EXPECT_EQ(v.aero.params<ConstantAeroParams>().C_L, 0.0);
  EXPECT_EQ(v.aero.params<ConstantAeroParams>().C_ell_p, 0.0);
  expect_rel_near(v.aero.params<ConstantAeroParams>().damping_min_airspeed, 0.5 * kFt, "0.5 ft/s");
  EXPECT_EQ(v.aero.params<ConstantAeroParams>().p_BoP_B, Vec3::Zero());
}

TEST(NescScenarios, BrickVehicleFileMatchesTheDaveMlModel) {
  const VehicleConfig v = load_vehicle(nesc("vehicles/brick.yaml"));
  expect_rel_near(v.mass.mass, 0.155404754 * kSlug, "mass");
  expect_rel_near(v.mass.I_Bo_B(0, 0), 0.00189422 * kSlugFt2, "Ixx");
  expect_rel_near(v.mass.I_Bo_B(1, 1), 0.006211019 * kSlugFt2, "Iyy");
  expect_rel_near(v.mass.I_Bo_B(2, 2), 0.007194665 * kSlugFt2, "Izz");
  expect_rel_near(v.reference.area, 0.22222 * kFt * kFt, "S");
  expect_rel_near(v.reference.span, 0.33333 * kFt, "b");
  expect_rel_near(v.reference.chord, 0.66667 * kFt, "cbar");
  EXPECT_EQ(v.aero.params<ConstantAeroParams>().C_D, 0.01);
  EXPECT_EQ(v.aero.params<ConstantAeroParams>().C_ell_p, -1.0);
  EXPECT_EQ(v.aero.params<ConstantAeroParams>().C_m_q, -1.0);
  EXPECT_EQ(v.aero.params<ConstantAeroParams>().C_n_r, -1.0);
  EXPECT_EQ(v.aero.params<ConstantAeroParams>().C_ell_r, 0.0);
  EXPECT_EQ(v.aero.params<ConstantAeroParams>().C_n_p, 0.0);
}

// The inline vehicles of cases 1-3 are the vehicle files with the cases' overrides only.
void expect_same_body(const VehicleConfig& a, const VehicleConfig& b) {
  EXPECT_EQ(a.mass.mass, b.mass.mass);
  EXPECT_EQ(a.mass.I_Bo_B, b.mass.I_Bo_B);
  EXPECT_EQ(a.reference.area, b.reference.area);
  EXPECT_EQ(a.reference.span, b.reference.span);
  EXPECT_EQ(a.reference.chord, b.reference.chord);
  EXPECT_EQ(a.aero.params<ConstantAeroParams>().damping_min_airspeed,
            b.aero.params<ConstantAeroParams>().damping_min_airspeed);
}

TEST(NescScenarios, Case01IsTheDraglessSphereDroppedFrom30000Ft) {
  const Scenario s = load_scenario(nesc("atmos_01_dropped_sphere.yaml"));
  EXPECT_EQ(s.initial.geodetic.h, 9144.0);  // 30000 ft x 0.3048 m/ft, exact
  EXPECT_EQ(s.initial.geodetic.h, 30000 * kFt);
  EXPECT_EQ(s.vehicle.file, s.file);         // inline vehicle
  EXPECT_EQ(s.vehicle.aero.params<ConstantAeroParams>().C_D, 0.0);  // CD_override
  expect_same_body(s.vehicle, load_vehicle(nesc("vehicles/sphere.yaml")));
  // WGS-84, rotating, J2 gravitation with the NESC J2.
  EXPECT_EQ(s.earth.ellipsoid.a, kWgs84.a);
  EXPECT_EQ(s.earth.ellipsoid.f, kWgs84.f);
  EXPECT_EQ(s.earth.rotation_rate(), kWgs84.omega);
  const auto& g = std::get<GravitationParams>(s.gravity);
  EXPECT_EQ(g.kind, GravitationKind::j2);
  EXPECT_EQ(g.J2, 1.08262982e-3);
  EXPECT_EQ(g.GM, kWgs84.GM);
  EXPECT_EQ(g.radius, kWgs84.a);
  EXPECT_EQ(std::get<Us1976Params>(s.atmosphere).temperature_offset, 0.0);
  EXPECT_EQ(std::get<Us1976Params>(s.atmosphere).gas_constant, kUs1976R);  // the standard's R
  EXPECT_EQ(s.wind.steady_N, Vec3::Zero());
  // Still: NED velocity 0, level attitude, no inertial rotation.
  EXPECT_EQ(s.initial.velocity_kind, InitialCondition::Velocity::ned);
  EXPECT_EQ(s.initial.v_NB_N, Vec3::Zero());
  EXPECT_EQ(s.initial.w_B, Vec3::Zero());
  EXPECT_EQ(s.initial.rates_frame, InitialCondition::RatesFrame::inertial);
  // The NED origin defaults to the initial geodetic position.
  EXPECT_EQ(s.earth.origin.lat, 0.0);
  EXPECT_EQ(s.earth.origin.h, 9144.0);
  EXPECT_TRUE(s.simulation.stop_at_ground);
  EXPECT_EQ(s.simulation.ground_height, 0.0);
  EXPECT_TRUE(s.output_file.empty());
}

TEST(NescScenarios, Cases02And03AreTheDraglessBrickWithoutAndWithDamping) {
  const VehicleConfig brick = load_vehicle(nesc("vehicles/brick.yaml"));
  const Scenario s2 = load_scenario(nesc("atmos_02_tumbling_brick_no_damping.yaml"));
  const Scenario s3 = load_scenario(nesc("atmos_03_tumbling_brick_damping.yaml"));
  for (const Scenario* s : {&s2, &s3}) {
    expect_same_body(s->vehicle, brick);
    EXPECT_EQ(s->vehicle.aero.params<ConstantAeroParams>().C_D, 0.0);
    // 10, 20, 30 deg/s relative to inertial space.
    EXPECT_NEAR(s->initial.w_B.x() * kDegPerRadTest, 10.0, 1e-13);
    EXPECT_NEAR(s->initial.w_B.y() * kDegPerRadTest, 20.0, 1e-13);
    EXPECT_NEAR(s->initial.w_B.z() * kDegPerRadTest, 30.0, 1e-13);
    EXPECT_EQ(s->initial.rates_frame, InitialCondition::RatesFrame::inertial);
  }
  EXPECT_EQ(s2.vehicle.aero.params<ConstantAeroParams>().C_ell_p, 0.0);
  EXPECT_EQ(s2.vehicle.aero.params<ConstantAeroParams>().C_m_q, 0.0);
  EXPECT_EQ(s2.vehicle.aero.params<ConstantAeroParams>().C_n_r, 0.0);
  EXPECT_EQ(s3.vehicle.aero.params<ConstantAeroParams>().C_ell_p, brick.aero.params<ConstantAeroParams>().C_ell_p);
  EXPECT_EQ(s3.vehicle.aero.params<ConstantAeroParams>().C_m_q, brick.aero.params<ConstantAeroParams>().C_m_q);
  EXPECT_EQ(s3.vehicle.aero.params<ConstantAeroParams>().C_n_r, brick.aero.params<ConstantAeroParams>().C_n_r);
}

TEST(NescScenarios, Cases04And05AreTheRoundEarthWithPointMassGravity) {
  const Scenario s4 = load_scenario(nesc("atmos_04_dropped_sphere_round_nonrotating.yaml"));
  const Scenario s5 = load_scenario(nesc("atmos_05_dropped_sphere_round_rotating.yaml"));
  for (const Scenario* s : {&s4, &s5}) {
    // R = 20902255.199 ft (scenarios.json "sphere R=20902255.199 ft"), flattening 0.
    EXPECT_NEAR(s->earth.ellipsoid.a, 20902255.199 * kFt, 1e-7);
    EXPECT_EQ(s->earth.ellipsoid.f, 0.0);
    const auto& g = std::get<GravitationParams>(s->gravity);
    EXPECT_EQ(g.kind, GravitationKind::point_mass);
    EXPECT_EQ(g.GM, kWgs84.GM);
    EXPECT_EQ(s->vehicle.aero.params<ConstantAeroParams>().C_D, 0.1);
    EXPECT_EQ(s->vehicle.file, nesc("vehicles/sphere.yaml"));
  }
  EXPECT_EQ(s4.earth.rotation_rate(), 0.0);
  EXPECT_EQ(s5.earth.rotation_rate(), 7.292115e-5);
}

TEST(NescScenarios, Cases07And08HaveTheSteadyWindAndTheLinearShear) {
  const Scenario s7 = load_scenario(nesc("atmos_07_dropped_sphere_steady_wind.yaml"));
  EXPECT_EQ(s7.wind.shear, WindShearKind::none);
  EXPECT_EQ(s7.wind.steady_N, Vec3(0.0, 20 * kFt, 0.0));  // 20 ft/s towards the east

  // wind_E(h) = -20 + 90 h / 30000 ft/s, h in ft: -20 ft/s at 0 ft, +70 ft/s at 30000 ft.
  const WindModel wind(load_scenario(nesc("atmos_08_dropped_sphere_wind_shear.yaml")).wind);
  const auto wind_E_ftps = [](double h_ft) { return -20.0 + 90.0 * h_ft / 30000.0; };
  for (double h_ft : {0.0, 15000.0, 30000.0, 12345.0}) {
    const Vec3 w = wind.calc_wind_N(h_ft * kFt);
    EXPECT_NEAR(w.y(), wind_E_ftps(h_ft) * kFt, 1e-12) << h_ft << " ft";
    EXPECT_EQ(w.x(), 0.0);
    EXPECT_EQ(w.z(), 0.0);
  }
}

TEST(NescScenarios, Cases09And10AreCannonballsFromTheGroundWithoutAGroundStop) {
  const Scenario s9 = load_scenario(nesc("atmos_09_eastward_cannonball.yaml"));
  const Scenario s10 = load_scenario(nesc("atmos_10_northward_cannonball.yaml"));
  EXPECT_EQ(s9.initial.v_NB_N, Vec3(0.0, 1000 * kFt, -1000 * kFt));
  EXPECT_EQ(s10.initial.v_NB_N, Vec3(1000 * kFt, 0.0, -1000 * kFt));
  EXPECT_NEAR(s9.initial.euler.yaw, 3.14159265358979323846 / 2, 1e-15);
  EXPECT_EQ(s10.initial.euler.yaw, 0.0);
  for (const Scenario* s : {&s9, &s10}) {
    EXPECT_EQ(s->initial.geodetic.h, 0.0);
    EXPECT_EQ(s->initial.w_B, Vec3::Zero());
    EXPECT_EQ(s->initial.rates_frame, InitialCondition::RatesFrame::earth);
    EXPECT_FALSE(s->simulation.stop_at_ground);  // h(0) = 0 must not stop the run at t = 0
  }
  // Case 9 states the inertial rates (0, -0.004178073, 0) deg/s, case 10 (0.004178073, 0, 0):
  // zero relative to the Earth. Check the files' choice against those numbers.
  for (const Scenario* s : {&s9, &s10}) {
    const Model m = build_model(*s);
    const StateVector x = m.make_state(s->initial);
    const Vec3 w_IB_B_dps = x.segment<3>(StateIndex::kRates) * kDegPerRadTest;
    const Vec3 expected = s == &s9 ? Vec3(0.0, -0.004178073, 0.0) : Vec3(0.004178073, 0.0, 0.0);
    // omega = 7.292115e-5 rad/s = 0.00417807413 deg/s: the cases' 0.004178073 is 1.13e-9 deg/s
    // short of it (cut, not rounded, to 9 decimals).
    EXPECT_NEAR((w_IB_B_dps - expected).norm(), 0.0, 1.5e-9);
  }
}

// ------------------------------------------------------------------------------------------------
// Files written by the tests
// ------------------------------------------------------------------------------------------------

using test::TempFiles;

/// A small valid scenario: flat Earth, inline vehicle, constant gravity and atmosphere.
const std::string kGood = R"(vehicle:
  name: test ball
  mass_kg: 2.0
  inertia_kgm2: {Ixx: 0.1, Iyy: 0.2, Izz: 0.25}
  reference: {area_m2: 0.5, span_m: 2.0, chord_m: 0.25}
  aerodynamics: {model: constant, C_D: 0.05}
earth:
  model: flat
gravity:
  model: constant
  g_mps2: 9.81
atmosphere:
  model: constant
  density_kgpm3: 1.2682
initial:
  position: {north_m: 10, east_m: 20, down_m: -100}
  velocity: {airspeed_mps: 25, alpha_deg: 2}
simulation:
  duration_s: 10
  integrator: rk4
  step_s: 0.01
output:
  file: out.csv
  rate_hz: 20
)";

/// `text` with the first occurrence of `from` replaced by `to` (which must be there).
std::string with(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "test bug: '" << from << "' not in the text";
  if (at != std::string::npos) {
    text.replace(at, from.size(), to);
  }
  return text;
}

/// 1-based number of the first line of `text` that contains `needle`.
int line_of(const std::string& text, const std::string& needle) {
  const std::size_t at = text.find(needle);
  EXPECT_NE(at, std::string::npos) << "test bug: '" << needle << "' not in the text";
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

/// The ConfigError message of loading scenario `text` (empty, and a test failure, if none).
std::string scenario_error(const TempFiles& files, const std::string& text, std::string* path_out = nullptr) {
  const std::string path = files.write("scenario.yaml", text);
  if (path_out != nullptr) {
    *path_out = path;
  }
  try {
    (void)load_scenario(path);
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no ConfigError for:\n" << text;
  return {};
}

/// The message starts with "<path>:<line>: " and continues with `rest` (an exact match).
void expect_message(const std::string& message, const std::string& path, int line, const std::string& rest) {
  EXPECT_EQ(message, path + ":" + std::to_string(line) + ": " + rest);
}

/// The message starts with "<path>:<line>: " and contains each of `parts`.
void expect_located(const std::string& message, const std::string& path, int line,
                    std::initializer_list<std::string> parts) {
  const std::string prefix = path + ":" + std::to_string(line) + ": ";
  EXPECT_EQ(message.rfind(prefix, 0), 0u) << message << "\n  does not start with " << prefix;
  for (const std::string& p : parts) {
    EXPECT_NE(message.find(p), std::string::npos) << message << "\n  lacks: " << p;
  }
}

// A bad scenario: replace `from` by `to` in kGood, expect the error at the line holding `at`
// (after the change) whose message after "file:line: " is `rest`.
void expect_bad(const std::string& from, const std::string& to, const std::string& at, const std::string& rest) {
  const TempFiles files;
  const std::string text = with(kGood, from, to);
  std::string path;
  const std::string message = scenario_error(files, text, &path);
  expect_message(message, path, line_of(text, at), rest);
}

TEST(ScenarioFile, TheSmallScenarioLoadsWithItsValuesAndDefaults) {
  const TempFiles files;
  const std::string path = files.write("scenario.yaml", kGood);
  const Scenario s = load_scenario(path);
  EXPECT_EQ(s.vehicle.name, "test ball");
  EXPECT_EQ(s.vehicle.file, path);
  EXPECT_EQ(s.vehicle.mass.mass, 2.0);
  EXPECT_EQ(s.vehicle.mass.I_Bo_B, make_inertia(0.1, 0.2, 0.25));
  EXPECT_EQ(s.vehicle.aero.params<ConstantAeroParams>().C_D, 0.05);
  EXPECT_EQ(s.vehicle.aero.params<ConstantAeroParams>().C_m, 0.0);                         // default
  EXPECT_EQ(s.vehicle.aero.params<ConstantAeroParams>().damping_min_airspeed, 0.1524);     // default
  EXPECT_EQ(s.earth.kind, EarthKind::flat);
  EXPECT_EQ(s.earth.origin.lat, 0.0);  // NED initial position: the origin defaults to 0, 0, 0
  EXPECT_EQ(s.earth.origin.h, 0.0);
  const auto& g = std::get<FlatGravityParams>(s.gravity);
  EXPECT_EQ(g.kind, FlatGravityKind::constant);
  EXPECT_EQ(g.g, 9.81);
  const auto& a = std::get<ConstantAtmosphereParams>(s.atmosphere);
  EXPECT_EQ(a.density, 1.2682);
  EXPECT_EQ(a.temperature, 288.15);  // default
  EXPECT_EQ(s.wind.steady_N, Vec3::Zero());  // no wind section: calm
  EXPECT_EQ(s.initial.position_kind, InitialCondition::Position::ned);
  EXPECT_EQ(s.initial.p_NoBo_N, Vec3(10.0, 20.0, -100.0));
  EXPECT_EQ(s.initial.velocity_kind, InitialCondition::Velocity::air);
  EXPECT_EQ(s.initial.airspeed, 25.0);
  EXPECT_NEAR(s.initial.alpha * kDegPerRadTest, 2.0, 1e-14);
  EXPECT_EQ(s.initial.beta, 0.0);
  EXPECT_EQ(s.initial.w_B, Vec3::Zero());
  EXPECT_EQ(s.simulation.duration, 10.0);
  EXPECT_EQ(s.simulation.integrator, IntegratorKind::rk4);
  EXPECT_EQ(s.simulation.step, 0.01);
  EXPECT_DOUBLE_EQ(s.simulation.output_interval, 1.0 / 20.0);
  EXPECT_TRUE(s.simulation.stop_at_ground);
  EXPECT_EQ(s.output_file, "out.csv");
  EXPECT_EQ(build_model(s).state_count(), 13);
}

TEST(ScenarioFile, TheOtherFormsLoad) {
  const TempFiles files;
  files.write("craft/ball.yaml", R"(name: ball
mass_kg: 1
inertia_kgm2: {Ixx: 1, Iyy: 1, Izz: 1, Ixz: 0.1}
reference: {area_m2: 1, span_m: 1, chord_m: 1}
aerodynamics: {model: constant}
)");
  const std::string text = R"(vehicle: craft/ball.yaml
earth:
  model: sphere
  rotating: false
  radius_m: 6371000
  origin: {lat_deg: 45, lon_deg: -120, h_m: 10}
gravity: {model: j2, J2: 1.0e-3, GM_m3ps2: 3.9e14}
atmosphere: {model: us1976, temperature_offset_K: 15, gas_constant_JpkgK: 287.0526}
wind:
  steady_ned_mps: [1, 2, 0]
  shear: {model: linear, gradient_ned_mps_per_m: [0, 0.01, 0]}
initial:
  position: {lat_deg: 45.1, lon_deg: -120, h_m: 500}
  velocity: {body_mps: [30, 0, 1]}
  euler_deg: {roll: 5, pitch: -10, yaw: 270}
  body_rates_dps: {p: 1, q: 2, r: 3, relative_to: ned}
simulation:
  duration_s: 5
  integrator: dp45
  rtol: 1.0e-8
  atol: 1.0e-9
  stop: {at_ground: true, min_h_m: -2.5}
)";
  const Scenario s = load_scenario(files.write("scenario.yaml", text));
  EXPECT_EQ(s.vehicle.file, (fs::path(files.dir()) / "craft" / "ball.yaml").string());
  EXPECT_EQ(s.vehicle.mass.I_Bo_B(0, 2), -0.1);  // make_inertia's sign convention
  EXPECT_EQ(s.earth.ellipsoid.a, 6371000.0);
  EXPECT_EQ(s.earth.ellipsoid.f, 0.0);
  EXPECT_EQ(s.earth.rotation_rate(), 0.0);
  EXPECT_NEAR(s.earth.origin.lat * kDegPerRadTest, 45.0, 1e-12);  // given, not the initial position
  EXPECT_EQ(s.earth.origin.h, 10.0);
  const auto& g = std::get<GravitationParams>(s.gravity);
  EXPECT_EQ(g.J2, 1.0e-3);
  EXPECT_EQ(g.GM, 3.9e14);
  EXPECT_EQ(g.radius, 6371000.0);  // J2's radius defaults to the Earth's
  EXPECT_EQ(std::get<Us1976Params>(s.atmosphere).temperature_offset, 15.0);
  EXPECT_EQ(std::get<Us1976Params>(s.atmosphere).gas_constant, 287.0526);
  EXPECT_EQ(s.wind.shear, WindShearKind::linear);
  EXPECT_EQ(s.wind.gradient_N, Vec3(0.0, 0.01, 0.0));
  EXPECT_EQ(s.wind.reference_height, 0.0);
  EXPECT_EQ(s.initial.velocity_kind, InitialCondition::Velocity::body);
  EXPECT_EQ(s.initial.v_B, Vec3(30.0, 0.0, 1.0));
  EXPECT_NEAR(s.initial.euler.pitch * kDegPerRadTest, -10.0, 1e-13);
  EXPECT_EQ(s.initial.rates_frame, InitialCondition::RatesFrame::ned);
  EXPECT_EQ(s.simulation.integrator, IntegratorKind::dp45);
  EXPECT_EQ(s.simulation.rtol, 1.0e-8);
  EXPECT_EQ(s.simulation.ground_height, -2.5);
  EXPECT_DOUBLE_EQ(s.simulation.output_interval, 0.1);  // no output section: the default
  EXPECT_EQ(build_model(s).state_count(), 13);
}

// --- the file itself ---

TEST(ScenarioErrors, FileNotFound) {
  const TempFiles files;
  const std::string path = files.dir() + "/nope.yaml";
  try {
    (void)load_scenario(path);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": file not found");
  }
}

TEST(ScenarioErrors, ADirectoryIsNotAFile) {
  const TempFiles files;
  try {
    (void)load_scenario(files.dir());
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              files.dir() + ": is a directory, not a regular file: uavdyn reads its inputs only from regular files");
  }
}

TEST(ScenarioErrors, UnreadableFile) {
  const TempFiles files;
  const std::string path = files.write("scenario.yaml", kGood);
  fs::permissions(path, fs::perms::none);
  if (std::ifstream(path).good()) {
    GTEST_SKIP() << "running with permission to read any file (root?)";
  }
  try {
    (void)load_scenario(path);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ": cannot be read", 0), 0u) << e.what();
  }
}

TEST(ScenarioErrors, MalformedYamlReportsTheParserLine) {
  const TempFiles files;
  const std::string text = with(kGood, "  step_s: 0.01\n", "  step_s: 0.01\n   bad: indent\n");
  std::string path;
  const std::string message = scenario_error(files, text, &path);
  expect_located(message, path, line_of(text, "   bad: indent"), {"malformed YAML"});
}

TEST(ScenarioErrors, EmptyFile) {
  const TempFiles files;
  std::string path;
  const std::string message = scenario_error(files, "# only a comment\n", &path);
  expect_message(message, path, 1, "the file is empty: expected a mapping of keys");
}

TEST(ScenarioErrors, MoreThanOneDocument) {
  const TempFiles files;
  std::string path;
  const std::string message = scenario_error(files, kGood + "---\nvehicle: x\n", &path);
  EXPECT_EQ(message, path + ": holds 2 YAML documents (separated by ---): expected one");
}

TEST(ScenarioErrors, TopLevelMustBeAMapping) {
  const TempFiles files;
  std::string path;
  const std::string message = scenario_error(files, "- 1\n- 2\n", &path);
  expect_message(message, path, 1, "expected a mapping, got a list of 2 items");
}

// --- keys ---

TEST(ScenarioErrors, MissingRequiredKey) {
  expect_bad("  duration_s: 10\n", "", "simulation:", "missing required key 'simulation.duration_s'");
  expect_bad("earth:\n  model: flat\n", "", "vehicle:", "missing required key 'earth'");
}

TEST(ScenarioErrors, MisspeltKeyIsNotIgnored) {
  expect_bad("  duration_s: 10\n", "  duraton_s: 10\n", "duraton_s",
             "unknown key 'duraton_s' in simulation (did you mean 'duration_s'?)");
  expect_bad("simulation:\n", "simulaton:\n", "simulaton:",
             "unknown key 'simulaton' at the top level (did you mean 'simulation'?)");
  expect_bad("{model: constant, C_D: 0.05}", "{model: constant, c_d: 0.05}", "c_d: 0.05",
             "unknown key 'c_d' in vehicle.aerodynamics (did you mean 'C_D'?)");
  // Close to the old name CD: pointed to its new name.
  expect_bad("{model: constant, C_D: 0.05}", "{model: constant, cd: 0.05}", "cd: 0.05",
             "unknown key 'cd' in vehicle.aerodynamics (did you mean 'C_D'?)");
  // The old name itself (renamed keys: tests/unit/io/test_airframes.cpp).
  expect_bad("{model: constant, C_D: 0.05}", "{model: constant, CD: 0.05}", "CD: 0.05",
             "unknown key 'CD' in vehicle.aerodynamics (renamed: use 'C_D')");
}

TEST(ScenarioErrors, UnknownKeyWithNothingCloseListsTheAllowedKeys) {
  expect_bad("  step_s: 0.01\n", "  step_s: 0.01\n  colour: red\n", "colour",
             "unknown key 'colour' in simulation (allowed: duration_s, integrator, step_s, rtol, atol, stop, seed)");
}

TEST(ScenarioErrors, DuplicateKey) {
  const TempFiles files;
  const std::string text = with(kGood, "  step_s: 0.01\n", "  step_s: 0.01\n  step_s: 0.02\n");
  std::string path;
  const std::string message = scenario_error(files, text, &path);
  expect_message(message, path, line_of(text, "step_s: 0.02"),
                 "duplicate key 'step_s' in simulation (first given on line " +
                     std::to_string(line_of(text, "step_s: 0.01")) + ")");
}

// --- types ---

TEST(ScenarioErrors, StringWhereANumberIsExpected) {
  expect_bad("duration_s: 10", "duration_s: ten", "duration_s", "simulation.duration_s = ten: expected a number");
  expect_bad("duration_s: 10", "duration_s: \"10\"", "duration_s",
             "simulation.duration_s = 10: expected a number, got the quoted string \"10\"");
  expect_bad("duration_s: 10", "duration_s: 10 s", "duration_s", "simulation.duration_s = 10 s: expected a number");
  expect_bad("duration_s: 10", "duration_s:", "duration_s",
             "simulation.duration_s: expected a number, got nothing (null)");
}

TEST(ScenarioErrors, ScalarWhereAMappingIsExpected) {
  expect_bad("earth:\n  model: flat\n", "earth: flat\n", "earth:", "earth: expected a mapping, got 'flat'");
  expect_bad("  position: {north_m: 10, east_m: 20, down_m: -100}", "  position: [10, 20, -100]", "position:",
             "initial.position: expected a mapping, got a list of 3 items");
}

TEST(ScenarioErrors, ListOfTheWrongLength) {
  expect_bad("  step_s: 0.01\n", "  step_s: 0.01\nwind:\n  steady_ned_mps: [0, 6.096]\n", "steady_ned_mps",
             "wind.steady_ned_mps: expected a list of 3 numbers [north, east, down], got a list of 2 items");
  expect_bad("{model: constant, C_D: 0.05}", "{model: constant, C_D: 0.05, reference_point_m: 0}", "reference_point_m",
             "vehicle.aerodynamics.reference_point_m: expected a list of 3 numbers [x, y, z in B], got '0'");
}

TEST(ScenarioErrors, ABadListItemIsNamedByItsIndex) {
  expect_bad("  step_s: 0.01\n", "  step_s: 0.01\nwind:\n  steady_ned_mps: [0, east, 0]\n", "steady_ned_mps",
             "wind.steady_ned_mps[1] = east: expected a number");
}

TEST(ScenarioErrors, BooleanMustBeTrueOrFalse) {
  expect_bad("  step_s: 0.01\n", "  step_s: 0.01\n  stop: {at_ground: yes}\n", "at_ground",
             "simulation.stop.at_ground = yes: expected true or false");
}

// --- values ---

TEST(ScenarioErrors, NanAndInfinityAreRejected) {
  expect_bad("step_s: 0.01", "step_s: .nan", "step_s",
             "simulation.step_s = .nan: must be finite (NaN and infinity are not allowed)");
  expect_bad("g_mps2: 9.81", "g_mps2: .inf", "g_mps2",
             "gravity.g_mps2 = .inf: must be finite (NaN and infinity are not allowed)");
  expect_bad("down_m: -100", "down_m: -.Inf", "down_m",
             "initial.position.down_m = -.Inf: must be finite (NaN and infinity are not allowed)");
  expect_bad("duration_s: 10", "duration_s: 1e999", "duration_s",
             "simulation.duration_s = 1e999: out of the range of a double");
}

TEST(ScenarioErrors, BadEnumValueListsTheAllowedOnes) {
  expect_bad("integrator: rk4", "integrator: euler", "integrator",
             "simulation.integrator = euler: must be one of rk4, dp45");
  expect_bad("  model: flat", "  model: round", "model: round",
             "earth.model = round: must be one of flat, wgs84, sphere");
  expect_bad("model: constant\n  g_mps2", "model: j3\n  g_mps2", "model: j3",
             "gravity.model = j3: must be one of constant, normal, point_mass, j2");
  expect_bad("{model: constant, C_D: 0.05}", "{model: tables, C_D: 0.05}", "tables",
             "vehicle.aerodynamics.model = tables: must be one of constant, beard_mclain, table, daveml");
}

TEST(ScenarioErrors, PhysicalRulesOfTheStructsAreLocated) {
  // SimSettings::validate, the example of the documentation.
  expect_bad("step_s: 0.01", "step_s: -1", "step_s", "simulation.step_s = -1: must be finite and > 0");
  expect_bad("duration_s: 10", "duration_s: 0", "duration_s", "simulation.duration_s = 0: must be finite and > 0");
  // MassProperties::validate.
  expect_bad("mass_kg: 2.0", "mass_kg: -1", "mass_kg", "vehicle.mass_kg = -1: must be finite and > 0");
  // ReferenceGeometry::validate.
  expect_bad("area_m2: 0.5", "area_m2: -0.5", "area_m2", "vehicle.reference.area_m2 = -0.5: must be finite and > 0");
  // ConstantAeroParams::validate.
  expect_bad("{model: constant, C_D: 0.05}", "{model: constant, C_D: 0.05, damping_min_airspeed_mps: 0}", "C_D: 0.05",
             "vehicle.aerodynamics.damping_min_airspeed_mps = 0: must be finite and > 0");
  // FlatGravityParams::validate.
  expect_bad("g_mps2: 9.81", "g_mps2: -9.81", "g_mps2", "gravity.g_mps2 = -9.81: must be finite and > 0");
  // ConstantAtmosphereParams::validate, with the key spelt as in the file.
  expect_bad("density_kgpm3: 1.2682", "density_kgpm3: -1", "density_kgpm3",
             "atmosphere.density_kgpm3 = -1: must be finite and > 0");
}

TEST(ScenarioErrors, NonPhysicalInertia) {
  const TempFiles files;
  // Principal moments 0.1, 0.1, 0.5: I1 + I2 < I3, no real body.
  const std::string text = with(kGood, "{Ixx: 0.1, Iyy: 0.2, Izz: 0.25}", "{Ixx: 0.1, Iyy: 0.1, Izz: 0.5}");
  std::string path;
  const std::string message = scenario_error(files, text, &path);
  expect_located(message, path, line_of(text, "inertia_kgm2"),
                 {"vehicle.inertia_kgm2: principal moments", "violate I1 + I2 >= I3"});
  // Not positive definite.
  const std::string text2 = with(kGood, "{Ixx: 0.1, Iyy: 0.2, Izz: 0.25}", "{Ixx: 0.1, Iyy: -0.2, Izz: 0.25}");
  const std::string message2 = scenario_error(files, text2, &path);
  expect_located(message2, path, line_of(text2, "inertia_kgm2"), {"vehicle.inertia_kgm2", "positive definite"});
}

TEST(ScenarioErrors, ValidateRulesOfTheRoundEarthSections) {
  const TempFiles files;
  const std::string round = with(with(kGood, "  model: flat\n", "  model: wgs84\n"), "model: constant\n  g_mps2: 9.81",
                                 "model: j2\n  J2: 1.0e-3");
  std::string path;
  EXPECT_NO_THROW((void)load_scenario(files.write("round.yaml", round)));
  const std::string j2 = with(round, "J2: 1.0e-3", "J2: 0.5");
  expect_message(scenario_error(files, j2, &path), path, line_of(j2, "J2: 0.5"),
                 "gravity.J2 = 0.5: must be finite and |J2| < 0.1");
  const std::string gm = with(round, "J2: 1.0e-3", "GM_m3ps2: -1");
  expect_message(scenario_error(files, gm, &path), path, line_of(gm, "GM_m3ps2"),
                 "gravity.GM_m3ps2 = -1: must be finite and > 0");
  const std::string us = with(round, "  model: constant\n  density_kgpm3: 1.2682",
                              "  model: us1976\n  temperature_offset_K: -300");
  expect_located(scenario_error(files, us, &path), path, line_of(us, "temperature_offset_K"),
                 {"atmosphere.temperature_offset_K = -300: must be finite and > -186.8672"});
  const std::string gas = with(us, "temperature_offset_K: -300", "gas_constant_JpkgK: 1716.56");
  expect_located(scenario_error(files, gas, &path), path, line_of(gas, "gas_constant_JpkgK"),
                 {"atmosphere.gas_constant_JpkgK = 1716.56: must be finite and in [280, 295]"});
}

TEST(ScenarioErrors, RangesOfAnglesAndRates) {
  expect_bad("{north_m: 10, east_m: 20, down_m: -100}", "{lat_deg: 91, lon_deg: 0, h_m: 0}", "lat_deg",
             "initial.position.lat_deg = 91: must be in [-90, 90]");
  expect_bad("alpha_deg: 2", "alpha_deg: 2, beta_deg: 95", "beta_deg",
             "initial.velocity.beta_deg = 95: must be in [-90, 90]");
  expect_bad("airspeed_mps: 25", "airspeed_mps: -25", "airspeed_mps",
             "initial.velocity.airspeed_mps = -25: must be >= 0");
  expect_bad("rate_hz: 20", "rate_hz: 0", "rate_hz", "output.rate_hz = 0: must be finite and > 0");
  expect_bad("rate_hz: 20", "rate_hz: 1e-320", "rate_hz",
             "output.rate_hz = 1e-320: its interval 1/rate_hz must be a finite number of seconds");
}

// --- inconsistent choices ---

TEST(ScenarioErrors, GravityMustFitTheEarth) {
  const std::string earth_line = std::to_string(line_of(kGood, "  model: flat"));
  expect_bad("model: constant\n  g_mps2: 9.81", "model: j2", "model: j2",
             "gravity.model = j2: needs earth.model wgs84 or sphere, but earth.model is flat (line " + earth_line +
                 "); over the flat Earth use constant or normal");
  const TempFiles files;
  const std::string text = with(kGood, "  model: flat\n", "  model: wgs84\n");
  std::string path;
  expect_message(scenario_error(files, text, &path), path, line_of(text, "model: constant\n  g_mps2"),
                 "gravity.model = constant: needs earth.model flat, but earth.model is wgs84 (line " + earth_line +
                     "); over a round Earth use point_mass or j2");
}

TEST(ScenarioErrors, KeysThatDoNotApplyToTheChoiceMade) {
  expect_bad("  model: flat\n", "  model: wgs84\n  radius_m: 6371000\n", "radius_m",
             "earth.radius_m: applies only to model sphere (WGS-84 has a = 6378137 m, 1/f = 298.257223563)");
  expect_bad("  model: flat\n", "  model: flat\n  rotating: true\n", "rotating",
             "earth.rotating: applies only to the wgs84 and sphere models (the flat Earth does not rotate)");
  expect_bad("  step_s: 0.01\n", "  step_s: 0.01\n  rtol: 1.0e-9\n", "rtol",
             "simulation.rtol: applies only to integrator dp45 (rk4 has a fixed step and no tolerances)");
  expect_bad("g_mps2: 9.81", "g_mps2: 9.81\n  J2: 1.0e-3", "J2", "gravity.J2: applies only to model j2");
  expect_bad("density_kgpm3: 1.2682", "density_kgpm3: 1.2682\n  temperature_offset_K: 5", "temperature_offset_K",
             "atmosphere.temperature_offset_K: applies only to model us1976");
  expect_bad("  step_s: 0.01\n", "  step_s: 0.01\n  stop: {at_ground: false, min_h_m: 0}\n", "min_h_m",
             "simulation.stop.min_h_m: applies only when stop.at_ground is true");
}

TEST(ScenarioErrors, SphereNeedsItsRadius) {
  expect_bad("  model: flat\n", "  model: sphere\n", "earth:", "missing required key 'earth.radius_m'");
}

TEST(ScenarioErrors, PositionAndVelocityTakeExactlyOneForm) {
  expect_bad("{north_m: 10, east_m: 20, down_m: -100}", "{north_m: 10, east_m: 20, down_m: -100, h_m: 5}",
             "position:",
             "initial.position: give one form, either {lat_deg, lon_deg, h_m} or {north_m, east_m, down_m}; found "
             "both h_m and north_m");
  expect_bad("{north_m: 10, east_m: 20, down_m: -100}", "{}", "position:",
             "initial.position: give one form, either {lat_deg, lon_deg, h_m} or {north_m, east_m, down_m}");
  expect_bad("{north_m: 10, east_m: 20, down_m: -100}", "{north_m: 10, east_m: 20}", "position:",
             "missing required key 'initial.position.down_m'");
  expect_bad("{airspeed_mps: 25, alpha_deg: 2}", "{ned_mps: [1, 0, 0], airspeed_mps: 25}", "velocity:",
             "initial.velocity: give one form, {ned_mps}, {body_mps} or {airspeed_mps, alpha_deg, beta_deg}; found "
             "ned_mps and airspeed_mps");
  expect_bad("{airspeed_mps: 25, alpha_deg: 2}", "{alpha_deg: 2}", "velocity:",
             "missing required key 'initial.velocity.airspeed_mps'");
  expect_bad("{airspeed_mps: 25, alpha_deg: 2}", "{}", "velocity:",
             "initial.velocity: give one form, {ned_mps}, {body_mps} or {airspeed_mps, alpha_deg, beta_deg}");
}

// --- vehicle files ---

TEST(ScenarioErrors, VehicleFileNotFoundNamesTheScenarioLine) {
  const TempFiles files;
  const std::string text = with(kGood, kGood.substr(0, kGood.find("earth:")), "vehicle: craft/missing.yaml\n");
  std::string path;
  const std::string message = scenario_error(files, text, &path);
  const std::string missing = (fs::path(files.dir()) / "craft" / "missing.yaml").string();
  expect_message(message, path, 1, "vehicle = craft/missing.yaml: vehicle file " + missing + " not found");
}

TEST(ScenarioErrors, ErrorInAVehicleFileNamesThatFile) {
  const TempFiles files;
  const std::string vehicle = R"(name: ball
mass_kg: 1
inertia_kgm2: {Ixx: 1, Iyy: 1, Izz: 1}
reference: {area_m2: 1, span_m: 1, chord_m: 1}
aerodynamics: {model: constant, C_D: 0.1, C_m_q: -1, Cmqq: 0}
)";
  const std::string vehicle_path = files.write("ball.yaml", vehicle);
  const std::string text = with(kGood, kGood.substr(0, kGood.find("earth:")), "vehicle: ball.yaml\n");
  const std::string message = scenario_error(files, text);
  expect_message(message, vehicle_path, 5, "unknown key 'Cmqq' in aerodynamics (did you mean 'C_m_q'?)");
  // load_vehicle directly, and a vehicle rule (the top level of a vehicle file has no prefix).
  const std::string bad_mass = files.write("heavy.yaml", with(vehicle, "mass_kg: 1", "mass_kg: -3"));
  try {
    (void)load_vehicle(bad_mass);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    expect_message(e.what(), bad_mass, 2, "mass_kg = -3: must be finite and > 0");
  }
}

TEST(ScenarioErrors, VehicleMustBeAFileNameOrAMapping) {
  expect_bad(kGood.substr(0, kGood.find("earth:")), "vehicle: [a, b]\n", "vehicle:",
             "vehicle: expected a vehicle file name or a vehicle mapping, got a list of 2 items");
}

TEST(ScenarioErrors, MissingVehicleKey) {
  expect_bad("  name: test ball\n", "", "vehicle:", "missing required key 'vehicle.name'");
  expect_bad("  inertia_kgm2: {Ixx: 0.1, Iyy: 0.2, Izz: 0.25}", "  inertia_kgm2: {Ixx: 0.1, Iyy: 0.2}", "inertia_kgm2",
             "missing required key 'vehicle.inertia_kgm2.Izz'");
}

// ------------------------------------------------------------------------------------------------
// SimSettings::validate and build_model without a file
// ------------------------------------------------------------------------------------------------

TEST(SimSettingsValidate, NamesTheKeyTheValueAndTheRule) {
  SimSettings s;
  EXPECT_NO_THROW(s.validate());
  const auto message = [](const SimSettings& bad) {
    try {
      bad.validate();
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  SimSettings b = s;
  b.duration = std::nan("");
  EXPECT_EQ(message(b), "simulation.duration_s = nan: must be finite and > 0");
  b = s;
  b.step = 0.0;
  EXPECT_EQ(message(b), "simulation.step_s = 0: must be finite and > 0");
  b = s;
  b.rtol = -1e-9;
  EXPECT_EQ(message(b), "simulation.rtol = -1e-09: must be finite and > 0");
  b = s;
  b.atol = INFINITY;
  EXPECT_EQ(message(b), "simulation.atol = inf: must be finite and > 0");
  b = s;
  b.output_interval = 0.0;
  EXPECT_EQ(message(b).rfind("simulation.output_interval = 0 s: must be finite and > 0", 0), 0u);
  b = s;
  b.ground_height = -INFINITY;
  EXPECT_EQ(message(b), "simulation.stop.min_h_m = -inf: must be finite");
}

TEST(BuildModel, AHandMadeScenarioThatDoesNotValidateThrowsWithTheFileName) {
  const Scenario good = load_scenario(nesc("atmos_06_dropped_sphere_ellipsoidal.yaml"));
  Scenario bad = good;
  bad.vehicle.mass.mass = -1.0;
  try {
    (void)build_model(bad);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), good.file + ": vehicle.mass_kg = -1: must be finite and > 0");
  }
  bad = good;
  bad.gravity = FlatGravityParams{};  // flat-Earth gravity over an ellipsoid
  EXPECT_THROW((void)build_model(bad), ConfigError);
}

}  // namespace
}  // namespace uavdyn

// ------------------------------------------------------------------------------------------------
// The controls section
// ------------------------------------------------------------------------------------------------

namespace uavdyn {
namespace {

/// kGood with an airframe that has every channel the controls below use (the ball has none: a
/// command on a channel the airframe lacks is an error, test_input_no_ops.cpp).
const std::string kFlier = with(kGood, R"(vehicle:
  name: test ball
  mass_kg: 2.0
  inertia_kgm2: {Ixx: 0.1, Iyy: 0.2, Izz: 0.25}
  reference: {area_m2: 0.5, span_m: 2.0, chord_m: 0.25}
  aerodynamics: {model: constant, C_D: 0.05}
)", "vehicle: aerosonde\n");

const std::string kControls = R"(controls:
  elevator_deg: -2
  throttle: 0.6
  events:
    - {type: doublet, channel: elevator, start_s: 1, duration_s: 2, amplitude_deg: 3}
    - {type: step, channel: throttle, start_s: 4, amplitude: 0.1}
    - {type: table, channel: rudder, file: rudder.csv}
)";

TEST(ScenarioControls, BaseEventsAndTableFile) {
  const TempFiles files;
  files.write("rudder.csv", "time_s,rudder_deg\n0,0\n2,4\n");
  const std::string path = files.write("scenario.yaml", kFlier + kControls);
  const Scenario s = load_scenario(path);
  const ControlTimeline tl(s.controls);
  EXPECT_NEAR(tl.at(0.5).elevator, -2.0 * kRadPerDeg, 1e-15);
  EXPECT_NEAR(tl.at(1.5).elevator, 1.0 * kRadPerDeg, 1e-15);
  EXPECT_NEAR(tl.at(2.5).elevator, -5.0 * kRadPerDeg, 1e-15);
  EXPECT_NEAR(tl.at(5.0).throttle, 0.7, 1e-15);
  EXPECT_NEAR(tl.at(1.0).rudder, 2.0 * kRadPerDeg, 1e-15);
}

TEST(ScenarioControls, ErrorsNameTheLineAndKey) {
  const TempFiles files;
  const std::string table = files.write("rudder.csv", "time_s,rudder_deg\n0,0\n2,4\n");
  std::string path;
  std::string text = kFlier + with(kControls, "amplitude_deg: 3", "amplitud_deg: 3");
  std::string msg = scenario_error(files, text, &path);
  EXPECT_NE(msg.find(path + ":" + std::to_string(line_of(text, "amplitud_deg")) + ":"), std::string::npos) << msg;
  EXPECT_NE(msg.find("unknown key 'amplitud_deg'"), std::string::npos) << msg;
  text = kFlier + with(kControls, "channel: elevator", "channel: canard");
  msg = scenario_error(files, text);
  EXPECT_NE(msg.find("controls.events[0].channel = canard: must be one of elevator, aileron, rudder, throttle, flaps"),
            std::string::npos)
      << msg;
  text = kFlier + with(kControls, "duration_s: 2", "duration_s: -2");
  msg = scenario_error(files, text);
  EXPECT_NE(msg.find("controls.events[0].duration_s = -2: must be finite and > 0"), std::string::npos) << msg;
  text = kFlier + with(kControls, "throttle: 0.6", "throttle: 1.6");
  msg = scenario_error(files, text);
  EXPECT_NE(msg.find("controls.throttle = 1.6"), std::string::npos) << msg;
  fs::remove(table);
  msg = scenario_error(files, kFlier + kControls);
  EXPECT_NE(msg.find("controls.events[2].file = rudder.csv: table file " + files.dir() + "/rudder.csv: file not found"),
            std::string::npos)
      << msg;
}

// The control table file: rows of two finite numbers with increasing times, each error at the
// table's own line; a path that is not a regular file says what it is (issue 13, classes 2 and 5).
TEST(ScenarioControls, TableFileErrorsNameTheTableLine) {
  const TempFiles files;
  const std::string table = files.dir() + "/rudder.csv";
  const auto table_error = [&](const std::string& rows) {
    files.write("rudder.csv", "time_s,rudder_deg\n" + rows);
    return scenario_error(files, kFlier + kControls);
  };
  EXPECT_NE(table_error("0,0\n1,nan\n").find(table + ":3: value = nan: expected a finite number"),
            std::string::npos);
  EXPECT_NE(table_error("0,0\n1,inf\n").find(table + ":3: value = inf"), std::string::npos);
  EXPECT_NE(table_error("0,0\n1\n").find(table + ":3: '1': expected two values"), std::string::npos);
  EXPECT_NE(table_error("0,0\n1,2,3\n").find(table + ":3: '1,2,3': expected two values"), std::string::npos);
  EXPECT_NE(table_error("0,0\n2,1\n1,1\n").find(table + ":4: time_s = 1: must be greater than the previous row's 2"),
            std::string::npos);
  const std::string binary = table_error("0,0\n\x01\xff,\x1b[2J\n");
  EXPECT_NE(binary.find(table + ":3: time_s = \\x01\\xff: expected a finite number"), std::string::npos) << binary;
  EXPECT_EQ(binary.find('\x1b'), std::string::npos) << "raw bytes printed back";
  EXPECT_NE(table_error("").find("holds no rows"), std::string::npos);
  files.write("rudder.csv", "time_s,rudder_deg\r\n0,0\r\n2,4\r\n");  // CRLF rows are fine
  EXPECT_NO_THROW(load_scenario(files.write("scenario.yaml", kFlier + kControls)));
  fs::remove(table);
  fs::create_directory(table);
  EXPECT_NE(scenario_error(files, kFlier + kControls).find(table + ": is a directory, not a regular file"),
            std::string::npos);
}

}  // namespace
}  // namespace uavdyn
