// The vehicle key `mass_daveml`: mass, inertia and CG from a DAVE-ML mass model.

#include <algorithm>
#include <cctype>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "io/internal/daveml_file_key.hpp"
#include "io/internal/daveml_mass.hpp"
#include "uavdyn/daveml/units.hpp"

namespace uavdyn::io_detail {

namespace {

bool same_name(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
         });
}

}  // namespace

std::pair<MassProperties, Vec3> read_daveml_mass(const Value& entry) {
  // A file name, or {file, set: {variable: value in the file's units}}.
  std::optional<MapReader> map;
  if (entry.is_map()) {
    map.emplace(entry, std::initializer_list<std::string_view>{"file", "set"});
  }
  const Value file = map ? map->require("file") : entry;
  const std::shared_ptr<const DavemlModel> model = read_daveml_file(file);
  const daveml::Program& program = model->program;
  daveml::ProgramData data = program.make_data();
  if (map) {
    if (const auto set = map->find("set")) {
      if (!set->is_map()) {
        set->fail_plain(fmt::format("expected a mapping of model inputs to values, got {}", set->describe()));
      }
      for (const auto& kv : set->node()) {
        const std::string var = kv.first.Scalar();
        const Value v(kv.second, set->file(), set->path() + "." + var, kv.first.Mark().line + 1);
        const auto slot = program.find(var);
        const auto& inputs = program.inputs();
        if (!slot || std::find(inputs.begin(), inputs.end(), *slot) == inputs.end()) {
          v.fail_plain(fmt::format("the model {} has no input '{}' (varID or name)", program.file(), var));
        }
        data.values[static_cast<std::size_t>(*slot)] = v.number();
      }
    }
  }
  program.evaluate(data);
  // The SI value of the variable of standard name `standard`, or `fallback` (required without one).
  const auto get = [&](std::string_view standard, std::optional<double> fallback) {
    for (int slot = 0; slot < program.variable_count(); ++slot) {
      const daveml::VariableInfo& v = program.variable(slot);
      if (!same_name(v.name, standard)) {
        continue;
      }
      double si = 0.0;
      try {
        si = daveml::to_si(data.values[static_cast<std::size_t>(slot)], v.units);
      } catch (const ConfigError& e) {
        file.fail(fmt::format("{}: variable '{}' ({}): {}", program.file(), v.id, v.name, e.what()));
      }
      if (!std::isfinite(si)) {
        file.fail(fmt::format("{}: variable '{}' ({}) is {} at the inputs' defaults: must be finite", program.file(),
                              v.id, v.name, si));
      }
      return si;
    }
    if (!fallback) {
      file.fail(fmt::format("{}: no variable named {} (the S-119 standard name of a mass model's output)",
                            program.file(), standard));
    }
    return *fallback;
  };
  MassProperties m;
  m.mass = get("totalMass", std::nullopt);
  m.I_Bo_B = make_inertia(get("bodyMomentOfInertia_Roll", std::nullopt), get("bodyMomentOfInertia_Pitch", std::nullopt),
                          get("bodyMomentOfInertia_Yaw", std::nullopt), get("bodyProductOfInertia_XY", 0.0),
                          get("bodyProductOfInertia_YZ", 0.0), get("bodyProductOfInertia_ZX", 0.0));
  const Vec3 p_RC_B(get("bodyPositionOfCmWrtMrc_X", 0.0), get("bodyPositionOfCmWrtMrc_Y", 0.0),
                    get("bodyPositionOfCmWrtMrc_Z", 0.0));
  return {m, p_RC_B};
}

}  // namespace uavdyn::io_detail
