// Tests of the airframe files: the bundled airframes of data/airframes/ (found by name and by
// path, their values against the published parameter sets written out independently here), the
// lookup rule of uavdyn/io/airframe_path.hpp, the aerodynamics / propulsion / controls sections of
// the vehicle file format (docs/scenario_format.md), and every rule's error message (file, line,
// key path, reason).

#include <gtest/gtest.h>
#include <stdlib.h>  // setenv, unsetenv (POSIX)
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "uavdyn/assembly/build_model.hpp"
#include "uavdyn/core/error.hpp"
#include "uavdyn/io/airframe_path.hpp"
#include "uavdyn/io/scenario.hpp"
#include "uavdyn/io/scenario_start.hpp"
#include "allocation_counter.hpp"
#include "temp_files.hpp"
#include "uavdyn/dynamics/model.hpp"
#include "uavdyn/forces/propulsion.hpp"
#include "uavdyn/forces/table_aero.hpp"
#include "uavdyn/forces/constant_aero.hpp"
#include "uavdyn/forces/beard_mclain_aero.hpp"

namespace uavdyn {
namespace {

namespace fs = std::filesystem;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;  // rad per deg, written out here

const fs::path kDataDir = fs::path(UAVDYN_SOURCE_DIR) / "data";
std::string bundled_path(const std::string& name) { return (kDataDir / "airframes" / (name + ".yaml")).string(); }

const std::vector<std::string> kBundled = {"aerosonde", "aerosonde-2012", "zagi"};

using TempDir = test::TempFiles;

/// Sets (or, with nullopt, unsets) UAVDYN_DATA_DIR for the scope, then restores it.
class DataDirEnv {
 public:
  explicit DataDirEnv(const std::optional<std::string>& value) {
    if (const char* old = std::getenv("UAVDYN_DATA_DIR")) {
      old_ = old;
    }
    set(value);
  }
  ~DataDirEnv() { set(old_); }
  DataDirEnv(const DataDirEnv&) = delete;
  DataDirEnv& operator=(const DataDirEnv&) = delete;

 private:
  static void set(const std::optional<std::string>& v) {
    if (v) {
      ::setenv("UAVDYN_DATA_DIR", v->c_str(), 1);
    } else {
      ::unsetenv("UAVDYN_DATA_DIR");
    }
  }
  std::optional<std::string> old_;
};

/// A flat-Earth scenario around a vehicle, for building models.
Scenario flat_scenario(const VehicleConfig& v) {
  Scenario s;
  s.vehicle = v;
  s.earth = EarthModel{};
  s.gravity = FlatGravityParams{};
  s.atmosphere = ConstantAtmosphereParams{};
  return s;
}

// ------------------------------------------------------------------------------------------------
// The bundled airframes
// ------------------------------------------------------------------------------------------------

TEST(BundledAirframes, EachLoadsByNameAndByPathAndBuildsAModel) {
  const DataDirEnv env(kDataDir.string());  // the source tree's files, whatever is installed
  for (const std::string& name : kBundled) {
    SCOPED_TRACE(name);
    const VehicleConfig by_path = load_vehicle(bundled_path(name));
    const VehicleConfig by_name = load_vehicle(name);
    EXPECT_EQ(by_path.file, bundled_path(name));
    EXPECT_EQ(by_name.file, bundled_path(name));
    EXPECT_EQ(by_name.name, by_path.name);
    EXPECT_EQ(by_name.mass.I_Bo_B, by_path.mass.I_Bo_B);
    EXPECT_FALSE(by_name.source.empty()) << "every bundled file cites its source";
    EXPECT_TRUE(by_name.aero.holds<BeardMcLainAeroParams>());
    EXPECT_EQ(by_name.propulsion.size(), 1u);
    const Model m = build_model(flat_scenario(by_name));
    EXPECT_EQ(m.components().size(), 2u);  // aerodynamics, then the propeller
    EXPECT_EQ(m.components()[0]->name(), "aero");
    EXPECT_EQ(m.components()[1]->name(), "prop");
    // Lagged surfaces (the files' choice): three for the conventional mixer, two elevons.
    EXPECT_EQ(m.state_count(), name == "zagi" ? 13 + 2 : 13 + 3);
  }
}

TEST(BundledAirframes, EachIsUsableByNameInAScenario) {
  const DataDirEnv env(kDataDir.string());
  const TempDir files;
  for (const std::string& name : kBundled) {
    SCOPED_TRACE(name);
    const std::string path = files.write("s.yaml", "vehicle: " + name + R"(
earth: {model: flat}
gravity: {model: constant, g_mps2: 9.81}
atmosphere: {model: constant, density_kgpm3: 1.2682}
initial:
  position: {north_m: 0, east_m: 0, down_m: -100}
  velocity: {airspeed_mps: 25}
simulation: {duration_s: 1}
)");
    const Scenario s = load_scenario(path);
    EXPECT_EQ(s.vehicle.file, bundled_path(name));
    EXPECT_EQ(s.vehicle.name, load_vehicle(bundled_path(name)).name);
    EXPECT_NO_THROW((void)build_model(s));
  }
}

TEST(BundledAirframes, NamesAreListed) {
  const DataDirEnv env(kDataDir.string());
  const std::vector<std::string> names = bundled_airframe_names();
  for (const std::string& n : kBundled) {
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
  }
  const std::vector<std::string> dirs = airframe_data_dirs();
  ASSERT_FALSE(dirs.empty());
  EXPECT_EQ(dirs.front(), kDataDir.string());
}

/// One coefficient of BeardMcLainAeroParams and its published value.
struct Coefficient {
  const char* key;
  double BeardMcLainAeroParams::*field;
  double value;
};

void expect_coefficients(const BeardMcLainAeroParams& a, const std::vector<Coefficient>& published) {
  for (const Coefficient& c : published) {
    EXPECT_EQ(a.*c.field, c.value) << c.key;
  }
}

using P = BeardMcLainAeroParams;

TEST(BundledAirframes, AerosondeIsTheMavsimParameterSet) {
  // params_mavsim2020.json (randybeard/mavsim_public, parameters/aerosonde_parameters.py).
  const VehicleConfig v = load_vehicle(bundled_path("aerosonde"));
  EXPECT_EQ(v.mass.mass, 11.0);
  EXPECT_EQ(v.mass.I_Bo_B(0, 0), 0.8244);
  EXPECT_EQ(v.mass.I_Bo_B(1, 1), 1.135);
  EXPECT_EQ(v.mass.I_Bo_B(2, 2), 1.759);
  EXPECT_EQ(v.mass.I_Bo_B(0, 2), -0.1204);  // J = [[Jx, 0, -Jxz], [0, Jy, 0], [-Jxz, 0, Jz]]
  EXPECT_EQ(v.mass.I_Bo_B(2, 0), -0.1204);
  EXPECT_EQ(v.mass.I_Bo_B(0, 1), 0.0);
  EXPECT_EQ(v.reference.area, 0.55);
  EXPECT_EQ(v.reference.span, 2.8956);
  EXPECT_EQ(v.reference.chord, 0.18994);
  const auto& a = v.aero.params<BeardMcLainAeroParams>();
  EXPECT_EQ(a.drag_model, BeardMcLainDragModel::quadratic_polar);
  expect_coefficients(a, {{"C_L_0", &P::C_L_0, 0.23},
                          {"C_L_alpha", &P::C_L_alpha, 5.61},
                          {"C_L_q", &P::C_L_q, 7.95},
                          {"C_L_delta_e", &P::C_L_delta_e, 0.13},
                          {"C_D_p", &P::C_D_p, 0.0},
                          {"C_D_q", &P::C_D_q, 0.0},
                          {"C_D_delta_e", &P::C_D_delta_e, 0.0135},
                          {"C_m_0", &P::C_m_0, 0.0135},
                          {"C_m_alpha", &P::C_m_alpha, -2.74},
                          {"C_m_q", &P::C_m_q, -38.21},
                          {"C_m_delta_e", &P::C_m_delta_e, -0.99},
                          {"M", &P::M, 50.0},
                          {"alpha0", &P::alpha0, 0.47},
                          {"e", &P::e, 0.9},
                          {"C_Y_0", &P::C_Y_0, 0.0},
                          {"C_Y_beta", &P::C_Y_beta, -0.98},
                          {"C_Y_p", &P::C_Y_p, 0.0},
                          {"C_Y_r", &P::C_Y_r, 0.0},
                          {"C_Y_delta_a", &P::C_Y_delta_a, 0.075},
                          {"C_Y_delta_r", &P::C_Y_delta_r, 0.19},
                          {"C_ell_0", &P::C_ell_0, 0.0},
                          {"C_ell_beta", &P::C_ell_beta, -0.13},
                          {"C_ell_p", &P::C_ell_p, -0.51},
                          {"C_ell_r", &P::C_ell_r, 0.25},
                          {"C_ell_delta_a", &P::C_ell_delta_a, 0.17},
                          {"C_ell_delta_r", &P::C_ell_delta_r, 0.0024},
                          {"C_n_0", &P::C_n_0, 0.0},
                          {"C_n_beta", &P::C_n_beta, 0.073},
                          {"C_n_p", &P::C_n_p, 0.069},
                          {"C_n_r", &P::C_n_r, -0.095},
                          {"C_n_delta_a", &P::C_n_delta_a, -0.011},
                          {"C_n_delta_r", &P::C_n_delta_r, -0.069}});
  ASSERT_EQ(v.propulsion.size(), 1u);
  const auto& m = v.propulsion[0].params<MotorPropellerParams>();
  EXPECT_EQ(m.diameter, 0.508);
  EXPECT_EQ(m.kv_rpm_per_volt, 145.0);
  EXPECT_EQ(m.resistance, 0.042);
  EXPECT_EQ(m.no_load_current, 1.5);
  EXPECT_EQ(m.cells, 12);
  EXPECT_EQ(m.C_Q2, -0.01664);
  EXPECT_EQ(m.C_Q1, 0.00497);
  EXPECT_EQ(m.C_Q0, 0.00523);
  EXPECT_EQ(m.C_T2, -0.1079);
  EXPECT_EQ(m.C_T1, -0.06044);
  EXPECT_EQ(m.C_T0, 0.09357);
  EXPECT_FALSE(m.rotor_dynamics);
  EXPECT_EQ(m.mount.axis_B, Vec3::UnitX());
  EXPECT_EQ(m.mount.p_BoP_B, Vec3::Zero());
  // The JSON's derived values: KV_V_s_per_rad = KQ_N_m_per_A = 0.0658572178311291, V_max 44.4 V.
  const MotorPropeller prop(m);
  EXPECT_NEAR(prop.motor_constant(), 0.0658572178311291, 1e-16);
  EXPECT_NEAR(prop.max_voltage(), 44.400000000000006, 1e-14);
  EXPECT_EQ(v.controls.mixer, MixerKind::conventional);
}

TEST(BundledAirframes, Aerosonde2012IsTheBookParameterSet) {
  // params_book2012.json (Beard & McLain 2012, Appendix E, Tables E.1-E.2).
  const VehicleConfig v = load_vehicle(bundled_path("aerosonde-2012"));
  EXPECT_EQ(v.mass.mass, 13.5);
  EXPECT_EQ(v.mass.I_Bo_B(0, 0), 0.8244);
  EXPECT_EQ(v.mass.I_Bo_B(1, 1), 1.135);
  EXPECT_EQ(v.mass.I_Bo_B(2, 2), 1.759);
  EXPECT_EQ(v.mass.I_Bo_B(0, 2), -0.1204);
  EXPECT_EQ(v.reference.area, 0.55);
  EXPECT_EQ(v.reference.span, 2.8956);
  EXPECT_EQ(v.reference.chord, 0.18994);
  const auto& a = v.aero.params<BeardMcLainAeroParams>();
  EXPECT_EQ(a.drag_model, BeardMcLainDragModel::quadratic_polar);
  expect_coefficients(a, {{"C_L_0", &P::C_L_0, 0.28},
                          {"C_L_alpha", &P::C_L_alpha, 3.45},
                          {"C_L_q", &P::C_L_q, 0.0},
                          {"C_L_delta_e", &P::C_L_delta_e, -0.36},
                          {"C_D_p", &P::C_D_p, 0.0437},
                          {"C_D_q", &P::C_D_q, 0.0},
                          {"C_D_delta_e", &P::C_D_delta_e, 0.0},
                          {"C_m_0", &P::C_m_0, -0.02338},
                          {"C_m_alpha", &P::C_m_alpha, -0.38},
                          {"C_m_q", &P::C_m_q, -3.6},
                          {"C_m_delta_e", &P::C_m_delta_e, -0.5},
                          {"M", &P::M, 50.0},
                          {"alpha0", &P::alpha0, 0.4712},
                          {"e", &P::e, 0.9},
                          {"C_Y_beta", &P::C_Y_beta, -0.98},
                          {"C_Y_delta_a", &P::C_Y_delta_a, 0.0},
                          {"C_Y_delta_r", &P::C_Y_delta_r, -0.17},
                          {"C_ell_beta", &P::C_ell_beta, -0.12},
                          {"C_ell_p", &P::C_ell_p, -0.26},
                          {"C_ell_r", &P::C_ell_r, 0.14},
                          {"C_ell_delta_a", &P::C_ell_delta_a, 0.08},
                          {"C_ell_delta_r", &P::C_ell_delta_r, 0.105},
                          {"C_n_beta", &P::C_n_beta, 0.25},
                          {"C_n_p", &P::C_n_p, 0.022},
                          {"C_n_r", &P::C_n_r, -0.35},
                          {"C_n_delta_a", &P::C_n_delta_a, 0.06},
                          {"C_n_delta_r", &P::C_n_delta_r, -0.032}});
  ASSERT_EQ(v.propulsion.size(), 1u);
  const auto& s = v.propulsion[0].params<SimplePropellerParams>();
  EXPECT_EQ(s.S_prop, 0.2027);
  EXPECT_EQ(s.C_prop, 1.0);
  EXPECT_EQ(s.k_motor, 80.0);
  EXPECT_EQ(s.k_T_P, 0.0);
  EXPECT_EQ(s.k_Omega, 0.0);
}

TEST(BundledAirframes, ZagiIsTheBookFlyingWing) {
  // Beard & McLain 2012, Appendix E, Tables E.3-E.4, as transcribed publicly (see the file's
  // comment; the sign of C_n_beta is not confirmed).
  const VehicleConfig v = load_vehicle(bundled_path("zagi"));
  EXPECT_EQ(v.mass.mass, 1.56);
  EXPECT_EQ(v.mass.I_Bo_B(0, 0), 0.1147);
  EXPECT_EQ(v.mass.I_Bo_B(1, 1), 0.0576);
  EXPECT_EQ(v.mass.I_Bo_B(2, 2), 0.1712);
  EXPECT_EQ(v.mass.I_Bo_B(0, 2), -0.0015);
  EXPECT_EQ(v.reference.area, 0.2589);
  EXPECT_EQ(v.reference.span, 1.4224);
  EXPECT_EQ(v.reference.chord, 0.3302);
  const auto& a = v.aero.params<BeardMcLainAeroParams>();
  expect_coefficients(a, {{"C_L_0", &P::C_L_0, 0.09167},
                          {"C_L_alpha", &P::C_L_alpha, 3.5016},
                          {"C_L_q", &P::C_L_q, 2.8932},
                          {"C_L_delta_e", &P::C_L_delta_e, 0.2724},
                          {"C_D_p", &P::C_D_p, 0.0254},
                          {"C_D_delta_e", &P::C_D_delta_e, 0.3045},
                          {"C_m_0", &P::C_m_0, -0.02338},
                          {"C_m_alpha", &P::C_m_alpha, -0.5675},
                          {"C_m_q", &P::C_m_q, -1.3990},
                          {"C_m_delta_e", &P::C_m_delta_e, -0.3254},
                          {"M", &P::M, 50.0},
                          {"alpha0", &P::alpha0, 0.4712},
                          {"e", &P::e, 0.9},
                          {"C_Y_beta", &P::C_Y_beta, -0.07359},
                          {"C_ell_beta", &P::C_ell_beta, -0.02854},
                          {"C_ell_p", &P::C_ell_p, -0.3209},
                          {"C_ell_r", &P::C_ell_r, 0.03066},
                          {"C_ell_delta_a", &P::C_ell_delta_a, 0.1682},
                          {"C_n_p", &P::C_n_p, -0.01297},
                          {"C_n_r", &P::C_n_r, -0.00434},
                          {"C_n_delta_a", &P::C_n_delta_a, -0.00328},
                          // No rudder on a flying wing.
                          {"C_Y_delta_r", &P::C_Y_delta_r, 0.0},
                          {"C_ell_delta_r", &P::C_ell_delta_r, 0.0},
                          {"C_n_delta_r", &P::C_n_delta_r, 0.0}});
  EXPECT_EQ(std::abs(a.C_n_beta), 0.0004);  // magnitude agreed by every transcription
  const auto& s = v.propulsion[0].params<SimplePropellerParams>();
  EXPECT_EQ(s.S_prop, 0.0314);
  EXPECT_EQ(s.C_prop, 1.0);
  EXPECT_EQ(s.k_motor, 20.0);
  EXPECT_EQ(v.controls.mixer, MixerKind::elevon);
  ASSERT_EQ(v.controls.actuators.size(), 3u);  // elevon_right, elevon_left, throttle
  EXPECT_EQ(v.controls.actuators[2].min, 0.0);
  EXPECT_EQ(v.controls.actuators[2].max, 1.0);
}

// ------------------------------------------------------------------------------------------------
// The lookup rule
// ------------------------------------------------------------------------------------------------

TEST(AirframeLookup, AnExistingPathWinsOverABundledName) {
  const TempDir files;
  const std::string local = files.write("aerosonde",
                                        "name: my own aerosonde\nmass_kg: 1\n"
                                        "inertia_kgm2: {Ixx: 1, Iyy: 1, Izz: 1}\n"
                                        "reference: {area_m2: 1, span_m: 1, chord_m: 1}\n"
                                        "aerodynamics: {model: constant}\n");
  EXPECT_EQ(resolve_airframe("aerosonde", files.dir()), local);
  EXPECT_EQ(resolve_airframe(local, "/somewhere/else"), local);  // absolute: taken as it is
  const std::string s = files.write("s.yaml", R"(vehicle: aerosonde
earth: {model: flat}
gravity: {model: constant}
atmosphere: {model: constant}
initial:
  position: {north_m: 0, east_m: 0, down_m: -100}
  velocity: {airspeed_mps: 25}
simulation: {duration_s: 1}
)");
  EXPECT_EQ(load_scenario(s).vehicle.name, "my own aerosonde");
}

TEST(AirframeLookup, OnlyBareNamesAreLookedUp) {
  const DataDirEnv env(kDataDir.string());
  const TempDir files;
  // A name with a folder or the .yaml extension is a path: returned as it is, even if missing.
  EXPECT_EQ(resolve_airframe("aerosonde.yaml", files.dir()), (fs::path(files.dir()) / "aerosonde.yaml").string());
  EXPECT_EQ(resolve_airframe("craft/zagi", files.dir()), (fs::path(files.dir()) / "craft" / "zagi").string());
  EXPECT_EQ(resolve_airframe("zagi", files.dir()), bundled_path("zagi"));
  const std::string s = files.write("s.yaml", R"(vehicle: aerosonde.yaml
earth: {model: flat}
gravity: {model: constant}
atmosphere: {model: constant}
initial:
  position: {north_m: 0, east_m: 0, down_m: -100}
  velocity: {airspeed_mps: 25}
simulation: {duration_s: 1}
)");
  try {
    (void)load_scenario(s);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), s + ":1: vehicle = aerosonde.yaml: vehicle file " +
                                         (fs::path(files.dir()) / "aerosonde.yaml").string() + " not found");
  }
}

TEST(AirframeLookup, TheEnvironmentVariableComesFirst) {
  const TempDir files;
  const std::string mine = files.write("data/airframes/aerosonde.yaml",
                                       "name: override\nmass_kg: 1\n"
                                       "inertia_kgm2: {Ixx: 1, Iyy: 1, Izz: 1}\n"
                                       "reference: {area_m2: 1, span_m: 1, chord_m: 1}\n"
                                       "aerodynamics: {model: constant}\n");
  const std::string custom = files.write("data/airframes/custom.yaml",
                                         "name: custom\nmass_kg: 1\n"
                                         "inertia_kgm2: {Ixx: 1, Iyy: 1, Izz: 1}\n"
                                         "reference: {area_m2: 1, span_m: 1, chord_m: 1}\n"
                                         "aerodynamics: {model: constant}\n");
  const DataDirEnv env((fs::path(files.dir()) / "data").string());
  EXPECT_EQ(resolve_airframe("aerosonde", ""), mine);
  EXPECT_EQ(load_vehicle("aerosonde").name, "override");
  EXPECT_EQ(load_vehicle("custom").file, custom);
  // The other data dirs are still searched after it.
  EXPECT_EQ(resolve_airframe("zagi", ""), bundled_path("zagi"));
  const std::vector<std::string> names = bundled_airframe_names();
  EXPECT_NE(std::find(names.begin(), names.end(), "custom"), names.end());
}

TEST(AirframeLookup, WithoutTheVariableTheBuiltInDirsAreUsed) {
  const DataDirEnv env(std::nullopt);
  const std::string found = resolve_airframe("aerosonde", "");
  // The installed share/uavdyn wins over the source tree when it exists; either is a data dir.
  const std::vector<std::string> dirs = airframe_data_dirs();
  ASSERT_FALSE(dirs.empty());
  EXPECT_EQ(found, (fs::path(dirs.front()) / "airframes" / "aerosonde.yaml").lexically_normal().string());
  EXPECT_NE(std::find(dirs.begin(), dirs.end(), kDataDir.string()), dirs.end());
}

TEST(AirframeLookup, AnUnknownNameListsTheBundledOnes) {
  const DataDirEnv env(kDataDir.string());
  try {
    (void)resolve_airframe("aerosondee", "/tmp");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("no file /tmp/aerosondee and no bundled airframe named 'aerosondee' (did you mean "
                      "'aerosonde'? bundled: ",
                      0),
              0u)
        << m;
    // The names (an installed share/uavdyn may add its own) and the dirs searched, the variable's first.
    EXPECT_NE(m.find("aerosonde, aerosonde-2012"), std::string::npos) << m;
    EXPECT_NE(m.find("zagi"), std::string::npos) << m;
    EXPECT_NE(m.find("; looked in " + (kDataDir / "airframes").string()), std::string::npos) << m;
  }
  // load_vehicle names what it was given; a scenario names its line.
  try {
    (void)load_vehicle("no-such-plane");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_EQ(
        m.rfind("no-such-plane: no file no-such-plane and no bundled airframe named 'no-such-plane' (bundled: ", 0), 0u)
        << m;
  }
  const TempDir files;
  const std::string s = files.write("s.yaml", "earth: {model: flat}\nvehicle: zagii\n");
  try {
    (void)load_scenario(s);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind(s + ":2: vehicle = zagii: no file " + (fs::path(files.dir()) / "zagii").string() +
                          " and no bundled airframe named 'zagii' (did you mean 'zagi'?",
                      0),
              0u)
        << m;
  }
}

// ------------------------------------------------------------------------------------------------
// The sections of a vehicle file
// ------------------------------------------------------------------------------------------------

const std::string kBase = R"(name: test wing
source: made up for the tests
mass_kg: 2.0
inertia_kgm2: {Ixx: 0.2, Iyy: 0.3, Izz: 0.45, Ixz: 0.01}
reference: {area_m2: 0.5, span_m: 2.0, chord_m: 0.25}
)";

const std::string kBeardMcLain = R"(aerodynamics:
  model: beard_mclain
  drag_model: quadratic_polar
  C_L_0: 0.2
  C_L_alpha: 5.0
  C_D_p: 0.02
  C_m_alpha: -1.0
  C_n_delta_r: -0.05
  M: 40
  alpha0_rad: 0.4
  e_oswald: 0.8
)";

const std::string kPropulsion = R"(propulsion:
  - name: front
    model: motor_propeller
    position_m: [0.3, 0, 0]
    thrust_axis: [1, 0, 0]
    spin: 1
    diameter_m: 0.3
    kv_rpm_per_volt: 900
    resistance_ohm: 0.1
    no_load_current_A: 0.5
    cells: 3
    C_T0: 0.1
    C_T1: -0.05
    C_T2: -0.1
    C_Q0: 0.005
    C_Q1: 0.004
    C_Q2: -0.01
  - name: rear
    model: simple
    position_m: [-0.5, 0, -0.1]
    spin: -1
    S_prop_m2: 0.03
    C_prop: 0.9
    k_motor_mps: 25
)";

const std::string kControls = R"(controls:
  mixer: conventional
  elevator: {min_deg: -25, max_deg: 20, rate_limit_dps: 200, time_constant_s: 0.05}
  aileron: {min_deg: -20, max_deg: 20}
  throttle: {min: 0.1, max: 0.9, rate_limit_per_s: 2, time_constant_s: 0.1}
)";

const std::string kGood = kBase + kBeardMcLain + kPropulsion + kControls;

const std::string kTable = R"(aerodynamics:
  model: table
  force_axes: stability
  C_L:
    - axes:
        - {variable: alpha, breakpoints_deg: [-10, 0, 10]}
      values: [-0.6, 0.2, 1.0]
    - axes:
        - {variable: elevator, breakpoints_rad: [-0.5, 0.5]}
        - {variable: mach, breakpoints: [0.0, 0.5]}
      values: [-0.1, -0.2, 0.1, 0.2]
  C_m:
    - axes:
        - {variable: alpha, breakpoints_deg: [-10, 10]}
      values: [0.1, -0.1]
  C_L_q: 4.0
  C_m_q: -10.0
  reference_point_m: [0.05, 0, 0]
)";

TEST(AirframeFile, BeardMcLainPropulsionAndControlsLoad) {
  const TempDir files;
  const std::string path = files.write("wing.yaml", kGood);
  const VehicleConfig v = load_vehicle(path);
  EXPECT_EQ(v.mass.I_Bo_B(0, 2), -0.01);
  const auto& a = v.aero.params<BeardMcLainAeroParams>();
  EXPECT_EQ(a.C_L_0, 0.2);
  EXPECT_EQ(a.C_L_alpha, 5.0);
  EXPECT_EQ(a.C_D_p, 0.02);
  EXPECT_EQ(a.C_n_delta_r, -0.05);
  EXPECT_EQ(a.C_ell_p, 0.0);  // default
  EXPECT_EQ(a.M, 40.0);
  EXPECT_EQ(a.alpha0, 0.4);
  EXPECT_EQ(a.e, 0.8);
  EXPECT_EQ(a.damping_min_airspeed, 0.1524);  // default
  // Propulsion, in file order.
  ASSERT_EQ(v.propulsion.size(), 2u);
  const auto& front = v.propulsion[0].params<MotorPropellerParams>();
  EXPECT_EQ(front.name, "front");
  EXPECT_EQ(front.mount.p_BoP_B, Vec3(0.3, 0.0, 0.0));
  EXPECT_EQ(front.kv_rpm_per_volt, 900.0);
  EXPECT_EQ(front.cells, 3);
  EXPECT_EQ(front.cell_voltage, 3.7);  // default
  EXPECT_EQ(front.C_Q1, 0.004);
  const auto& rear = v.propulsion[1].params<SimplePropellerParams>();
  EXPECT_EQ(rear.name, "rear");
  EXPECT_EQ(rear.mount.spin, -1);
  EXPECT_EQ(rear.mount.axis_B, Vec3::UnitX());  // default
  EXPECT_EQ(rear.mount.p_BoP_B, Vec3(-0.5, 0.0, -0.1));
  EXPECT_EQ(rear.C_prop, 0.9);
  EXPECT_EQ(rear.k_T_P, 0.0);  // default
  // Controls: degrees converted, defaults for the surfaces not given.
  ASSERT_EQ(v.controls.actuators.size(), 5u);  // elevator, aileron, rudder, flaps, throttle
  const ActuatorParams& e = v.controls.actuators[0];
  EXPECT_NEAR(e.min, -25.0 * kDeg, 1e-16);
  EXPECT_NEAR(e.max, 20.0 * kDeg, 1e-16);
  EXPECT_NEAR(e.rate_limit, 200.0 * kDeg, 1e-14);
  EXPECT_EQ(e.time_constant, 0.05);
  EXPECT_EQ(v.controls.actuators[1].time_constant, 0.0);
  const ActuatorParams none;
  EXPECT_EQ(v.controls.actuators[2].min, none.min);  // rudder: no limits, no lag
  EXPECT_EQ(v.controls.actuators[2].max, none.max);
  const ActuatorParams& t = v.controls.actuators[4];
  EXPECT_EQ(t.min, 0.1);
  EXPECT_EQ(t.max, 0.9);
  EXPECT_EQ(t.rate_limit, 2.0);
  EXPECT_EQ(t.time_constant, 0.1);
  // The model: aero first, then the units in order; the lagged actuators are states.
  const Model m = build_model(flat_scenario(v));
  ASSERT_EQ(m.components().size(), 3u);
  EXPECT_EQ(m.components()[0]->name(), "aero");
  EXPECT_EQ(m.components()[1]->name(), "front");
  EXPECT_EQ(m.components()[2]->name(), "rear");
  EXPECT_EQ(m.state_count(), 13 + 2);
  const std::vector<std::string> names = m.state_names();
  EXPECT_EQ(names[13], "act_elevator_rad");
  EXPECT_EQ(names[14], "act_throttle");
}

TEST(AirframeFile, WithoutPropulsionAndControlsTheDefaultsApply) {
  const TempDir files;
  const VehicleConfig v = load_vehicle(files.write("glider.yaml", kBase + kBeardMcLain));
  EXPECT_TRUE(v.propulsion.empty());
  const ControlSystemParams defaults;
  EXPECT_EQ(v.controls.mixer, MixerKind::conventional);
  ASSERT_EQ(v.controls.actuators.size(), defaults.actuators.size());
  for (std::size_t i = 0; i < defaults.actuators.size(); ++i) {
    EXPECT_EQ(v.controls.actuators[i].min, defaults.actuators[i].min);
    EXPECT_EQ(v.controls.actuators[i].max, defaults.actuators[i].max);
    EXPECT_EQ(v.controls.actuators[i].time_constant, 0.0);
  }
  EXPECT_EQ(build_model(flat_scenario(v)).state_count(), 13);
  // An empty list is no propulsion too.
  EXPECT_TRUE(load_vehicle(files.write("g2.yaml", kBase + kBeardMcLain + "propulsion: []\n")).propulsion.empty());
}

TEST(AirframeFile, AlphaZeroInDegreesAndTheLinearDragModel) {
  const TempDir files;
  std::string text = kBase + kBeardMcLain;
  text.replace(text.find("alpha0_rad: 0.4"), 15, "alpha0_deg: 27");
  text.replace(text.find("drag_model: quadratic_polar"), 27, "drag_model: linear");
  text.replace(text.find("C_D_p: 0.02"), 11, "C_D_0: 0.03\n  C_D_alpha: 0.3");
  text.replace(text.find("  e_oswald: 0.8\n"), 16, "");
  const auto a = load_vehicle(files.write("lin.yaml", text)).aero.params<BeardMcLainAeroParams>();
  EXPECT_NEAR(a.alpha0, 27.0 * kDeg, 1e-16);
  EXPECT_EQ(a.drag_model, BeardMcLainDragModel::linear);
  EXPECT_EQ(a.C_D_0, 0.03);
  EXPECT_EQ(a.C_D_alpha, 0.3);
}

TEST(AirframeFile, ElevonAndVtailMixers) {
  const TempDir files;
  const VehicleConfig elevon = load_vehicle(files.write(
      "e.yaml", kBase + kBeardMcLain +
                    "controls:\n  mixer: elevon\n  elevon_left: {min_deg: -30, max_deg: 30, time_constant_s: 0.02}\n"));
  EXPECT_EQ(elevon.controls.mixer, MixerKind::elevon);
  ASSERT_EQ(elevon.controls.actuators.size(), 3u);
  EXPECT_EQ(elevon.controls.actuators[0].time_constant, 0.0);   // elevon_right: default
  EXPECT_EQ(elevon.controls.actuators[1].time_constant, 0.02);  // elevon_left
  EXPECT_NEAR(elevon.controls.actuators[1].max, 30.0 * kDeg, 1e-16);
  const VehicleConfig vtail = load_vehicle(
      files.write("v.yaml", kBase + kBeardMcLain + "controls:\n  mixer: vtail\n  ruddervator_right: {max_deg: 25}\n"));
  ASSERT_EQ(vtail.controls.actuators.size(), 5u);
  EXPECT_NEAR(vtail.controls.actuators[0].max, 25.0 * kDeg, 1e-16);
}

TEST(AirframeFile, TableAerodynamicsLoad) {
  const TempDir files;
  const VehicleConfig v = load_vehicle(files.write("t.yaml", kBase + kTable));
  const auto& a = v.aero.params<TableAeroParams>();
  EXPECT_EQ(a.force_axes, AeroForceAxes::stability);
  ASSERT_EQ(a.C_L.size(), 2u);
  ASSERT_EQ(a.C_L[0].variables.size(), 1u);
  EXPECT_EQ(a.C_L[0].variables[0], AeroVariable::alpha);
  ASSERT_EQ(a.C_L[0].table.breakpoints.size(), 1u);
  const std::vector<double>& bp = a.C_L[0].table.breakpoints[0];
  ASSERT_EQ(bp.size(), 3u);
  EXPECT_NEAR(bp[0], -10.0 * kDeg, 1e-16);  // breakpoints_deg in rad
  EXPECT_EQ(bp[1], 0.0);
  EXPECT_NEAR(bp[2], 10.0 * kDeg, 1e-16);
  EXPECT_EQ(a.C_L[0].table.values, (std::vector<double>{-0.6, 0.2, 1.0}));
  ASSERT_EQ(a.C_L[1].variables.size(), 2u);
  EXPECT_EQ(a.C_L[1].variables[0], AeroVariable::elevator);
  EXPECT_EQ(a.C_L[1].variables[1], AeroVariable::mach);
  EXPECT_EQ(a.C_L[1].table.breakpoints[0], (std::vector<double>{-0.5, 0.5}));  // breakpoints_rad as is
  EXPECT_EQ(a.C_L[1].table.breakpoints[1], (std::vector<double>{0.0, 0.5}));
  EXPECT_EQ(a.C_L[1].table.values, (std::vector<double>{-0.1, -0.2, 0.1, 0.2}));
  EXPECT_EQ(a.C_m.size(), 1u);
  EXPECT_TRUE(a.C_D.empty());
  EXPECT_EQ(a.C_L_q, 4.0);
  EXPECT_EQ(a.C_m_q, -10.0);
  EXPECT_EQ(a.C_ell_p, 0.0);
  EXPECT_EQ(a.p_BoP_B, Vec3(0.05, 0.0, 0.0));
  EXPECT_NO_THROW((void)build_model(flat_scenario(v)));
}

TEST(AirframeFile, ConstantAerodynamicsStillLoadAsBefore) {
  // The NESC vehicles (examples/nesc/vehicles/) have no propulsion and no controls.
  const VehicleConfig v =
      load_vehicle((fs::path(UAVDYN_SOURCE_DIR) / "examples" / "nesc" / "vehicles" / "brick.yaml").string());
  EXPECT_TRUE(v.aero.holds<ConstantAeroParams>());
  EXPECT_TRUE(v.propulsion.empty());
  EXPECT_EQ(build_model(flat_scenario(v)).state_count(), 13);
}

TEST(AirframeFile, BuildModelNamesThePropulsionUnitOfAHandMadeScenario) {
  const TempDir files;
  Scenario s = flat_scenario(load_vehicle(files.write("wing.yaml", kGood)));
  s.vehicle.propulsion[1].params<SimplePropellerParams>().k_motor = -1.0;
  s.file = "hand.yaml";
  try {
    (void)build_model(s);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "hand.yaml: vehicle.propulsion[1].k_motor_mps = -1: must be finite and > 0");
  }
  s = flat_scenario(load_vehicle(files.write("wing.yaml", kGood)));
  s.vehicle.controls.actuators[0].time_constant = -1.0;
  try {
    (void)build_model(s);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "vehicle.controls.elevator.time_constant_s = -1: must be finite and >= 0");
  }
}

// ------------------------------------------------------------------------------------------------
// Bad airframe files: every rule's message
// ------------------------------------------------------------------------------------------------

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

/// Loading `text` as a vehicle file fails with "<file>:<line of `at`>: <rest>".
void expect_error(const std::string& text, const std::string& at, const std::string& rest) {
  const TempDir files;
  const std::string path = files.write("bad.yaml", text);
  try {
    (void)load_vehicle(path);
    ADD_FAILURE() << "no ConfigError for:\n" << text;
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), path + ":" + std::to_string(line_of(text, at)) + ": " + rest);
  }
}

/// kGood with `from` replaced by `to`: the error is at the (first) line holding `at`.
void expect_bad(const std::string& from, const std::string& to, const std::string& at, const std::string& rest) {
  expect_error(with(kGood, from, to), at, rest);
}

TEST(AirframeErrors, TheGoodFileIsGood) {
  const TempDir files;
  EXPECT_NO_THROW((void)load_vehicle(files.write("good.yaml", kGood)));
  EXPECT_NO_THROW((void)load_vehicle(files.write("table.yaml", kBase + kTable)));
}

TEST(AirframeErrors, TopLevel) {
  expect_bad("propulsion:\n", "propulsoin:\n", "propulsoin",
             "unknown key 'propulsoin' at the top level (did you "
             "mean 'propulsion'?)");
  expect_bad("controls:\n", "control:\n", "control:",
             "unknown key 'control' at the top level (did you mean "
             "'controls'?)");
  expect_bad("mass_kg: 2.0", "mass_kg: 0", "mass_kg", "mass_kg = 0: must be finite and > 0");
}

TEST(AirframeErrors, AerodynamicsModelAndKeys) {
  expect_bad("model: beard_mclain", "model: vlm", "model: vlm",
             "aerodynamics.model = vlm: must be one of constant, beard_mclain, table, daveml");
  expect_bad("  C_L_alpha: 5.0", "  C_L_alfa: 5.0", "C_L_alfa",
             "unknown key 'C_L_alfa' in aerodynamics (did you mean 'C_L_alpha'?)");
  expect_bad("  C_L_0: 0.2\n", "  C_L_0: 0.2\n  C_D: 0.1\n", "C_D: 0.1",
             "aerodynamics.C_D: applies only to models constant and table");
  expect_bad("  C_L_0: 0.2\n", "  C_L_0: 0.2\n  force_axes: wind\n", "force_axes",
             "aerodynamics.force_axes: applies only to model table");
  expect_bad("  C_L_0: 0.2\n", "  C_L_0: \"0.2\"\n", "C_L_0",
             "aerodynamics.C_L_0 = 0.2: expected a number, got the quoted string \"0.2\"");
  expect_bad("  C_L_0: 0.2\n", "  C_L_0: [0.2]\n", "C_L_0",
             "aerodynamics.C_L_0: expected a number, got a list of 1 item");
  expect_bad("aerodynamics:\n  model: beard_mclain\n", "aerodynamics:\n",
             "aerodynamics:", "missing required key 'aerodynamics.model'");
  expect_error(kBase, "name:", "missing required key 'aerodynamics'");
  // The constant model refuses the other models' keys.
  const std::string constant = kBase + "aerodynamics:\n  model: constant\n  C_D: 0.1\n";
  expect_error(constant + "  C_L_0: 0.2\n", "C_L_0", "aerodynamics.C_L_0: applies only to model beard_mclain");
  expect_error(constant + "  force_axes: wind\n", "force_axes", "aerodynamics.force_axes: applies only to model table");
  expect_error(constant + "  C_L_q: 4\n", "C_L_q", "aerodynamics.C_L_q: applies only to models table and beard_mclain");
}

TEST(AirframeErrors, BeardMcLainRules) {
  expect_bad("drag_model: quadratic_polar", "drag_model: parabolic", "drag_model",
             "aerodynamics.drag_model = parabolic: must be one of quadratic_polar, linear");
  expect_bad("  C_D_p: 0.02\n", "  C_D_p: 0.02\n  C_D_0: 0.03\n", "C_D_0",
             "aerodynamics.C_D_0: applies only to drag_model linear (the quadratic polar uses C_D_p and e_oswald)");
  expect_bad("  C_D_p: 0.02\n", "  C_D_p: 0.02\n  C_D_alpha: 0.3\n", "C_D_alpha",
             "aerodynamics.C_D_alpha: applies only to drag_model linear (the quadratic polar uses C_D_p and e_oswald)");
  expect_bad("drag_model: quadratic_polar", "drag_model: linear", "C_D_p",
             "aerodynamics.C_D_p: applies only to drag_model quadratic_polar (the linear model uses C_D_0 and "
             "C_D_alpha)");
  expect_error(with(with(kGood, "drag_model: quadratic_polar", "drag_model: linear"), "  C_D_p: 0.02\n", ""),
               "e_oswald",
               "aerodynamics.e_oswald: applies only to drag_model quadratic_polar (the linear model uses C_D_0 and "
               "C_D_alpha)");
  expect_bad("  alpha0_rad: 0.4\n", "  alpha0_rad: 0.4\n  alpha0_deg: 23\n", "alpha0_deg",
             "aerodynamics.alpha0_deg: give the stall angle once, as alpha0_deg or as alpha0_rad");
  expect_bad("alpha0_rad: 0.4", "alpha0_deg: 95", "alpha0_deg", "aerodynamics.alpha0_deg = 95: must be in (0, 90) deg");
  expect_bad("alpha0_rad: 0.4", "alpha0_deg: 0", "alpha0_deg", "aerodynamics.alpha0_deg = 0: must be in (0, 90) deg");
  // BeardMcLainAeroParams::validate, re-located to the key of the file.
  expect_bad("alpha0_rad: 0.4", "alpha0_rad: 1.6", "alpha0_rad",
             "aerodynamics.alpha0_rad = 1.6: must be finite and in (0, pi/2) rad");
  expect_bad("  M: 40\n", "  M: 0\n", "M: 0", "aerodynamics.M = 0: must be finite and > 0");
  expect_bad("e_oswald: 0.8", "e_oswald: -0.8", "e_oswald", "aerodynamics.e_oswald = -0.8: must be finite and > 0");
  expect_bad("  M: 40\n", "  M: 40\n  damping_min_airspeed_mps: 0\n", "damping_min_airspeed_mps",
             "aerodynamics.damping_min_airspeed_mps = 0: must be finite and > 0");
  expect_bad("  M: 40\n", "  M: 40\n  reference_point_m: [0, 0]\n", "reference_point_m",
             "aerodynamics.reference_point_m: expected a list of 3 numbers [x, y, z in B], got a list of 2 items");
}

TEST(AirframeErrors, TableRules) {
  const auto bad_table = [](const std::string& from, const std::string& to, const std::string& at,
                            const std::string& rest) { expect_error(with(kBase + kTable, from, to), at, rest); };
  bad_table("force_axes: stability", "force_axes: body", "force_axes",
            "aerodynamics.force_axes = body: must be one of wind, stability");
  bad_table("  C_L_q: 4.0\n", "  C_L_q: 4.0\n  C_m_alpha: -3\n", "C_m_alpha",
            "aerodynamics.C_m_alpha: applies only to model beard_mclain");
  bad_table("  C_L:\n    - axes:", "  C_L:\n    - axis:", "axis:",
            "unknown key 'axis' in aerodynamics.C_L[0] (did you mean 'axes'?)");
  bad_table("  C_m:\n    - axes:\n        - {variable: alpha, breakpoints_deg: [-10, 10]}\n",
            "  C_m:\n    - axes: []\n", "axes: []", "aerodynamics.C_m[0].axes: 0 axes: a table has 1 to 4");
  bad_table("  C_m:\n    - axes:\n        - {variable: alpha, breakpoints_deg: [-10, 10]}\n",
            "  C_m:\n    - axes:\n        - {variable: alpha, breakpoints_deg: [-10, 10]}\n"
            "        - {variable: beta, breakpoints_deg: [-10, 10]}\n"
            "        - {variable: mach, breakpoints: [0, 1]}\n"
            "        - {variable: elevator, breakpoints_deg: [-10, 10]}\n"
            "        - {variable: aileron, breakpoints_deg: [-10, 10]}\n",
            "    - axes:\n        - {variable: alpha, breakpoints_deg: [-10, 10]}\n        - {variable: beta",
            "aerodynamics.C_m[0].axes: 5 axes: a table has 1 to 4");
  bad_table("  C_L_q: 4.0\n", "  C_L_q: 4.0\n  C_Y: 0.5\n", "C_Y: 0.5", "aerodynamics.C_Y: expected a list, got '0.5'");
  bad_table("variable: alpha, breakpoints_deg: [-10, 0, 10]", "variable: alfa, breakpoints_deg: [-10, 0, 10]", "alfa",
            "aerodynamics.C_L[0].axes[0].variable = alfa: must be one of alpha, beta, mach, elevator, aileron, rudder, "
            "flaps");
  bad_table("{variable: mach, breakpoints: [0.0, 0.5]}", "{variable: elevator, breakpoints_rad: [0.0, 0.5]}",
            "variable: elevator, breakpoints_rad: [0.0",
            "aerodynamics.C_L[1].axes[1].variable = elevator: the table already has an axis over elevator (axes[0])");
  bad_table("{variable: alpha, breakpoints_deg: [-10, 10]}", "{variable: alpha, breakpoints: [-10, 10]}",
            "breakpoints: [-10, 10]",
            "aerodynamics.C_m[0].axes[0].breakpoints: alpha is an angle: give breakpoints_deg or breakpoints_rad");
  bad_table("{variable: mach, breakpoints: [0.0, 0.5]}", "{variable: mach, breakpoints_deg: [0.0, 0.5]}",
            "variable: mach", "aerodynamics.C_L[1].axes[1].breakpoints_deg: mach has no unit: give breakpoints");
  bad_table("{variable: mach, breakpoints: [0.0, 0.5]}", "{variable: mach}", "variable: mach",
            "missing required key 'aerodynamics.C_L[1].axes[1].breakpoints'");
  bad_table("{variable: alpha, breakpoints_deg: [-10, 10]}",
            "{variable: alpha, breakpoints_deg: [-10, 10], breakpoints_rad: [-0.2, 0.2]}", "breakpoints_rad: [-0.2",
            "aerodynamics.C_m[0].axes[0].breakpoints_rad: give the breakpoints once, as breakpoints_deg or as "
            "breakpoints_rad");
  bad_table("{variable: alpha, breakpoints_deg: [-10, 10]}", "{variable: alpha}", "{variable: alpha}",
            "aerodynamics.C_m[0].axes[0]: missing the breakpoints of alpha: breakpoints_deg or breakpoints_rad");
  bad_table("breakpoints_deg: [-10, 10]}\n      values: [0.1, -0.1]", "breakpoints_deg: [10]}\n      values: [0.1]",
            "breakpoints_deg: [10]",
            "aerodynamics.C_m[0].axes[0].breakpoints_deg: 1 breakpoint: a table needs at least 2 per axis");
  bad_table("breakpoints_deg: [-10, 0, 10]", "breakpoints_deg: [-10, 0, 0]", "[-10, 0, 0]",
            "aerodynamics.C_L[0].axes[0].breakpoints_deg[2] = 0: must be greater than the breakpoint before it (0)");
  bad_table("values: [0.1, -0.1]", "values: [0.1, -0.1, 0.3]", "values: [0.1, -0.1, 0.3]",
            "aerodynamics.C_m[0].values: 3 values for a 2-point grid: must be 2 (one per grid point, last axis "
            "fastest)");
  bad_table("values: [-0.1, -0.2, 0.1, 0.2]", "values: [-0.1, -0.2, 0.1]", "values: [-0.1, -0.2, 0.1]",
            "aerodynamics.C_L[1].values: 3 values for a 2 x 2 grid: must be 4 (one per grid point, last axis fastest)");
  bad_table("values: [0.1, -0.1]", "values: [0.1, x]", "values: [0.1, x]",
            "aerodynamics.C_m[0].values[1] = x: expected a number");
  // TableAeroParams::validate, re-located.
  bad_table("  C_L_q: 4.0\n", "  C_L_q: 4.0\n  damping_min_airspeed_mps: -1\n", "damping_min_airspeed_mps",
            "aerodynamics.damping_min_airspeed_mps = -1: must be finite and > 0");
}

// The coefficient keys of the constant and table models before they took the Beard & McLain names
// (issue #12), each with the key that replaced it: written out here, apart from the loader's map.
constexpr std::pair<const char*, const char*> kOldAndNewAeroKeys[] = {
    {"CD", "C_D"},      {"CY", "C_Y"},      {"CL", "C_L"},    {"Cl", "C_ell"},  {"Cm", "C_m"},
    {"Cn", "C_n"},      {"CDq", "C_D_q"},   {"CYp", "C_Y_p"}, {"CYr", "C_Y_r"}, {"CLq", "C_L_q"},
    {"Clp", "C_ell_p"}, {"Clr", "C_ell_r"}, {"Cmq", "C_m_q"}, {"Cnp", "C_n_p"}, {"Cnr", "C_n_r"}};

TEST(AirframeErrors, OldAeroKeysAreRefusedWithTheirNewName) {
  const std::string constant = kBase + "aerodynamics:\n  model: constant\n  C_D: 0.1\n";
  for (const auto& [old_key, new_key] : kOldAndNewAeroKeys) {
    SCOPED_TRACE(old_key);
    const std::string line = std::string("  ") + old_key + ": 0.1\n";
    const std::string at = std::string("  ") + old_key + ": 0.1";
    const std::string rest =
        std::string("unknown key '") + old_key + "' in aerodynamics (renamed: use '" + new_key + "')";
    expect_error(constant + line, at, rest);
    expect_error(with(kGood, "  C_L_0: 0.2\n", "  C_L_0: 0.2\n" + line), at, rest);           // beard_mclain
    expect_error(with(kBase + kTable, "  C_L_q: 4.0\n", "  C_L_q: 4.0\n" + line), at, rest);  // table
  }
  // A table given under its old name is refused at its key, before its contents are read.
  expect_error(with(kBase + kTable, "  C_m:\n", "  Cm:\n"), "  Cm:", "unknown key 'Cm' in aerodynamics (renamed: use 'C_m')");
  // A misspelling of an old name is pointed to the new name.
  expect_error(constant + "  Clpp: -1\n", "Clpp", "unknown key 'Clpp' in aerodynamics (did you mean 'C_ell_p'?)");
}

TEST(AirframeFile, RenamedAeroKeysLoadTheirValues) {
  const TempDir files;
  // Constant model: every coefficient key with a value of its own.
  const VehicleConfig c = load_vehicle(files.write(
      "c.yaml", kBase + "aerodynamics:\n  model: constant\n  C_D: 0.11\n  C_Y: -0.12\n  C_L: 0.13\n  C_ell: 0.014\n"
                        "  C_m: -0.015\n  C_n: 0.016\n  C_ell_p: -0.41\n  C_ell_r: 0.12\n  C_m_q: -8.5\n"
                        "  C_n_p: -0.031\n  C_n_r: -0.21\n"));
  const auto& ca = c.aero.params<ConstantAeroParams>();
  EXPECT_EQ(ca.C_D, 0.11);
  EXPECT_EQ(ca.C_Y, -0.12);
  EXPECT_EQ(ca.C_L, 0.13);
  EXPECT_EQ(ca.C_ell, 0.014);
  EXPECT_EQ(ca.C_m, -0.015);
  EXPECT_EQ(ca.C_n, 0.016);
  EXPECT_EQ(ca.C_ell_p, -0.41);
  EXPECT_EQ(ca.C_ell_r, 0.12);
  EXPECT_EQ(ca.C_m_q, -8.5);
  EXPECT_EQ(ca.C_n_p, -0.031);
  EXPECT_EQ(ca.C_n_r, -0.21);
  // Table model: one table per coefficient key (values that tell them apart) and every damping key.
  std::string table = kBase + "aerodynamics:\n  model: table\n";
  const char* const table_keys[] = {"C_D", "C_Y", "C_L", "C_ell", "C_m", "C_n"};
  for (int i = 0; i < 6; ++i) {
    table += std::string("  ") + table_keys[i] + ":\n    - axes: [{variable: mach, breakpoints: [0, 1]}]\n" +
             "      values: [" + std::to_string(i + 1) + ", " + std::to_string(10 * (i + 1)) + "]\n";
  }
  table +=
      "  C_D_q: 0.5\n  C_Y_p: -0.6\n  C_Y_r: 0.7\n  C_L_q: 4.5\n  C_ell_p: -0.45\n  C_ell_r: 0.15\n"
      "  C_m_q: -9.5\n  C_n_p: -0.035\n  C_n_r: -0.25\n";
  const VehicleConfig t = load_vehicle(files.write("t.yaml", table));
  const auto& ta = t.aero.params<TableAeroParams>();
  const std::vector<AeroTableParams>* const lists[] = {&ta.C_D, &ta.C_Y, &ta.C_L, &ta.C_ell, &ta.C_m, &ta.C_n};
  for (int i = 0; i < 6; ++i) {
    SCOPED_TRACE(table_keys[i]);
    ASSERT_EQ(lists[i]->size(), 1u);
    EXPECT_EQ((*lists[i])[0].table.values, (std::vector<double>{i + 1.0, 10.0 * (i + 1)}));
  }
  EXPECT_EQ(ta.C_D_q, 0.5);
  EXPECT_EQ(ta.C_Y_p, -0.6);
  EXPECT_EQ(ta.C_Y_r, 0.7);
  EXPECT_EQ(ta.C_L_q, 4.5);
  EXPECT_EQ(ta.C_ell_p, -0.45);
  EXPECT_EQ(ta.C_ell_r, 0.15);
  EXPECT_EQ(ta.C_m_q, -9.5);
  EXPECT_EQ(ta.C_n_p, -0.035);
  EXPECT_EQ(ta.C_n_r, -0.25);
  // Beard-McLain: the damping keys it shares with the table model.
  const VehicleConfig b = load_vehicle(files.write(
      "b.yaml", with(kGood, "  C_L_0: 0.2\n", "  C_L_0: 0.2\n  C_D_q: 0.5\n  C_Y_p: -0.6\n  C_ell_r: 0.15\n")));
  const auto& ba = b.aero.params<BeardMcLainAeroParams>();
  EXPECT_EQ(ba.C_D_q, 0.5);
  EXPECT_EQ(ba.C_Y_p, -0.6);
  EXPECT_EQ(ba.C_ell_r, 0.15);
}

TEST(AirframeErrors, PropulsionStructure) {
  expect_error(kBase + kBeardMcLain + "propulsion: {name: a}\n",
               "propulsion:", "propulsion: expected a list, got a mapping");
  expect_error(kBase + kBeardMcLain + "propulsion: [motor]\n",
               "propulsion:", "propulsion[0]: expected a mapping, got 'motor'");
  expect_bad("    diameter_m: 0.3\n", "    diametr_m: 0.3\n", "diametr_m",
             "unknown key 'diametr_m' in propulsion[0] (did you mean 'diameter_m'?)");
  expect_bad("  - name: front\n    model: motor_propeller\n", "  - model: motor_propeller\n", "- model: motor",
             "missing required key 'propulsion[0].name'");
  expect_bad("    model: simple\n", "", "- name: rear", "missing required key 'propulsion[1].model'");
  expect_bad("name: rear", "name: \"\"", "name: \"\"", "propulsion[1].name: must not be empty");
  expect_bad("model: motor_propeller", "model: turbofan", "turbofan",
             "propulsion[0].model = turbofan: must be one of simple, motor_propeller, daveml");
  const std::string dup = with(kGood, "name: rear", "name: front");
  expect_error(dup, "name: front\n    model: simple",
               "propulsion[1].name = front: the name is already used by propulsion[0].name (line " +
                   std::to_string(line_of(dup, "name: front")) +
                   "): names must be unique (logs and state names use them)");
  expect_bad("    S_prop_m2: 0.03\n", "    S_prop_m2: 0.03\n    diameter_m: 0.2\n", "diameter_m: 0.2",
             "propulsion[1].diameter_m: applies only to model motor_propeller");
  expect_bad("    cells: 3\n", "    cells: 3\n    k_motor_mps: 20\n", "k_motor_mps: 20",
             "propulsion[0].k_motor_mps: applies only to model simple");
  expect_bad("    kv_rpm_per_volt: 900\n", "", "- name: front", "missing required key 'propulsion[0].kv_rpm_per_volt'");
  expect_bad("    k_motor_mps: 25\n", "", "- name: rear", "missing required key 'propulsion[1].k_motor_mps'");
  expect_bad("position_m: [0.3, 0, 0]", "position_m: [0.3, 0]", "position_m",
             "propulsion[0].position_m: expected a list of 3 numbers [x, y, z in B], got a list of 2 items");
  expect_bad("    cells: 3\n", "    cells: 3\n    rotor_dynamics: yes\n", "rotor_dynamics",
             "propulsion[0].rotor_dynamics = yes: expected true or false");
}

TEST(AirframeErrors, PropulsionPhysicalRules) {
  // MotorPropellerParams::validate and PropulsionMount::validate, re-located to the keys.
  expect_bad("diameter_m: 0.3", "diameter_m: 0", "diameter_m", "propulsion[0].diameter_m = 0: must be finite and > 0");
  expect_bad("kv_rpm_per_volt: 900", "kv_rpm_per_volt: -900", "kv_rpm_per_volt",
             "propulsion[0].kv_rpm_per_volt = -900: must be finite and > 0");
  expect_bad("resistance_ohm: 0.1", "resistance_ohm: 0", "resistance_ohm",
             "propulsion[0].resistance_ohm = 0: must be finite and > 0");
  expect_bad("no_load_current_A: 0.5", "no_load_current_A: -0.5", "no_load_current_A",
             "propulsion[0].no_load_current_A = -0.5: must be finite and >= 0");
  expect_bad("C_Q0: 0.005", "C_Q0: 0", "C_Q0", "propulsion[0].C_Q0 = 0: must be finite and > 0");
  expect_bad("    cells: 3\n", "    cells: 3\n    cell_voltage_V: 0\n", "cell_voltage_V",
             "propulsion[0].cell_voltage_V = 0: must be finite and > 0");
  expect_bad("cells: 3", "cells: 0", "cells", "propulsion[0].cells = 0: must be >= 1");
  expect_bad("cells: 3", "cells: 2.5", "cells", "propulsion[0].cells = 2.5: must be a whole number of cells >= 1");
  expect_bad("    cells: 3\n", "    cells: 3\n    rotor_dynamics: true\n", "- name: front",
             "propulsion[0].rotor_inertia_kg_m2 = 0: must be finite and > 0 with rotor_dynamics");
  expect_bad("    cells: 3\n", "    cells: 3\n    rotor_inertia_kg_m2: -1e-4\n", "rotor_inertia_kg_m2",
             "propulsion[0].rotor_inertia_kg_m2 = -0.0001: must be finite and >= 0");
  expect_bad("thrust_axis: [1, 0, 0]", "thrust_axis: [1, 0, 0.1]", "thrust_axis",
             "propulsion[0].thrust_axis = [1, 0, 0.1]: must be a finite unit vector (|a| = 1.004987562112089, "
             "allowed 1 +- 1e-06)");
  expect_bad("spin: 1", "spin: 0", "spin: 0", "propulsion[0].spin = 0: must be +1 (right-handed about the axis) or -1");
  expect_bad("spin: 1", "spin: 0.5", "spin: 0.5",
             "propulsion[0].spin = 0.5: must be +1 (right-handed about the axis) or -1");
  // SimplePropellerParams::validate.
  expect_bad("S_prop_m2: 0.03", "S_prop_m2: -0.03", "S_prop_m2",
             "propulsion[1].S_prop_m2 = -0.03: must be finite and > 0");
  expect_bad("C_prop: 0.9", "C_prop: 0", "C_prop", "propulsion[1].C_prop = 0: must be finite and > 0");
  expect_bad("k_motor_mps: 25", "k_motor_mps: 0", "k_motor_mps",
             "propulsion[1].k_motor_mps = 0: must be finite and > 0");
  expect_bad("    k_motor_mps: 25\n", "    k_motor_mps: 25\n    k_T_P_N_m_s2: -1\n", "k_T_P_N_m_s2",
             "propulsion[1].k_T_P_N_m_s2 = -1: must be finite and >= 0");
  expect_bad("    k_motor_mps: 25\n", "    k_motor_mps: 25\n    k_Omega_radps: -10\n", "k_Omega_radps",
             "propulsion[1].k_Omega_radps = -10: must be finite and >= 0");
}

TEST(AirframeErrors, ControlsRules) {
  expect_bad("mixer: conventional", "mixer: canard", "mixer",
             "controls.mixer = canard: must be one of conventional, elevon, vtail");
  expect_bad("mixer: conventional", "mixer: elevon", "elevator:",
             "controls.elevator: the elevon mixer has no surface elevator (its surfaces: elevon_right, elevon_left, "
             "throttle)");
  expect_bad("  aileron: {min_deg: -20, max_deg: 20}\n", "  aileron: {min_deg: -20, max_deg: 20}\n  elevon_left: {}\n",
             "elevon_left",
             "controls.elevon_left: the conventional mixer has no surface elevon_left (its surfaces: elevator, "
             "aileron, rudder, flaps, throttle)");
  expect_bad("  elevator:", "  elevatr:", "elevatr", "unknown key 'elevatr' in controls (did you mean 'elevator'?)");
  expect_bad("{min_deg: -20, max_deg: 20}", "{min_dg: -20, max_deg: 20}", "min_dg",
             "unknown key 'min_dg' in controls.aileron (did you mean 'min_deg'?)");
  expect_bad("{min: 0.1, max: 0.9", "{min_deg: 0.1, max: 0.9", "min_deg: 0.1",
             "unknown key 'min_deg' in controls.throttle (allowed: min, max, rate_limit_per_s, time_constant_s)");
  expect_bad("{min_deg: -25, max_deg: 20", "{min_deg: -95, max_deg: 20", "min_deg: -95",
             "controls.elevator.min_deg = -95: must be in [-90, 90]");
  expect_bad("{min_deg: -20, max_deg: 20}", "{min_deg: 20, max_deg: -20}", "min_deg: 20, max_deg: -20",
             "controls.aileron.max_deg = -20: must be greater than min_deg = 20 (line " +
                 std::to_string(line_of(kGood, "  aileron:")) + ")");
  expect_bad("rate_limit_dps: 200", "rate_limit_dps: 0", "rate_limit_dps: 0",
             "controls.elevator.rate_limit_dps = 0: must be finite and > 0");
  expect_bad("{min_deg: -20, max_deg: 20}", "{min_deg: -20, max_deg: 20, rate_limit_dps: 100}", "rate_limit_dps: 100",
             "controls.aileron.rate_limit_dps: applies only with time_constant_s > 0 (an actuator without lag has no "
             "state to limit)");
  expect_bad("time_constant_s: 0.05", "time_constant_s: -0.05", "time_constant_s: -0.05",
             "controls.elevator.time_constant_s = -0.05: must be finite and >= 0");
  expect_bad("{min: 0.1, max: 0.9", "{min: 1.5, max: 0.9", "min: 1.5",
             "controls.throttle.min = 1.5: must be in [0, 1]");
  expect_bad("{min: 0.1, max: 0.9", "{min: 0.9, max: 0.1", "min: 0.9",
             "controls.throttle.max = 0.1: need min < max, got min = 0.9, max = 0.1");
  expect_bad("rate_limit_per_s: 2", "rate_limit_per_s: -2", "rate_limit_per_s: -2",
             "controls.throttle.rate_limit_per_s = -2: must be finite and > 0");
  expect_bad("rate_limit_per_s: 2, time_constant_s: 0.1", "rate_limit_per_s: 2", "rate_limit_per_s: 2",
             "controls.throttle.rate_limit_per_s: applies only with time_constant_s > 0 (an actuator without lag has "
             "no state to limit)");
  expect_bad("rate_limit_per_s: 2, time_constant_s: 0.1", "time_constant_s: -0.1", "time_constant_s: -0.1",
             "controls.throttle.time_constant_s = -0.1: must be finite and >= 0");
  expect_error(kBase + kBeardMcLain + "controls: [elevator]\n",
               "controls:", "controls: expected a mapping, got a list of 1 item");
}

TEST(AirframeErrors, InlineVehicleKeysStartWithVehicle) {
  // The same rules in a scenario's inline vehicle mapping: the key path starts with "vehicle.".
  const TempDir files;
  std::string vehicle;
  for (std::size_t start = 0; start < kGood.size();) {
    const std::size_t end = kGood.find('\n', start);
    vehicle += "  " + kGood.substr(start, end - start + 1);
    start = end + 1;
  }
  const std::string scenario = "vehicle:\n" + with(vehicle, "cells: 3", "cells: 0") + R"(earth: {model: flat}
gravity: {model: constant}
atmosphere: {model: constant}
initial:
  position: {north_m: 0, east_m: 0, down_m: -100}
  velocity: {airspeed_mps: 25}
simulation: {duration_s: 1}
)";
  const std::string path = files.write("s.yaml", scenario);
  try {
    (void)load_scenario(path);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), path + ":" + std::to_string(line_of(scenario, "cells: 0")) +
                                         ": vehicle.propulsion[0].cells = 0: must be >= 1");
  }
}

}  // namespace
}  // namespace uavdyn

namespace uavdyn {
namespace {

// The README's flight (Beard & McLain aero, motor, actuator lags, Dryden turbulence): the whole
// derivative allocates nothing.
TEST(AirframeModel, AerosondeInTurbulenceDerivativeDoesNotAllocate) {
  const Scenario sc = load_scenario(std::string(UAVDYN_SOURCE_DIR) + "/examples/aerosonde/doublet_in_turbulence.yaml");
  const Model model = build_model(sc);
  ASSERT_TRUE(model.has_turbulence());
  const ScenarioStart start = make_scenario_start(sc, model);  // from its trim
  const Controls u = ControlTimeline(start.controls).at(0.0);
  const StateVector x = start.state;
  StateVector xdot(model.state_count());
  StepInputs in;
  in.turbulence_noise = {0.3, -0.2, 0.1, 0.5, 0.0, 0.0};
  test::start_counting_allocations();
  for (int i = 0; i < 100; ++i) {
    model.calc_derivative(0.01 * i, x, u, in, xdot);
  }
  EXPECT_EQ(test::stop_counting_allocations(), 0);
  EXPECT_TRUE(xdot.allFinite());
}

}  // namespace
}  // namespace uavdyn
