#include "analysis/internal/linear_outputs.hpp"

#include <array>
#include <string_view>

#include "uavdyn/core/error.hpp"
#include "uavdyn/frames/wind_triangle.hpp"
#include "uavdyn/math/euler.hpp"

namespace uavdyn::internal {
namespace {

struct DerivedName {
  std::string_view name;
  DerivedOutput output;
  bool is_angle;
};

constexpr std::array<DerivedName, 12> kDerived = {{
    {"airspeed_mps", DerivedOutput::airspeed, false},
    {"alpha_rad", DerivedOutput::alpha, true},
    {"beta_rad", DerivedOutput::beta, true},
    {"gamma_rad", DerivedOutput::gamma, true},
    {"course_rad", DerivedOutput::course, true},
    {"h_m", DerivedOutput::h, false},
    {"roll_rad", DerivedOutput::roll, true},
    {"pitch_rad", DerivedOutput::pitch, true},
    {"yaw_rad", DerivedOutput::yaw, true},
    {"p_radps", DerivedOutput::p, false},
    {"q_radps", DerivedOutput::q, false},
    {"r_radps", DerivedOutput::r, false},
}};

std::string valid_names(const std::vector<std::string>& state_names) {
  std::string s;
  for (const DerivedName& d : kDerived) {
    s += std::string(d.name) + ", ";
  }
  s += "or a state:";
  for (const std::string& n : state_names) {
    s += " " + n;
  }
  return s;
}

}  // namespace

std::vector<OutputSpec> resolve_outputs(const std::vector<std::string>& names,
                                        const std::vector<std::string>& state_names) {
  std::vector<OutputSpec> specs;
  for (const std::string& name : names) {
    OutputSpec spec;
    bool found = false;
    for (const DerivedName& d : kDerived) {
      if (d.name == name) {
        spec.derived = d.output;
        spec.is_angle = d.is_angle;
        found = true;
        break;
      }
    }
    for (size_t i = 0; !found && i < state_names.size(); ++i) {
      if (state_names[i] == name) {
        spec.state_index = static_cast<int>(i);
        found = true;
      }
    }
    if (!found) {
      throw ConfigError("linearize: outputs: unknown output '" + name + "': must be one of " +
                        valid_names(state_names));
    }
    specs.push_back(spec);
  }
  return specs;
}

double calc_output(const OutputSpec& spec, const Eigen::VectorXd& s, const FlightCondition& fc) {
  if (spec.state_index >= 0) {
    return s[spec.state_index];
  }
  switch (spec.derived) {
    case DerivedOutput::airspeed:
      return fc.air.airspeed;
    case DerivedOutput::alpha:
      return fc.air.alpha;
    case DerivedOutput::beta:
      return fc.air.beta;
    case DerivedOutput::gamma:
      return calc_wind_triangle(fc.v_NB_N, fc.v_NA_N, fc.R_NB).gamma;
    case DerivedOutput::course:
      return calc_wind_triangle(fc.v_NB_N, fc.v_NA_N, fc.R_NB).course;
    case DerivedOutput::h:
      return fc.geo.h;
    case DerivedOutput::roll:
      return calc_euler_from_R_NB(fc.R_NB).roll;
    case DerivedOutput::pitch:
      return calc_euler_from_R_NB(fc.R_NB).pitch;
    case DerivedOutput::yaw:
      return calc_euler_from_R_NB(fc.R_NB).yaw;
    case DerivedOutput::p:
      return fc.w_NB_B.x();
    case DerivedOutput::q:
      return fc.w_NB_B.y();
    case DerivedOutput::r:
      return fc.w_NB_B.z();
  }
  return 0.0;
}

}  // namespace uavdyn::internal
