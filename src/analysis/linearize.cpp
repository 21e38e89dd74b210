// Linearization by central differences (docs/models.md, "Linearization").
#include "uavdyn/analysis/linearize.hpp"

#include <string>

#include "analysis/internal/euler_form.hpp"
#include "analysis/internal/finite_difference.hpp"
#include "analysis/internal/linear_outputs.hpp"
#include "analysis/internal/residualize.hpp"
#include "uavdyn/core/error.hpp"
#include "uavdyn/dynamics/state.hpp"

namespace uavdyn {
namespace {

using internal::StepRule;

constexpr Eigen::Index kInputCount = 5;

Eigen::VectorXd to_vector(const Controls& u) {
  Eigen::VectorXd v(kInputCount);
  v << u.elevator, u.aileron, u.rudder, u.throttle, u.flaps;
  return v;
}

Controls to_controls(const Eigen::VectorXd& v) { return Controls{v[0], v[1], v[2], v[3], v[4]}; }

/// Step rules of the states of a form, by kind (internal/finite_difference.hpp).
std::vector<StepRule> state_step_rules(AttitudeForm form, Eigen::Index n) {
  std::vector<StepRule> rules;
  const int attitude_count = form == AttitudeForm::euler ? 3 : 4;
  rules.insert(rules.end(), 3, internal::kPositionStep);
  rules.insert(rules.end(), 3, internal::kVelocityStep);
  rules.insert(rules.end(), static_cast<size_t>(attitude_count), internal::kAngleStep);
  rules.insert(rules.end(), 3, internal::kRateStep);
  rules.resize(static_cast<size_t>(n), internal::kExtraStateStep);
  return rules;
}

}  // namespace

std::vector<std::string> linear_input_names() {
  return {"elevator_rad", "aileron_rad", "rudder_rad", "throttle", "flaps_rad"};
}

LinearModel linearize(const Model& model, const StateVector& x, const Controls& u, const LinearizeOptions& options) {
  if (x.size() != model.state_count()) {
    throw ConfigError("linearize: the state has " + std::to_string(x.size()) + " entries: must have " +
                      std::to_string(model.state_count()) + " (Model::state_count())");
  }
  const bool euler = options.form == AttitudeForm::euler;
  LinearModel lm;
  lm.state_names = euler ? internal::euler_state_names(model) : model.state_names();
  lm.input_names = linear_input_names();
  lm.output_names = options.outputs;
  const std::vector<internal::OutputSpec> outputs = internal::resolve_outputs(options.outputs, lm.state_names);

  const Eigen::VectorXd s0 = euler ? internal::to_euler_form(model, x) : Eigen::VectorXd(x);
  const Eigen::Index n = s0.size();
  const auto no = static_cast<Eigen::Index>(outputs.size());
  Eigen::VectorXd z0(n + kInputCount);
  z0 << s0, to_vector(u);

  // z = [s; u] -> [ds/dt; y]: A and C are the state columns, B and D the input columns.
  const auto f = [&](const Eigen::VectorXd& z) {
    const Eigen::VectorXd s = z.head(n);
    const Controls uz = to_controls(z.tail(kInputCount));
    const StateVector xz = euler ? internal::from_euler_form(model, s) : StateVector(s);
    StateVector xdot(xz.size());
    model.calc_derivative(0.0, xz, uz, StepInputs{}, xdot);
    const FlightCondition fc = model.calc_flight_condition(0.0, xz, uz, FlightConditionDetail::full);
    Eigen::VectorXd out(n + no);
    out.head(n) = euler ? internal::calc_euler_form_rate(model, s, xdot, fc) : Eigen::VectorXd(xdot);
    for (Eigen::Index i = 0; i < no; ++i) {
      out[n + i] = internal::calc_output(outputs[static_cast<size_t>(i)], s, fc);
    }
    return out;
  };

  std::vector<StepRule> rules = state_step_rules(options.form, n);
  rules.insert(rules.end(), static_cast<size_t>(kInputCount), internal::kInputStep);
  std::vector<bool> angle_rows(static_cast<size_t>(n), false);
  for (const internal::OutputSpec& o : outputs) {
    angle_rows.push_back(o.is_angle);
  }
  const Eigen::MatrixXd J = internal::calc_central_jacobian(f, z0, rules, angle_rows);
  lm.A = J.topLeftCorner(n, n);
  lm.B = J.topRightCorner(n, kInputCount);
  lm.C = J.bottomLeftCorner(no, n);
  lm.D = J.bottomRightCorner(no, kInputCount);
  return lm;
}

LinearModel longitudinal(const LinearModel& euler_form) {
  const LinearModel r = internal::residualize_extra_states(euler_form, "longitudinal");
  return internal::select_states_and_inputs(r, {"u_mps", "w_mps", "q_radps", "pitch_rad", "h_m"},
                                            {"elevator_rad", "throttle"}, "longitudinal");
}

LinearModel lateral(const LinearModel& euler_form) {
  const LinearModel r = internal::residualize_extra_states(euler_form, "lateral");
  return internal::select_states_and_inputs(r, {"v_mps", "p_radps", "r_radps", "roll_rad", "yaw_rad"},
                                            {"aileron_rad", "rudder_rad"}, "lateral");
}

}  // namespace uavdyn
