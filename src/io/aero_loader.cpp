// The `aerodynamics:` mapping of a vehicle: the section's keys, and the readers of its models
// constant, beard_mclain and table, registered in src/io/component_kinds.cpp
// (docs/scenario_format.md, "aerodynamics").

#include <cmath>
#include <cstddef>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include "io/internal/component_kinds.hpp"
#include "io/internal/sections.hpp"
#include "uavdyn/core/limits.hpp"
#include "uavdyn/math/types.hpp"

namespace uavdyn::io_detail {

namespace {

// Keys of each model, in the notation of Beard & McLain (C_<axis>[_<variable>]) for all three
// (the mapping allows their union; a key of another model is an error that names the models it
// belongs to). Shared by all: model, damping_min_airspeed_mps, reference_point_m and the damping
// derivatives C_ell_p, C_ell_r, C_m_q, C_n_p, C_n_r.
constexpr std::string_view kConstantAndTable[] = {"C_D", "C_Y", "C_L", "C_ell", "C_m", "C_n"};
constexpr std::string_view kTableAndBeardMcLain[] = {"C_D_q", "C_Y_p", "C_Y_r", "C_L_q"};
constexpr std::string_view kTableOnly[] = {"force_axes"};
constexpr std::string_view kBeardMcLainOnly[] = {
    "C_L_0",       "C_L_alpha",  "C_L_delta_e",   "C_D_0",         "C_D_alpha", "C_D_p",       "C_D_delta_e",
    "C_m_0",       "C_m_alpha",  "C_m_delta_e",   "C_Y_0",         "C_Y_beta",  "C_Y_delta_a", "C_Y_delta_r",
    "C_ell_0",     "C_ell_beta", "C_ell_delta_a", "C_ell_delta_r", "C_n_0",     "C_n_beta",    "C_n_delta_a",
    "C_n_delta_r", "M",          "alpha0_deg",    "alpha0_rad",    "e_oswald",  "drag_model"};

template <std::size_t N>
void forbid_all(const MapReader& r, const std::string_view (&keys)[N], std::string_view reason) {
  for (std::string_view k : keys) {
    r.forbid(k, reason);
  }
}

}  // namespace

// ------------------------------------------------------------------------------------------------
// constant

ConstantAeroParams read_constant(const MapReader& r) {
  forbid_all(r, kTableOnly, "applies only to model table");
  forbid_all(r, kTableAndBeardMcLain, "applies only to models table and beard_mclain");
  forbid_all(r, kBeardMcLainOnly, "applies only to model beard_mclain");
  ConstantAeroParams a;
  a.C_D = r.number_or("C_D", 0.0);
  a.C_Y = r.number_or("C_Y", 0.0);
  a.C_L = r.number_or("C_L", 0.0);
  a.C_ell = r.number_or("C_ell", 0.0);
  a.C_m = r.number_or("C_m", 0.0);
  a.C_n = r.number_or("C_n", 0.0);
  a.C_ell_p = r.number_or("C_ell_p", 0.0);
  a.C_ell_r = r.number_or("C_ell_r", 0.0);
  a.C_m_q = r.number_or("C_m_q", 0.0);
  a.C_n_p = r.number_or("C_n_p", 0.0);
  a.C_n_r = r.number_or("C_n_r", 0.0);
  a.damping_min_airspeed = r.number_or("damping_min_airspeed_mps", a.damping_min_airspeed);
  a.p_BoP_B = r.vec3_or("reference_point_m", Vec3::Zero(), "x, y, z in B");
  r.validated([&](const std::string& prefix) { a.validate(prefix); });
  return a;
}

// ------------------------------------------------------------------------------------------------
// beard_mclain

BeardMcLainAeroParams read_beard_mclain(const MapReader& r) {
  forbid_all(r, kConstantAndTable, "applies only to models constant and table");
  forbid_all(r, kTableOnly, "applies only to model table");
  BeardMcLainAeroParams a;
  if (const auto drag = r.find("drag_model")) {
    a.drag_model = drag->choice<BeardMcLainDragModel>(
        {{"quadratic_polar", BeardMcLainDragModel::quadratic_polar}, {"linear", BeardMcLainDragModel::linear}});
  }
  if (a.drag_model == BeardMcLainDragModel::quadratic_polar) {
    r.forbid("C_D_0", "applies only to drag_model linear (the quadratic polar uses C_D_p and e_oswald)");
    r.forbid("C_D_alpha", "applies only to drag_model linear (the quadratic polar uses C_D_p and e_oswald)");
  } else {
    r.forbid("C_D_p", "applies only to drag_model quadratic_polar (the linear model uses C_D_0 and C_D_alpha)");
    r.forbid("e_oswald", "applies only to drag_model quadratic_polar (the linear model uses C_D_0 and C_D_alpha)");
  }
  const std::pair<std::string_view, double*> coefficients[] = {{"C_L_0", &a.C_L_0},
                                                               {"C_L_alpha", &a.C_L_alpha},
                                                               {"C_L_q", &a.C_L_q},
                                                               {"C_L_delta_e", &a.C_L_delta_e},
                                                               {"C_D_0", &a.C_D_0},
                                                               {"C_D_alpha", &a.C_D_alpha},
                                                               {"C_D_p", &a.C_D_p},
                                                               {"C_D_q", &a.C_D_q},
                                                               {"C_D_delta_e", &a.C_D_delta_e},
                                                               {"C_m_0", &a.C_m_0},
                                                               {"C_m_alpha", &a.C_m_alpha},
                                                               {"C_m_q", &a.C_m_q},
                                                               {"C_m_delta_e", &a.C_m_delta_e},
                                                               {"C_Y_0", &a.C_Y_0},
                                                               {"C_Y_beta", &a.C_Y_beta},
                                                               {"C_Y_p", &a.C_Y_p},
                                                               {"C_Y_r", &a.C_Y_r},
                                                               {"C_Y_delta_a", &a.C_Y_delta_a},
                                                               {"C_Y_delta_r", &a.C_Y_delta_r},
                                                               {"C_ell_0", &a.C_ell_0},
                                                               {"C_ell_beta", &a.C_ell_beta},
                                                               {"C_ell_p", &a.C_ell_p},
                                                               {"C_ell_r", &a.C_ell_r},
                                                               {"C_ell_delta_a", &a.C_ell_delta_a},
                                                               {"C_ell_delta_r", &a.C_ell_delta_r},
                                                               {"C_n_0", &a.C_n_0},
                                                               {"C_n_beta", &a.C_n_beta},
                                                               {"C_n_p", &a.C_n_p},
                                                               {"C_n_r", &a.C_n_r},
                                                               {"C_n_delta_a", &a.C_n_delta_a},
                                                               {"C_n_delta_r", &a.C_n_delta_r}};
  for (const auto& [key, field] : coefficients) {
    *field = r.number_or(key, 0.0);
  }
  a.M = r.number_or("M", a.M);
  const auto alpha0_deg = r.find("alpha0_deg");
  const auto alpha0_rad = r.find("alpha0_rad");
  if (alpha0_deg && alpha0_rad) {
    (alpha0_deg->line() > alpha0_rad->line() ? *alpha0_deg : *alpha0_rad)
        .fail_plain("give the stall angle once, as alpha0_deg or as alpha0_rad");
  }
  if (alpha0_deg) {
    const double deg = alpha0_deg->number();
    if (!(deg > 0.0 && deg < 90.0)) {
      alpha0_deg->fail("must be in (0, 90) deg");
    }
    a.alpha0 = deg * kRadPerDeg;
  } else if (alpha0_rad) {
    a.alpha0 = alpha0_rad->number();
  }
  a.e = r.number_or("e_oswald", a.e);
  a.damping_min_airspeed = r.number_or("damping_min_airspeed_mps", a.damping_min_airspeed);
  a.p_BoP_B = r.vec3_or("reference_point_m", Vec3::Zero(), "x, y, z in B");
  r.validated([&](const std::string& prefix) { a.validate(prefix); },
              {{"alpha0", alpha0_deg ? "alpha0_deg" : "alpha0_rad"}, {"e", "e_oswald"}});
  return a;
}

// ------------------------------------------------------------------------------------------------
// table

namespace {

bool is_angle(AeroVariable v) { return v != AeroVariable::mach; }

/// One axis {variable, breakpoints_deg | breakpoints_rad | breakpoints}.
void read_axis(const Value& item, AeroTableParams& t) {
  const MapReader r(item, {"variable", "breakpoints_deg", "breakpoints_rad", "breakpoints"});
  const Value var = r.require("variable");
  const AeroVariable v = var.choice<AeroVariable>({{"alpha", AeroVariable::alpha},
                                                   {"beta", AeroVariable::beta},
                                                   {"mach", AeroVariable::mach},
                                                   {"elevator", AeroVariable::elevator},
                                                   {"aileron", AeroVariable::aileron},
                                                   {"rudder", AeroVariable::rudder},
                                                   {"flaps", AeroVariable::flaps}});
  for (std::size_t d = 0; d < t.variables.size(); ++d) {
    if (t.variables[d] == v) {
      var.fail(fmt::format("the table already has an axis over {} (axes[{}])", to_string(v), d));
    }
  }
  double scale = 1.0;
  std::optional<Value> list;
  if (is_angle(v)) {
    r.forbid("breakpoints", fmt::format("{} is an angle: give breakpoints_deg or breakpoints_rad", to_string(v)));
    const auto deg = r.find("breakpoints_deg");
    const auto rad = r.find("breakpoints_rad");
    if (deg && rad) {
      rad->fail_plain("give the breakpoints once, as breakpoints_deg or as breakpoints_rad");
    }
    if (!deg && !rad) {
      r.fail(fmt::format("missing the breakpoints of {}: breakpoints_deg or breakpoints_rad", to_string(v)));
    }
    list = deg ? deg : rad;
    scale = deg ? kRadPerDeg : 1.0;
  } else {
    r.forbid("breakpoints_deg", "mach has no unit: give breakpoints");
    r.forbid("breakpoints_rad", "mach has no unit: give breakpoints");
    list = r.require("breakpoints");
  }
  const std::vector<Value> items = list->items();
  if (items.size() < 2) {
    list->fail_plain(
        fmt::format("{} breakpoint{}: a table needs at least 2 per axis", items.size(), items.size() == 1 ? "" : "s"));
  }
  std::vector<double> bp;
  double previous = 0.0;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const double x = items[i].number();
    if (i > 0 && !(x > previous)) {
      items[i].fail(fmt::format("must be greater than the breakpoint before it ({})", items[i - 1].text()));
    }
    previous = x;
    bp.push_back(x * scale);
  }
  t.variables.push_back(v);
  t.table.breakpoints.push_back(std::move(bp));
}

/// One table {axes: [...], values: [...]}.
AeroTableParams read_table(const Value& item) {
  const MapReader r(item, {"axes", "values"});
  AeroTableParams t;
  const Value axes = r.require("axes");
  const std::vector<Value> axis_items = axes.items();
  if (axis_items.empty() || axis_items.size() > static_cast<std::size_t>(LookupTable::kMaxDims)) {
    axes.fail_plain(fmt::format("{} axes: a table has 1 to {}", axis_items.size(), LookupTable::kMaxDims));
  }
  std::size_t expected = 1;
  std::string shape;
  for (const Value& a : axis_items) {
    read_axis(a, t);
    const std::size_t n = t.table.breakpoints.back().size();
    shape += fmt::format("{}{}", shape.empty() ? "" : " x ", n);
    if (n > kMaxTableValues || expected > kMaxTableValues / n) {  // checked before it can wrap around
      axes.fail_plain(fmt::format("a grid of {} points or more: more than the limit of {} values per table "
                                  "(docs/limits.md)",
                                  shape, kMaxTableValues));
    }
    expected *= n;
  }
  if (axis_items.size() == 1) {
    shape += "-point";
  }
  const Value values = r.require("values");
  const std::vector<Value> value_items = values.items();
  if (value_items.size() != expected) {
    values.fail_plain(fmt::format("{} values for a {} grid: must be {} (one per grid point, last axis fastest)",
                                  value_items.size(), shape, expected));
  }
  for (const Value& v : value_items) {
    t.table.values.push_back(v.number());
  }
  r.validated([&](const std::string& prefix) { t.validate(prefix); });
  return t;
}

std::vector<AeroTableParams> read_tables(const MapReader& r, std::string_view key) {
  std::vector<AeroTableParams> out;
  if (const auto list = r.find(key)) {
    for (const Value& item : list->items()) {
      out.push_back(read_table(item));
    }
  }
  return out;
}

}  // namespace

TableAeroParams read_table_aero(const MapReader& r) {
  forbid_all(r, kBeardMcLainOnly, "applies only to model beard_mclain");
  TableAeroParams a;
  if (const auto axes = r.find("force_axes")) {
    a.force_axes =
        axes->choice<AeroForceAxes>({{"wind", AeroForceAxes::wind}, {"stability", AeroForceAxes::stability}});
  }
  a.C_D = read_tables(r, "C_D");
  a.C_Y = read_tables(r, "C_Y");
  a.C_L = read_tables(r, "C_L");
  a.C_ell = read_tables(r, "C_ell");
  a.C_m = read_tables(r, "C_m");
  a.C_n = read_tables(r, "C_n");
  a.C_D_q = r.number_or("C_D_q", 0.0);
  a.C_Y_p = r.number_or("C_Y_p", 0.0);
  a.C_Y_r = r.number_or("C_Y_r", 0.0);
  a.C_L_q = r.number_or("C_L_q", 0.0);
  a.C_ell_p = r.number_or("C_ell_p", 0.0);
  a.C_ell_r = r.number_or("C_ell_r", 0.0);
  a.C_m_q = r.number_or("C_m_q", 0.0);
  a.C_n_p = r.number_or("C_n_p", 0.0);
  a.C_n_r = r.number_or("C_n_r", 0.0);
  a.damping_min_airspeed = r.number_or("damping_min_airspeed_mps", a.damping_min_airspeed);
  a.p_BoP_B = r.vec3_or("reference_point_m", Vec3::Zero(), "x, y, z in B");
  r.validated([&](const std::string& prefix) { a.validate(prefix); });
  return a;
}

ComponentConfig read_aerodynamics(const Value& value) {
  const MapReader r(value,
                    {"model", "damping_min_airspeed_mps", "reference_point_m",
                     // all models
                     "C_ell_p", "C_ell_r", "C_m_q", "C_n_p", "C_n_r",
                     // constant and table
                     "C_D", "C_Y", "C_L", "C_ell", "C_m", "C_n",
                     // table and beard_mclain
                     "C_D_q", "C_Y_p", "C_Y_r", "C_L_q",
                     // table
                     "force_axes",
                     // beard_mclain
                     "C_L_0", "C_L_alpha", "C_L_delta_e", "C_D_0", "C_D_alpha", "C_D_p", "C_D_delta_e", "C_m_0",
                     "C_m_alpha", "C_m_delta_e", "C_Y_0", "C_Y_beta", "C_Y_delta_a", "C_Y_delta_r", "C_ell_0",
                     "C_ell_beta", "C_ell_delta_a", "C_ell_delta_r", "C_n_0", "C_n_beta", "C_n_delta_a", "C_n_delta_r",
                     "M", "alpha0_deg", "alpha0_rad", "e_oswald", "drag_model",
                     // daveml
                     "file", "inputs", "outputs"});
  const ComponentKind& kind = choose_component_kind("aerodynamics", r.require("model"));
  if (kind.model != "daveml") {
    forbid_all(r, kDavemlKeys, "applies only to model daveml");
  }
  return kind.read(kind, r);
}

}  // namespace uavdyn::io_detail
