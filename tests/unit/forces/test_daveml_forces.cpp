// Tests of the DAVE-ML force component (uavdyn/forces/daveml_forces.hpp) on the NESC F-16 package
// (examples/nesc/vehicles/F16_S119): the files' own checkData shots, fed through the component as a
// flight condition in SI and compared with qbar S C (aero) and the thrust (prop) that the shots
// state, converted here with the exact foot, pound-force and degree; the no-allocation rule; the
// vehicle-file keys and their messages.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <thread>

#include "allocation_counter.hpp"
#include "config_error.hpp"
#include "flight_condition_builder.hpp"
#include "temp_files.hpp"
#include "uavdyn/forces/daveml_forces.hpp"
#include "uavdyn/io/daveml_file.hpp"
#include "uavdyn/io/scenario.hpp"
#include "uavdyn/io/scenario_text.hpp"

namespace uavdyn {
namespace {

constexpr double kFt = 0.3048;            // m per ft (exact)
constexpr double kLbf = 4.4482216152605;  // N per lbf
constexpr double kDeg = M_PI / 180.0;     // rad per deg
const std::string kDir = std::string(UAVDYN_SOURCE_DIR) + "/examples/nesc/vehicles/F16_S119/";

// The F-16's reference geometry: S = 300 ft^2, b = 30 ft, c = 11.32 ft (F16_aero.dml).
ReferenceGeometry f16_geometry() {
  ReferenceGeometry g;
  g.area = 300.0 * kFt * kFt;
  g.span = 30.0 * kFt;
  g.chord = 11.32 * kFt;
  return g;
}

DavemlForcesParams params_of(const std::string& file, std::string name = "aero") {
  DavemlForcesParams p;
  p.model = std::make_shared<const DavemlModel>(load_daveml(kDir + file));
  p.name = std::move(name);
  return p;
}

/// The value of a shot's signal by its name (the F-16 shots name every input by its standard name).
double signal(const std::vector<daveml::Signal>& signals, const std::string& name) {
  for (const daveml::Signal& s : signals) {
    if (s.name == name) {
      return s.value;
    }
  }
  ADD_FAILURE() << "no signal " << name;
  return NAN;
}

TEST(DavemlForces, F16AeroReproducesEveryCheckShotAsForcesAndMoments) {
  const DavemlForcesParams p = params_of("F16_aero.dml");
  const ReferenceGeometry g = f16_geometry();
  const DavemlForces aero(p, g);
  ASSERT_EQ(p.model->document.shots.size(), 16u);
  for (const daveml::StaticShot& shot : p.model->document.shots) {
    const auto in = [&](const char* n) { return signal(shot.inputs, n); };
    // Inputs: vt ft/s, alpha beta deg, p q r rad/s, deflections deg.
    FlightCondition fc = test::make_flight_condition(
        in("trueAirspeed") * kFt, in("angleOfAttack") * kDeg, in("angleOfSideslip") * kDeg,
        Vec3(in("bodyAngularRate_Roll"), in("bodyAngularRate_Pitch"), in("bodyAngularRate_Yaw")),
        in("elevatorDeflection") * kDeg, in("aileronDeflection") * kDeg, in("rudderDeflection") * kDeg, 0.0,
        1.0);  // any density: the coefficients do not depend on it
    const Wrench w = aero.calc_wrench(fc, Controls{}, StateVector{});
    const double qS = fc.qbar * g.area;
    const std::map<std::string, double> expected_scale = {{"aeroBodyForceCoefficient_X", qS},
                                                          {"aeroBodyForceCoefficient_Y", qS},
                                                          {"aeroBodyForceCoefficient_Z", qS},
                                                          {"aeroBodyMomentCoefficient_Roll", qS * g.span},
                                                          {"aeroBodyMomentCoefficient_Pitch", qS * g.chord},
                                                          {"aeroBodyMomentCoefficient_Yaw", qS * g.span}};
    const std::map<std::string, double> ours = {
        {"aeroBodyForceCoefficient_X", w.F_B.x()},      {"aeroBodyForceCoefficient_Y", w.F_B.y()},
        {"aeroBodyForceCoefficient_Z", w.F_B.z()},      {"aeroBodyMomentCoefficient_Roll", w.M_B.x()},
        {"aeroBodyMomentCoefficient_Pitch", w.M_B.y()}, {"aeroBodyMomentCoefficient_Yaw", w.M_B.z()}};
    int compared = 0;
    for (const daveml::Signal& out : shot.outputs) {
      const auto it = expected_scale.find(out.name);
      if (it == expected_scale.end()) {
        continue;  // the reference geometry outputs
      }
      ASSERT_TRUE(out.tol.has_value());
      // The shot's own tolerance on the coefficient, scaled like it (plus rounding of the scale).
      EXPECT_NEAR(ours.at(out.name), it->second * out.value, it->second * (*out.tol + 1e-12))
          << shot.name << " " << out.name;
      ++compared;
    }
    EXPECT_EQ(compared, 6) << shot.name;
  }
}

TEST(DavemlForces, F16PropReproducesEveryCheckShotAsThrust) {
  const DavemlForcesParams p = params_of("F16_prop.dml", "engine");
  const DavemlForces prop(p, f16_geometry());
  ASSERT_EQ(p.model->document.shots.size(), 9u);
  for (const daveml::StaticShot& shot : p.model->document.shots) {
    FlightCondition fc;
    fc.deflections.throttle = signal(shot.inputs, "powerLeverAngle") / 100.0;  // pct -> 0..1
    fc.geo.h = signal(shot.inputs, "altitudeMSL") * kFt;
    fc.mach = signal(shot.inputs, "mach");
    const Wrench w = prop.calc_wrench(fc, Controls{}, StateVector{});
    for (const daveml::Signal& out : shot.outputs) {
      ASSERT_TRUE(out.tol.has_value());
      const std::map<std::string, double> ours = {{"thrustBodyForce_X", w.F_B.x() / kLbf},
                                                  {"thrustBodyForce_Y", w.F_B.y() / kLbf},
                                                  {"thrustBodyForce_Z", w.F_B.z() / kLbf},
                                                  {"thrustBodyMoment_Roll", w.M_B.x() / (kLbf * kFt)},
                                                  {"thrustBodyMoment_Pitch", w.M_B.y() / (kLbf * kFt)},
                                                  {"thrustBodyMoment_Yaw", w.M_B.z() / (kLbf * kFt)}};
      ASSERT_TRUE(ours.count(out.name)) << out.name;
      EXPECT_NEAR(ours.at(out.name), out.value, *out.tol * (1 + 1e-12)) << shot.name << " " << out.name;
    }
  }
}

TEST(DavemlForces, MatchesTheStandardNames) {
  const DavemlForces aero(params_of("F16_aero.dml"), f16_geometry());
  const auto outs = aero.output_variables();
  EXPECT_EQ(outs[static_cast<int>(DavemlOutput::C_X)], "cx");
  EXPECT_EQ(outs[static_cast<int>(DavemlOutput::C_n)], "cn");
  EXPECT_EQ(outs[static_cast<int>(DavemlOutput::F_X)], "");
  std::map<std::string, DavemlInput> in;
  for (const auto& [id, q] : aero.input_variables()) in[id] = q;
  EXPECT_EQ(in.size(), 9u);
  EXPECT_EQ(in["vt"], DavemlInput::airspeed);
  EXPECT_EQ(in["alpha"], DavemlInput::alpha);
  EXPECT_EQ(in["q"], DavemlInput::q);
  EXPECT_EQ(in["rdr"], DavemlInput::rudder);
  const DavemlForces prop(params_of("F16_prop.dml", "engine"), f16_geometry());
  std::map<std::string, DavemlInput> pin;
  for (const auto& [id, q] : prop.input_variables()) pin[id] = q;
  EXPECT_EQ(pin["ALT"], DavemlInput::h);  // "altitudeMSL": matched without regard to case
  EXPECT_EQ(pin["PWR"], DavemlInput::throttle);
  EXPECT_EQ(pin["RMACH"], DavemlInput::mach);
  EXPECT_EQ(prop.name(), "engine");
}

// Wind-axis coefficients, as NASA's cannonball_aero.dml writes them (totalCoefficientOfDrag and
// totalCoefficientOfLift, with a body-axis aeroBodyForceCoefficient_Y), here CD = 0.1, CL = 0.5,
// CY = 0.05. References, from the definitions alone: the drag is the force's component against the
// relative wind, qbar S CD; the lift is the component perpendicular to it in the plane of symmetry
// (along the unit vector of x_B-z_B that is perpendicular to the wind's projection, upwards),
// qbar S CL; the body-axis side force adds qbar S CY along y_B. At alpha = 8 deg, beta = -5 deg.
TEST(DavemlForces, WindAxisDragAndLiftActAgainstAndAcrossTheRelativeWind) {
  const std::string dml =
      "<DAVEfunc xmlns=\"http://daveml.org/2010/DAVEML\">\n<fileHeader name=\"wind-axis test\"/>\n"
      "<variableDef name=\"totalCoefficientOfLift\" varID=\"CL\" units=\"nd\" initialValue=\"0.5\"><isOutput/>"
      "</variableDef>\n"
      "<variableDef name=\"totalCoefficientOfDrag\" varID=\"CD\" units=\"nd\" initialValue=\"0.1\"><isOutput/>"
      "</variableDef>\n"
      "<variableDef name=\"aeroBodyForceCoefficient_Y\" varID=\"CY\" units=\"nd\" initialValue=\"0.05\"><isOutput/>"
      "</variableDef>\n</DAVEfunc>\n";
  const test::TempFiles files;
  DavemlForcesParams p;
  p.model = std::make_shared<const DavemlModel>(load_daveml(files.write("wind.dml", dml)));
  p.name = "aero";
  ReferenceGeometry g;
  g.area = 0.5;
  g.span = 2.0;
  g.chord = 0.25;
  const DavemlForces aero(p, g);
  EXPECT_EQ(aero.output_variables()[static_cast<int>(DavemlOutput::C_D)], "CD");
  EXPECT_EQ(aero.output_variables()[static_cast<int>(DavemlOutput::C_L)], "CL");
  const double alpha = 8.0 * kDeg, beta = -5.0 * kDeg, Va = 30.0;
  const FlightCondition fc = test::make_flight_condition(Va, alpha, beta, Vec3::Zero(), 0.0, 0.0, 0.0);
  const Wrench w = aero.calc_wrench(fc, Controls{}, StateVector());
  const double qS = fc.qbar * g.area;
  // The relative wind in B (u, v, w) = Va (cos a cos b, sin b, sin a cos b).
  const Vec3 wind_dir(std::cos(alpha) * std::cos(beta), std::sin(beta), std::sin(alpha) * std::cos(beta));
  const Vec3 side_force = qS * 0.05 * Vec3::UnitY();
  const Vec3 F = w.F_B - side_force;
  EXPECT_NEAR(-F.dot(wind_dir), qS * 0.1, 1e-12 * qS);
  const Vec3 lift_dir = Vec3(std::sin(alpha), 0.0, -std::cos(alpha));  // in x_B-z_B, _|_ to (cos a, 0, sin a)
  EXPECT_NEAR(F.dot(lift_dir), qS * 0.5, 1e-12 * qS);
  EXPECT_NEAR(F.y() * std::cos(beta), qS * 0.1 * -std::sin(beta) * std::cos(beta), 1e-12 * qS);  // drag's y part
  EXPECT_NEAR((F + qS * 0.1 * wind_dir - qS * 0.5 * lift_dir).norm(), 0.0, 1e-12 * qS);  // nothing else
  EXPECT_EQ(w.M_B, Vec3::Zero());
}

TEST(DavemlForces, TheReferencePointMovesTheMomentToTheCg) {
  DavemlForcesParams p = params_of("F16_aero.dml");
  const DavemlForces at_cg(p, f16_geometry());
  p.p_BoP_B = Vec3(0.5, 0.0, 0.1);
  const DavemlForces shifted(p, f16_geometry());
  const FlightCondition fc = test::make_flight_condition(150.0, 0.05, 0.02, Vec3(0.1, 0.05, -0.02), 0.01, 0.02, 0.0);
  const Wrench a = at_cg.calc_wrench(fc, Controls{}, StateVector{});
  const Wrench b = shifted.calc_wrench(fc, Controls{}, StateVector{});
  EXPECT_LT((b.F_B - a.F_B).norm(), 1e-12 * a.F_B.norm());
  EXPECT_LT((b.M_B - (a.M_B + p.p_BoP_B.cross(a.F_B))).norm(), 1e-9 * a.M_B.norm());
}

TEST(DavemlForces, CalcWrenchAllocatesNothingAfterTheFirstCall) {
  const DavemlForces aero(params_of("F16_aero.dml"), f16_geometry());
  const DavemlForces prop(params_of("F16_prop.dml", "engine"), f16_geometry());
  FlightCondition fc = test::make_flight_condition(150.0, 0.05, 0.02, Vec3(0.1, 0.05, -0.02), 0.01, 0.02, 0.0, 0.6);
  fc.mach = 0.5;
  fc.geo.h = 3000.0;
  (void)aero.calc_wrench(fc, Controls{}, StateVector{});  // this thread's scratch is made here
  (void)prop.calc_wrench(fc, Controls{}, StateVector{});
  double sum = 0.0;
  test::start_counting_allocations();
  for (int i = 0; i < 100; ++i) {
    fc.air.alpha = 0.001 * i;
    sum += aero.calc_wrench(fc, Controls{}, StateVector{}).F_B.z() +
           prop.calc_wrench(fc, Controls{}, StateVector{}).F_B.x();
  }
  EXPECT_EQ(test::stop_counting_allocations(), 0);
  EXPECT_TRUE(std::isfinite(sum));
}

TEST(DavemlForces, ThreadsEvaluateInScratchesOfTheirOwn) {
  const DavemlForces aero(params_of("F16_aero.dml"), f16_geometry());
  const auto run = [&](double alpha, double* out) {
    double s = 0.0;
    for (int i = 0; i < 2000; ++i) {
      const FlightCondition fc = test::make_flight_condition(150.0, alpha, 0.0, Vec3::Zero(), 0.0, 0.0, 0.0);
      s += aero.calc_wrench(fc, Controls{}, StateVector{}).F_B.z();
    }
    *out = s / 2000;
  };
  double a = 0, b = 0, a1 = 0, b1 = 0;
  run(0.05, &a1);
  run(0.2, &b1);
  std::thread t1(run, 0.05, &a), t2(run, 0.2, &b);
  t1.join();
  t2.join();
  EXPECT_EQ(a, a1);
  EXPECT_EQ(b, b1);
}

TEST(DavemlForces, ParameterErrors) {
  const ReferenceGeometry g = f16_geometry();
  DavemlForcesParams none;
  EXPECT_EQ(test::config_error_of([&] { DavemlForces(none, g); }),
            "vehicle.aerodynamics.file: a DAVE-ML model is required");
  DavemlForcesParams p = params_of("F16_aero.dml");
  p.inputs = {{"trueAirspeed", DavemlInput::none}};
  EXPECT_NE(test::config_error_of([&] { DavemlForces(p, g); }).find("input 'vt' (trueAirspeed, line"),
            std::string::npos)
      << test::config_error_of([&] { DavemlForces(p, g); });
  p.inputs = {{"angleOfAtack", DavemlInput::alpha}};
  EXPECT_NE(test::config_error_of([&] { DavemlForces(p, g); }).find("inputs 'angleOfAtack': the model"),
            std::string::npos)
      << test::config_error_of([&] { DavemlForces(p, g); });
  EXPECT_NE(test::config_error_of([&] { DavemlForces(p, g); }).find("did you mean 'angleOfAttack'"), std::string::npos)
      << test::config_error_of([&] { DavemlForces(p, g); });
  p.inputs = {{"cx", DavemlInput::alpha}};
  EXPECT_NE(test::config_error_of([&] { DavemlForces(p, g); }).find("the model computes this variable"),
            std::string::npos)
      << test::config_error_of([&] { DavemlForces(p, g); });
  p.inputs = {{"alpha", DavemlInput::alpha}, {"angleOfAttack", DavemlInput::beta}};
  EXPECT_NE(test::config_error_of([&] { DavemlForces(p, g); }).find("mapped twice"), std::string::npos)
      << test::config_error_of([&] { DavemlForces(p, g); });
  p.inputs.clear();
  p.outputs = {{"cl", DavemlOutput::C_m}};
  EXPECT_NE(test::config_error_of([&] { DavemlForces(p, g); }).find("both 'cl' and 'cm' give C_m"), std::string::npos)
      << test::config_error_of([&] { DavemlForces(p, g); });
  p.outputs = {{"cm", DavemlOutput::none}, {"cbar", DavemlOutput::C_m}};
  EXPECT_NE(test::config_error_of([&] { DavemlForces(p, g); }).find("must be non-dimensional"), std::string::npos)
      << test::config_error_of([&] { DavemlForces(p, g); });
  p.outputs.clear();
  p.p_BoP_B.x() = NAN;
  EXPECT_NE(test::config_error_of([&] { DavemlForces(p, g); }).find("reference_point_m = [nan"), std::string::npos)
      << test::config_error_of([&] { DavemlForces(p, g); });
  p.p_BoP_B.x() = 0;
  ReferenceGeometry other = g;
  other.span = 9.0;
  EXPECT_NE(test::config_error_of([&] { DavemlForces(p, other); }).find("referenceWingSpan of the model"),
            std::string::npos)
      << test::config_error_of([&] { DavemlForces(p, other); });
  // The inertia file outputs no force: nothing to compute.
  DavemlForcesParams inertia = params_of("F16_inertia.dml");
  EXPECT_NE(test::config_error_of([&] { DavemlForces(inertia, g); }).find("has no output that gives a force"),
            std::string::npos)
      << test::config_error_of([&] { DavemlForces(inertia, g); });
}

// ------------------------------------------------------------------------------------------------
// Vehicle files

std::string vehicle_yaml(const std::string& aero, const std::string& propulsion = "") {
  return "name: F-16\nmass_kg: 9299\ninertia_kgm2: {Ixx: 12875, Iyy: 75674, Izz: 85552, Ixz: 1331}\n"
         "reference: {area_m2: 27.870912, span_m: 9.144, chord_m: 3.450336}\naerodynamics:\n" +
         aero + propulsion;
}

TEST(DavemlForcesFile, AVehicleTakesItsAeroAndThrustFromDavemlFiles) {
  const VehicleConfig v = load_vehicle_from_string(
      vehicle_yaml("  model: daveml\n  file: " + kDir + "F16_aero.dml\n",
                   "propulsion:\n  - {name: engine, model: daveml, file: " + kDir + "F16_prop.dml}\n"),
      "f16.yaml");
  ASSERT_TRUE(v.aero.holds<DavemlForcesParams>());
  ASSERT_EQ(v.propulsion.size(), 1u);
  EXPECT_EQ(v.propulsion[0].params<DavemlForcesParams>().name, "engine");
  EXPECT_EQ(v.aero.model(), "daveml");
  const auto c = v.aero.build(v.reference);
  EXPECT_EQ(c->name(), "aero");
}

TEST(DavemlForcesFile, Messages) {
  const auto err = [](const std::string& aero, const std::string& prop = "") {
    return test::config_error_of([&] { load_vehicle_from_string(vehicle_yaml(aero, prop), "f16.yaml"); });
  };
  EXPECT_EQ(err("  model: daveml\n"), "f16.yaml:5: missing required key 'aerodynamics.file'");
  EXPECT_NE(err("  model: daveml\n  file: /nonexistent/a.dml\n").find("f16.yaml:7: aerodynamics.file = "),
            std::string::npos)
      << err("  model: daveml\n  file: /nonexistent/a.dml\n");
  EXPECT_NE(err("  model: daveml\n  file: " + kDir + "\n").find("directory"), std::string::npos)
      << err("  model: daveml\n  file: " + kDir + "\n");
  EXPECT_NE(err("  model: daveml\n  file: " + kDir + "README.md\n").find("README.md:"), std::string::npos)
      << err("  model: daveml\n  file: " + kDir + "README.md\n");
  EXPECT_NE(err("  model: daveml\n  file: " + kDir + "F16_aero.dml\n  inputs: {alpha: angle}\n")
                .find("f16.yaml:8: aerodynamics.inputs.alpha = angle: must be one of none, airspeed, alpha"),
            std::string::npos)
      << err("  model: daveml\n  file: " + kDir + "F16_aero.dml\n  inputs: {alpha: angle}\n");
  EXPECT_NE(err("  model: daveml\n  file: " + kDir + "F16_aero.dml\n  outputs: {cx: CX}\n")
                .find("f16.yaml:8: aerodynamics.outputs.cx = CX: must be one of none, C_X"),
            std::string::npos)
      << err("  model: daveml\n  file: " + kDir + "F16_aero.dml\n  outputs: {cx: CX}\n");
  EXPECT_NE(err("  model: daveml\n  file: " + kDir + "F16_aero.dml\n  inputs: [alpha]\n")
                .find("expected a mapping of model variables to inputs"),
            std::string::npos)
      << err("  model: daveml\n  file: " + kDir + "F16_aero.dml\n  inputs: [alpha]\n");
  EXPECT_NE(err("  model: daveml\n  file: " + kDir + "F16_aero.dml\n  C_D: 0.1\n")
                .find("f16.yaml:8: aerodynamics.C_D: does not apply to model daveml"),
            std::string::npos)
      << err("  model: daveml\n  file: " + kDir + "F16_aero.dml\n  C_D: 0.1\n");
  EXPECT_NE(err("  model: constant\n  file: " + kDir + "F16_aero.dml\n")
                .find("aerodynamics.file: applies only to model daveml"),
            std::string::npos)
      << err("  model: constant\n  file: " + kDir + "F16_aero.dml\n");
  EXPECT_NE(err("  model: daveml\n  file: " + kDir + "F16_aero.dml\n  inputs: {angleOfAtack: alpha}\n")
                .find("did you mean 'angleOfAttack'"),
            std::string::npos)
      << err("  model: daveml\n  file: " + kDir + "F16_aero.dml\n  inputs: {angleOfAtack: alpha}\n");
  EXPECT_NE(err("  model: daveml\n  file: " + kDir + "F16_aero.dml\n  reference_point_m: [0, .nan, 0]\n")
                .find("reference_point_m"),
            std::string::npos)
      << err("  model: daveml\n  file: " + kDir + "F16_aero.dml\n  reference_point_m: [0, .nan, 0]\n");
  EXPECT_NE(err("  model: daveml\n  file: " + kDir + "F16_aero.dml\n",
                "propulsion:\n  - {name: engine, model: daveml, file: " + kDir + "F16_prop.dml, diameter_m: 1}\n")
                .find("propulsion[0].diameter_m: does not apply to model daveml"),
            std::string::npos)
      << err("  model: daveml\n  file: " + kDir + "F16_aero.dml\n",
             "propulsion:\n  - {name: engine, model: daveml, file: " + kDir + "F16_prop.dml, diameter_m: 1}\n");
}

}  // namespace
}  // namespace uavdyn

namespace uavdyn {
namespace {

TEST(DavemlMassFile, MassInertiaAndCgComeFromTheInertiaModel) {
  const std::string text = "name: F-16\nmass_daveml: " + kDir +
                           "F16_inertia.dml\nreference: {area_m2: 27.870912, span_m: 9.144, chord_m: 3.450336}\n"
                           "aerodynamics: {model: daveml, file: " +
                           kDir + "F16_aero.dml}\n";
  const VehicleConfig v = load_vehicle_from_string(text, "f16.yaml");
  // F16_inertia.dml: 637.1595 slug; 9496, 55814, 63100 slug ft^2; Ixz = 982 slug ft^2 (Stevens &
  // Lewis's positive product); 1 slug = 14.5939029372 kg, 1 slug ft^2 = 14.5939029372 * 0.3048^2 kg m^2.
  const double slugft2 = 14.5939029372 * kFt * kFt;
  EXPECT_NEAR(v.mass.mass, 637.1595 * 14.5939029372, 1e-12 * v.mass.mass);  // units.hpp's slug agrees to 1e-12
  EXPECT_NEAR(v.mass.I_Bo_B(0, 0), 9496.0 * slugft2, 1e-12 * 1e5);
  EXPECT_NEAR(v.mass.I_Bo_B(1, 1), 55814.0 * slugft2, 1e-12 * 1e5);
  EXPECT_NEAR(v.mass.I_Bo_B(2, 2), 63100.0 * slugft2, 1e-12 * 1e5);
  EXPECT_NEAR(v.mass.I_Bo_B(0, 2), -982.0 * slugft2, 1e-12 * 1e5);
  EXPECT_EQ(v.mass.I_Bo_B(0, 1), 0.0);
  // CG at the moment reference centre (35 % MAC): the aero's reference point stays at Bo.
  EXPECT_TRUE(v.aero.params<DavemlForcesParams>().p_BoP_B.isZero(0.0));
}

TEST(DavemlMassFile, Messages) {
  const auto err = [](const std::string& mass) {
    return test::config_error_of([&] {
      load_vehicle_from_string("name: F-16\n" + mass +
                                   "reference: {area_m2: 27.870912, span_m: 9.144, chord_m: 3.450336}\n"
                                   "aerodynamics: {model: daveml, file: " +
                                   kDir + "F16_aero.dml}\n",
                               "f16.yaml");
    });
  };
  EXPECT_EQ(
      err("mass_daveml: " + kDir + "F16_inertia.dml\nmass_kg: 3\n"),
      "f16.yaml:3: mass_kg: not with mass_daveml (the DAVE-ML mass model gives the mass, the inertia and the CG)");
  EXPECT_NE(err("mass_daveml: /nonexistent.dml\n").find("f16.yaml:2: mass_daveml = /nonexistent.dml"),
            std::string::npos);
  EXPECT_NE(err("mass_daveml: " + kDir + "F16_prop.dml\n").find("no variable named totalMass"), std::string::npos);
  EXPECT_NE(err("mass_daveml: " + kDir + "\n").find("directory"), std::string::npos);
}

}  // namespace
}  // namespace uavdyn
