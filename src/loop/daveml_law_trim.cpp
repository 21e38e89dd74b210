// The two-stage trim of a DAVE-ML control law's own trim inputs (uavdyn/loop/daveml_law_trim.hpp).

#include "uavdyn/loop/daveml_law_trim.hpp"

#include <fmt/format.h>

#include "uavdyn/core/error.hpp"
#include "uavdyn/daveml/variable_lookup.hpp"

namespace uavdyn {

void DavemlLawTrimSpec::validate(const DavemlControllerParams& law, const std::string& prefix) const {
  if (!law.model) {
    throw ConfigError(fmt::format("{}: the law has no DAVE-ML model", prefix));
  }
  const daveml::Program& program = law.model->program;
  check_settable_input(program, input_a, 0.0, prefix + ".inputs[0]");
  check_settable_input(program, input_b, 0.0, prefix + ".inputs[1]");
  if (program.index(input_a) == program.index(input_b)) {
    throw ConfigError(
        fmt::format("{}.inputs: '{}' and '{}' are the same input; the trim solves two", prefix, input_a, input_b));
  }
  for (const auto& [input, value] : first_set) {
    check_settable_input(program, input, value, prefix + ".first_set");
  }
  for (const auto& [input, variable] : from_trim) {
    check_settable_input(program, input, 0.0, prefix + ".from_trim");
    (void)daveml::find_variable(program, variable, prefix + ".from_trim." + input);
  }
}

DavemlLawTrim trim_daveml_law(const Model& model, const DavemlControllerParams& law, const DavemlLawTrimSpec& spec,
                              const InitialCondition& ic) {
  spec.validate(law);
  DavemlLawTrim out;
  // 1. The first stage: the law with first_set (later entries of `set` win), without commands.
  DavemlControllerParams first = law;
  first.commands.clear();
  first.set.insert(first.set.end(), spec.first_set.begin(), spec.first_set.end());
  DavemlController first_law(first);
  const int a = first_law.find_input(spec.input_a);
  const int b = first_law.find_input(spec.input_b);
  out.first = trim_daveml(model, first_law, ic, a, b);
  out.params = law;
  if (!out.first.converged) {
    out.result = out.first;
    out.result.message = "the first stage (controller.trim.first_set) did not trim: " + out.first.message;
    return out;
  }
  // 2. The from_trim inputs at the first trim, then the trim of the law as flown from there.
  (void)first_law.calc_controls(0.0, model.calc_flight_condition(0.0, out.first.state, out.first.controls));
  for (const auto& [input, variable] : spec.from_trim) {
    const int slot = daveml::find_variable(law.model->program, variable, "controller.trim.from_trim");
    out.params.set.emplace_back(input, first_law.value(slot));
  }
  DavemlControllerParams second = out.params;
  second.commands.clear();
  DavemlController second_law(second);
  second_law.set_input(a, out.first.trim_a);
  second_law.set_input(b, out.first.trim_b);
  InitialCondition from_first = ic;
  from_first.euler.pitch = out.first.pitch;
  out.result = trim_daveml(model, second_law, from_first, a, b);
  out.params.set.emplace_back(spec.input_a, out.result.trim_a);
  out.params.set.emplace_back(spec.input_b, out.result.trim_b);
  out.params.initial_controls = out.result.controls;
  return out;
}

}  // namespace uavdyn
