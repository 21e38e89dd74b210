// The scenario key `controller`: a control law from a DAVE-ML file (docs/scenario_format.md, "A
// DAVE-ML controller").

#include <cmath>
#include <cstddef>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "io/internal/controller_section.hpp"
#include "io/internal/daveml_file_key.hpp"
#include "uavdyn/daveml/variable_lookup.hpp"

namespace uavdyn::io_detail {

namespace {

constexpr double kDeg = M_PI / 180.0;

/// The key `file`, relative to the folder of the scenario; an input file of the scenario.
std::shared_ptr<const DavemlModel> read_law_model(const MapReader& r, Scenario& s) {
  std::string path;
  auto model = read_daveml_file(r.require("file"), &path);
  s.input_files.push_back(path);
  return model;
}

/// Throws the ConfigError of `check` (its message names the key) at `v`'s line.
template <class Check>
void located(const Value& v, Check&& check) {
  try {
    check();
  } catch (const ConfigError& e) {
    throw_config_error(v.file(), v.line(), e.what());
  }
}

/// A mapping {model input: number, in the file's units}, each entry checked as a set value of `law`.
std::vector<std::pair<std::string, double>> read_values(const Value& section, const DavemlControllerParams& law) {
  if (!section.is_map()) {
    section.fail_plain(fmt::format("expected a mapping of model inputs to values, got {}", section.describe()));
  }
  std::vector<std::pair<std::string, double>> out;
  for (const auto& kv : section.node()) {
    const std::string var = kv.first.Scalar();
    const Value v(kv.second, section.file(), section.path() + "." + var, kv.first.Mark().line + 1);
    const double value = v.number();
    located(v, [&] { check_settable_input(law.model->program, var, value, section.path()); });
    out.emplace_back(var, value);
  }
  return out;
}

/// One item of `commands`: {t_s, input, value} or {t_s, input, change}.
DavemlCommandStep read_command(const Value& item, const DavemlControllerParams& law, std::size_t index) {
  const MapReader r(item, {"t_s", "input", "value", "change"});
  DavemlCommandStep c;
  c.t_s = r.number("t_s");
  if (!(c.t_s >= 0.0)) {
    r.require("t_s").fail("must be >= 0");
  }
  c.variable = r.require("input").string();
  if (r.has("value") == r.has("change")) {
    r.fail("give exactly one of value (the input's new value) and change (added to its value at t = 0)");
  }
  c.change = r.has("change");
  const Value value = r.require(c.change ? "change" : "value");
  c.value = value.number();
  located(r.require("input"), [&] {
    check_settable_input(law.model->program, c.variable, c.value, fmt::format("controller.commands[{}].input", index));
  });
  return c;
}

/// `cross_track`: {input, course_deg, offsets: [{t_s, right_m}]}.
void read_cross_track(const Value& section, DavemlControllerParams& law) {
  const MapReader r(section, {"input", "course_deg", "offsets"});
  law.track_input = r.require("input").string();
  located(r.require("input"),
          [&] { check_settable_input(law.model->program, law.track_input, 0.0, r.path() + ".input"); });
  law.track_course = r.number("course_deg") * kDeg;
  if (const auto offsets = r.find("offsets")) {
    double last = 0.0;
    for (const Value& item : offsets->items()) {
      const MapReader o(item, {"t_s", "right_m"});
      const double t_s = o.number("t_s");
      if (!(t_s >= last)) {
        o.require("t_s").fail(fmt::format("must be >= 0 and not before the previous offset's {} s", last));
      }
      last = t_s;
      law.track_offsets.emplace_back(t_s, o.number("right_m"));
    }
  }
}

/// `trim`: {inputs: [a, b], first_set: {...}, from_trim: {input: variable}}.
DavemlLawTrimSpec read_law_trim(const Value& section, const DavemlControllerParams& law) {
  const MapReader r(section, {"inputs", "first_set", "from_trim"});
  DavemlLawTrimSpec spec;
  const Value inputs = r.require("inputs");
  const std::vector<Value> names = inputs.items();
  if (names.size() != 2) {
    inputs.fail_plain(fmt::format("{} inputs: the trim solves exactly two inputs with the pitch angle", names.size()));
  }
  spec.input_a = names[0].string();
  spec.input_b = names[1].string();
  const daveml::Program& program = law.model->program;
  for (std::size_t i = 0; i < 2; ++i) {
    located(names[i],
            [&] { check_settable_input(program, names[i].string(), 0.0, fmt::format("{}[{}]", inputs.path(), i)); });
  }
  if (const auto first = r.find("first_set")) {
    spec.first_set = read_values(*first, law);
  }
  if (const auto from = r.find("from_trim")) {
    if (!from->is_map()) {
      from->fail_plain(fmt::format("expected a mapping of model inputs to model variables, got {}", from->describe()));
    }
    for (const auto& kv : from->node()) {
      const std::string input = kv.first.Scalar();
      const Value v(kv.second, from->file(), from->path() + "." + input, kv.first.Mark().line + 1);
      located(v, [&] {
        check_settable_input(program, input, 0.0, from->path());
        (void)daveml::find_variable(program, v.string(), v.path());
      });
      spec.from_trim.emplace_back(input, v.string());
    }
  }
  located(section, [&] { spec.validate(law, r.path()); });  // names checked where they are
  return spec;
}

/// The sections a DAVE-ML controller is not flown with, each an error at its line.
void refuse_conflicts(const MapReader& r, const Value& controller, const Scenario& s, bool law_trims) {
  for (const char* key : {"autopilot", "sensors", "mission"}) {
    if (const auto v = r.find(key)) {
      v->fail_plain("not flown with a controller section, whose law sets the controls of every step (remove one)");
    }
  }
  if (const auto v = r.find("controls")) {
    v->fail_plain(
        "not flown with a controller section, whose law sets the controls of every step (set the law's "
        "inputs under controller.set or controller.commands)");
  }
  if (const auto v = r.find("sitl")) {
    v->fail_plain("uavdyn sitl takes its controls from ArduPilot, not from a controller section (remove one)");
  }
  if (law_trims && s.initial_trim) {
    throw_config_error(s.file, controller.line(),
                       "controller.trim: the scenario starts from initial.trim already; give one of the two trims");
  }
  if (s.simulation.integrator != IntegratorKind::rk4) {
    throw_config_error(s.file, controller.line(),
                       "controller: needs simulation.integrator rk4 (the law is sampled at the start of each step)");
  }
}

}  // namespace

void read_controller(const MapReader& scenario, Scenario& s) {
  const auto section = scenario.find("controller");
  if (!section) {
    return;
  }
  const MapReader r(*section, {"model", "file", "period_s", "set", "commands", "cross_track", "trim"});
  (void)r.require("model").choice<int>({{"daveml", 0}});
  ScenarioController c;
  c.law.model = read_law_model(r, s);
  c.law.period_s = r.number_or("period_s", 0.0);
  if (!(c.law.period_s >= 0.0)) {
    r.require("period_s").fail("must be >= 0 (0: sampled at every step)");
  }
  if (const auto set = r.find("set")) {
    c.law.set = read_values(*set, c.law);
  }
  if (const auto commands = r.find("commands")) {
    for (const Value& item : commands->items()) {
      c.law.commands.push_back(read_command(item, c.law, c.law.commands.size()));
    }
  }
  if (const auto cross = r.find("cross_track")) {
    read_cross_track(*cross, c.law);
  }
  if (const auto trim = r.find("trim")) {
    c.trim = read_law_trim(*trim, c.law);
  }
  refuse_conflicts(scenario, *section, s, c.trim.has_value());
  // Every input of the model fed, set, commanded or with a default: the controller's own check.
  located(*section, [&] { (void)DavemlController(c.law); });
  s.controller = std::move(c);
}

}  // namespace uavdyn::io_detail
