#include "uavdyn/daveml/parse.hpp"

#include <fmt/format.h>
#include <libxml/parser.h>
#include <libxml/tree.h>

#include <charconv>
#include <climits>
#include <cmath>
#include <cstring>
#include <memory>
#include <unordered_map>

#include "daveml/internal/libxml2_library.hpp"  // after libxml2's headers: loaded on first use
#include "uavdyn/core/closest_name.hpp"
#include "uavdyn/core/error.hpp"
#include "uavdyn/core/printable.hpp"

namespace uavdyn::daveml {

namespace {

/// The local name of an element (namespaces are ignored: DAVE-ML and MathML names do not clash).
std::string_view name_of(const xmlNode* n) { return reinterpret_cast<const char*>(n->name); }

int line_of(const xmlNode* n) { return static_cast<int>(xmlGetLineNo(n)); }

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) {
    return {};
  }
  const auto last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}

/// The text of n's own text and CDATA children (comments and child elements are skipped).
std::string text_of(const xmlNode* n) {
  std::string text;
  for (const xmlNode* c = n->children; c != nullptr; c = c->next) {
    if ((c->type == XML_TEXT_NODE || c->type == XML_CDATA_SECTION_NODE) && c->content != nullptr) {
      text += reinterpret_cast<const char*>(c->content);
    }
  }
  return text;
}

/// A number as the file writes it: from_chars' grammar (no locale) plus an optional leading '+'.
std::optional<double> to_number(std::string_view s) {
  s = trim(s);
  if (!s.empty() && s.front() == '+') {
    s.remove_prefix(1);
  }
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) {
    return std::nullopt;
  }
  return v;
}

/// The element children of n.
std::vector<const xmlNode*> elements_of(const xmlNode* n) {
  std::vector<const xmlNode*> out;
  for (const xmlNode* c = n->children; c != nullptr; c = c->next) {
    if (c->type == XML_ELEMENT_NODE) {
      out.push_back(c);
    }
  }
  return out;
}

const xmlNode* child(const xmlNode* n, std::string_view name) {
  for (const xmlNode* c = n->children; c != nullptr; c = c->next) {
    if (c->type == XML_ELEMENT_NODE && name_of(c) == name) {
      return c;
    }
  }
  return nullptr;
}

std::optional<std::string> attribute(const xmlNode* n, const char* name) {
  xmlChar* v = xmlGetProp(n, reinterpret_cast<const xmlChar*>(name));
  if (v == nullptr) {
    return std::nullopt;
  }
  std::string s(reinterpret_cast<const char*>(v));
  xmlFree(v);
  return s;
}

/// Operators by element name, with their operand counts (max -1: any number).
struct OpInfo {
  Op op;
  int min_args, max_args;
};

const std::unordered_map<std::string_view, OpInfo>& operators() {
  static const std::unordered_map<std::string_view, OpInfo> table = {
      {"plus", {Op::plus, 1, -1}},    {"minus", {Op::minus, 1, 2}},     {"times", {Op::times, 1, -1}},
      {"divide", {Op::divide, 2, 2}}, {"power", {Op::power, 2, 2}},     {"abs", {Op::abs, 1, 1}},
      {"root", {Op::root, 1, 1}},     {"exp", {Op::exp, 1, 1}},         {"ln", {Op::ln, 1, 1}},
      {"log", {Op::log, 1, 1}},       {"sin", {Op::sin, 1, 1}},         {"cos", {Op::cos, 1, 1}},
      {"tan", {Op::tan, 1, 1}},       {"arcsin", {Op::arcsin, 1, 1}},   {"arccos", {Op::arccos, 1, 1}},
      {"arctan", {Op::arctan, 1, 1}}, {"min", {Op::min, 1, -1}},        {"max", {Op::max, 1, -1}},
      {"floor", {Op::floor, 1, 1}},   {"ceiling", {Op::ceiling, 1, 1}}, {"eq", {Op::eq, 2, 2}},
      {"neq", {Op::neq, 2, 2}},       {"lt", {Op::lt, 2, 2}},           {"leq", {Op::leq, 2, 2}},
      {"gt", {Op::gt, 2, 2}},         {"geq", {Op::geq, 2, 2}},         {"and", {Op::and_, 1, -1}},
      {"or", {Op::or_, 1, -1}},       {"not", {Op::not_, 1, 1}},
  };
  return table;
}

std::vector<std::string> operator_names() {
  std::vector<std::string> names;
  for (const auto& [k, v] : operators()) {
    names.emplace_back(k);
  }
  names.insert(names.end(), {"apply", "ci", "cn", "piecewise", "piece", "otherwise", "csymbol", "pi", "exponentiale",
                             "true", "false", "logbase", "degree", "sqrt"});
  return names;
}

constexpr std::string_view kAtan2Url = "function_spaces.html#atan2";

class Parser {
 public:
  explicit Parser(const std::string& file) : file_(file) {}

  [[noreturn]] void fail(const xmlNode* n, const std::string& what) const {
    throw ConfigError(fmt::format("{}:{}: {}", file_, n != nullptr ? line_of(n) : 0, what));
  }

  double number(const xmlNode* n, std::string_view text, const std::string& what) const {
    const auto v = to_number(text);
    if (!v) {
      fail(n, fmt::format("{} = '{}': must be a finite number", what, printable(trim(text), 40)));
    }
    return *v;
  }

  std::optional<double> number_attribute(const xmlNode* n, const char* name, const std::string& owner) const {
    const auto s = attribute(n, name);
    if (!s) {
      return std::nullopt;
    }
    return number(n, *s, fmt::format("{} {}", owner, name));
  }

  std::vector<double> number_list(const xmlNode* n, const std::string& what) const {
    std::vector<double> out;
    // Text children only: comments between the numbers (as the F-16 tables have) are skipped.
    const std::string text = text_of(n);
    std::size_t i = 0;
    while (i < text.size()) {
      const std::size_t j = text.find_first_of(", \t\r\n", i);
      const std::string_view item =
          std::string_view(text).substr(i, j == std::string::npos ? std::string::npos : j - i);
      if (!trim(item).empty()) {
        out.push_back(number(n, item, fmt::format("{} value {}", what, out.size() + 1)));
      }
      if (j == std::string::npos) {
        break;
      }
      i = j + 1;
    }
    return out;
  }

  std::string required(const xmlNode* n, const char* name, std::string_view element) const {
    auto v = attribute(n, name);
    if (!v || trim(*v).empty()) {
      fail(n, fmt::format("<{}> has no {} attribute: it is required", element, name));
    }
    return std::string(trim(*v));
  }

  Expr expression(const xmlNode* n, const std::string& var) const {
    Expr e;
    e.line = line_of(n);
    const std::string_view name = name_of(n);
    if (name == "cn") {
      e.op = Op::constant;
      e.value = number(n, text_of(n), fmt::format("variableDef '{}': <cn>", var));
      return e;
    }
    if (name == "ci") {
      e.op = Op::variable;
      e.var = std::string(trim(text_of(n)));
      if (e.var.empty()) {
        fail(n, fmt::format("variableDef '{}': an empty <ci>: it must name a varID", var));
      }
      return e;
    }
    if (name == "pi" || name == "exponentiale" || name == "true" || name == "false") {
      e.op = Op::constant;
      e.value = name == "pi" ? M_PI : name == "exponentiale" ? M_E : name == "true" ? 1.0 : 0.0;
      return e;
    }
    if (name == "piecewise") {
      return piecewise(n, var);
    }
    if (name != "apply") {
      unknown(n, var);
    }
    const auto kids = elements_of(n);
    if (kids.empty()) {
      fail(n, fmt::format("variableDef '{}': an empty <apply>: it needs an operator", var));
    }
    const xmlNode* op = kids.front();
    const std::string_view op_name = name_of(op);
    if (op_name == "piecewise") {  // <apply><piecewise>...</piecewise></apply>, as the F-16 files write it
      if (kids.size() != 1) {
        fail(n, fmt::format("variableDef '{}': <piecewise> in an <apply> takes no operands", var));
      }
      return piecewise(op, var);
    }
    OpInfo info{};
    if (op_name == "csymbol") {
      const std::string url = attribute(op, "definitionURL").value_or("");
      const std::string text(trim(text_of(op)));
      if (url.find(kAtan2Url) == std::string::npos && text != "atan2") {
        fail(op, fmt::format("variableDef '{}': unknown csymbol '{}' (definitionURL '{}'): the only S-119 "
                             "function-space csymbol is atan2",
                             var, printable(text, 40), printable(url, 80)));
      }
      info = {Op::atan2, 2, 2};
    } else if (op_name == "sqrt") {
      info = {Op::sqrt, 1, 1};
    } else {
      const auto it = operators().find(op_name);
      if (it == operators().end()) {
        unknown(op, var);
      }
      info = it->second;
    }
    e.op = info.op;
    for (std::size_t k = 1; k < kids.size(); ++k) {
      const std::string_view kn = name_of(kids[k]);
      if ((kn == "logbase" && e.op == Op::log) || (kn == "degree" && e.op == Op::root)) {
        if (k != 1 || elements_of(kids[k]).size() != 1) {
          fail(kids[k], fmt::format("variableDef '{}': <{}> must come first and hold one expression", var, kn));
        }
        e.args.push_back(expression(elements_of(kids[k]).front(), var));
        e.has_qualifier = true;
        continue;
      }
      e.args.push_back(expression(kids[k], var));
    }
    const int count = static_cast<int>(e.args.size()) - (e.has_qualifier ? 1 : 0);
    if (count < info.min_args || (info.max_args >= 0 && count > info.max_args)) {
      const std::string rule = info.max_args < 0                ? fmt::format("at least {}", info.min_args)
                               : info.min_args == info.max_args ? fmt::format("{}", info.min_args)
                                                                : fmt::format("{} or {}", info.min_args, info.max_args);
      fail(op, fmt::format("variableDef '{}': <{}> has {} operands: it takes {}", var, op_name, count, rule));
    }
    return e;
  }

  Expr piecewise(const xmlNode* n, const std::string& var) const {
    Expr e;
    e.op = Op::piecewise;
    e.line = line_of(n);
    bool seen_otherwise = false;
    for (const xmlNode* k : elements_of(n)) {
      const std::string_view kn = name_of(k);
      const auto parts = elements_of(k);
      if (kn == "piece" && !seen_otherwise) {
        if (parts.size() != 2) {
          fail(k, fmt::format("variableDef '{}': <piece> has {} elements: it takes a value and a condition", var,
                              parts.size()));
        }
        Expr p;
        p.op = Op::piece;
        p.line = line_of(k);
        p.args.push_back(expression(parts[0], var));
        p.args.push_back(expression(parts[1], var));
        e.args.push_back(std::move(p));
      } else if (kn == "otherwise" && !seen_otherwise) {
        if (parts.size() != 1) {
          fail(k, fmt::format("variableDef '{}': <otherwise> has {} elements: it takes one value", var, parts.size()));
        }
        Expr o;
        o.op = Op::otherwise;
        o.line = line_of(k);
        o.args.push_back(expression(parts[0], var));
        e.args.push_back(std::move(o));
        seen_otherwise = true;
      } else if (kn == "piece" || kn == "otherwise") {
        fail(k, fmt::format("variableDef '{}': <{}> after <otherwise>: <otherwise> must be last", var, kn));
      } else {
        unknown(k, var);
      }
    }
    if (e.args.empty()) {
      fail(n, fmt::format("variableDef '{}': an empty <piecewise>", var));
    }
    return e;
  }

  [[noreturn]] void unknown(const xmlNode* n, const std::string& var) const {
    const std::string name(name_of(n));
    const auto guess = find_closest_name(name, operator_names());
    fail(n, fmt::format("variableDef '{}': unknown MathML element <{}>{}", var, printable(name, 40),
                        guess ? fmt::format(" (did you mean <{}>?)", *guess) : std::string()));
  }

  VariableDef variable(const xmlNode* n) const {
    VariableDef v;
    v.line = line_of(n);
    v.id = required(n, "varID", "variableDef");
    v.name = attribute(n, "name").value_or(v.id);
    v.units = attribute(n, "units").value_or("");
    const std::string owner = fmt::format("variableDef '{}':", v.id);
    v.initial_value = number_attribute(n, "initialValue", owner);
    v.min_value = number_attribute(n, "minValue", owner);
    v.max_value = number_attribute(n, "maxValue", owner);
    if (v.min_value && v.max_value && *v.min_value > *v.max_value) {
      fail(n, fmt::format("{} minValue {} > maxValue {}: the limits are reversed", owner, *v.min_value, *v.max_value));
    }
    for (const xmlNode* k : elements_of(n)) {
      const std::string_view kn = name_of(k);
      if (kn == "isInput") {
        v.is_input = true;
      } else if (kn == "isOutput") {
        v.is_output = true;
      } else if (kn == "calculation") {
        const xmlNode* math = child(k, "math");
        const auto parts = math != nullptr ? elements_of(math) : std::vector<const xmlNode*>{};
        if (parts.size() != 1) {
          fail(k, fmt::format("{} <calculation> must hold one <math> with one expression", owner));
        }
        v.calculation = expression(parts.front(), v.id);
      }
    }
    return v;
  }

  BreakpointDef breakpoint(const xmlNode* n) const {
    BreakpointDef b;
    b.line = line_of(n);
    b.id = required(n, "bpID", "breakpointDef");
    b.name = attribute(n, "name").value_or(b.id);
    b.units = attribute(n, "units").value_or("");
    const xmlNode* vals = child(n, "bpVals");
    if (vals == nullptr) {
      fail(n, fmt::format("breakpointDef '{}' has no <bpVals>", b.id));
    }
    b.values = number_list(vals, fmt::format("breakpointDef '{}'", b.id));
    return b;
  }

  GriddedTableDef table(const xmlNode* n) const {
    GriddedTableDef t;
    t.line = line_of(n);
    t.id = attribute(n, "gtID").value_or("");
    t.name = attribute(n, "name").value_or(t.id);
    const std::string label = fmt::format("griddedTableDef '{}'", t.id.empty() ? t.name : t.id);
    const xmlNode* refs = child(n, "breakpointRefs");
    if (refs == nullptr) {
      fail(n, label + " has no <breakpointRefs>");
    }
    for (const xmlNode* r : elements_of(refs)) {
      if (name_of(r) == "bpRef") {
        t.bp_ids.push_back(required(r, "bpID", "bpRef"));
      }
    }
    const xmlNode* data = child(n, "dataTable");
    if (data == nullptr) {
      fail(n, label + " has no <dataTable>");
    }
    t.values = number_list(data, label);
    return t;
  }

  IndependentVarRef independent(const xmlNode* n) const {
    IndependentVarRef r;
    r.line = line_of(n);
    r.var = required(n, "varID", "independentVarRef");
    const std::string owner = fmt::format("independentVarRef '{}':", r.var);
    r.min = number_attribute(n, "min", owner);
    r.max = number_attribute(n, "max", owner);
    const std::string ex = attribute(n, "extrapolate").value_or("neither");
    if (ex == "min" || ex == "both") {
      r.extrapolate_min = true;
    }
    if (ex == "max" || ex == "both") {
      r.extrapolate_max = true;
    }
    if (ex != "neither" && ex != "min" && ex != "max" && ex != "both") {
      fail(n, fmt::format("{} extrapolate = '{}': must be one of neither, min, max, both", owner, printable(ex, 40)));
    }
    const std::string in = attribute(n, "interpolate").value_or("linear");
    if (in == "linear") {
      r.interpolation = Interpolation::linear;
    } else if (in == "floor") {
      r.interpolation = Interpolation::floor;
    } else if (in == "ceiling") {
      r.interpolation = Interpolation::ceiling;
    } else if (in == "discrete") {
      r.interpolation = Interpolation::discrete;
    } else {
      fail(n, fmt::format("{} interpolate = '{}': must be one of linear, floor, ceiling, discrete "
                          "(quadraticSpline and cubicSpline are not supported)",
                          owner, printable(in, 40)));
    }
    return r;
  }

  Function function(const xmlNode* n) const {
    Function f;
    f.line = line_of(n);
    f.name = attribute(n, "name").value_or("");
    for (const xmlNode* k : elements_of(n)) {
      const std::string_view kn = name_of(k);
      if (kn == "independentVarRef") {
        f.independents.push_back(independent(k));
      } else if (kn == "dependentVarRef") {
        f.dependent = required(k, "varID", "dependentVarRef");
      } else if (kn == "independentVarPts" || kn == "dependentVarPts") {
        fail(k, fmt::format("function '{}': <{}> (the simple table form) is not supported", f.name, kn));
      } else if (kn == "functionDefn") {
        for (const xmlNode* d : elements_of(k)) {
          const std::string_view dn = name_of(d);
          if (dn == "griddedTableRef") {
            f.table_ref = required(d, "gtID", "griddedTableRef");
          } else if (dn == "griddedTableDef") {
            f.table = table(d);
          } else if (dn == "ungriddedTableRef" || dn == "ungriddedTableDef") {
            fail(d, fmt::format("function '{}': <{}> is not supported yet", f.name, dn));
          }
        }
      }
    }
    if (f.dependent.empty()) {
      fail(n, fmt::format("function '{}' has no <dependentVarRef>", f.name));
    }
    if (!f.table && f.table_ref.empty()) {
      fail(n, fmt::format("function '{}' has no table (griddedTableDef or griddedTableRef)", f.name));
    }
    return f;
  }

  Signal signal(const xmlNode* n) const {
    Signal s;
    s.line = line_of(n);
    if (const xmlNode* k = child(n, "signalName")) {
      s.name = std::string(trim(text_of(k)));
    }
    if (const xmlNode* k = child(n, "varID")) {
      s.id = std::string(trim(text_of(k)));
    }
    if (const xmlNode* k = child(n, "signalUnits")) {
      s.units = std::string(trim(text_of(k)));
    }
    const std::string label = fmt::format("signal '{}'", s.name.empty() ? s.id : s.name);
    if (s.name.empty() && s.id.empty()) {
      fail(n, "a <signal> with neither <signalName> nor <varID>");
    }
    const xmlNode* v = child(n, "signalValue");
    if (v == nullptr) {
      fail(n, label + " has no <signalValue>");
    }
    s.value = number(v, text_of(v), label + " value");
    if (const xmlNode* t = child(n, "tol")) {
      s.tol = number(t, text_of(t), label + " tol");
      if (!(*s.tol >= 0.0)) {
        fail(t, fmt::format("{} tol = {}: must be >= 0", label, *s.tol));
      }
    }
    return s;
  }

  StaticShot shot(const xmlNode* n) const {
    StaticShot s;
    s.line = line_of(n);
    s.name = attribute(n, "name").value_or("");
    const auto read = [&](const char* section, std::vector<Signal>& into) {
      if (const xmlNode* k = child(n, section)) {
        for (const xmlNode* sig : elements_of(k)) {
          if (name_of(sig) == "signal") {
            into.push_back(signal(sig));
          }
        }
      }
    };
    read("checkInputs", s.inputs);
    read("internalValues", s.internals);
    read("checkOutputs", s.outputs);
    return s;
  }

  Document document(const xmlNode* root) const {
    Document d;
    d.file = file_;
    for (const xmlNode* k : elements_of(root)) {
      const std::string_view kn = name_of(k);
      if (kn == "fileHeader") {
        d.model_name = attribute(k, "name").value_or("");
      } else if (kn == "variableDef") {
        d.variables.push_back(variable(k));
      } else if (kn == "breakpointDef") {
        d.breakpoints.push_back(breakpoint(k));
      } else if (kn == "griddedTableDef") {
        d.tables.push_back(table(k));
      } else if (kn == "ungriddedTableDef") {
        fail(k, "<ungriddedTableDef> is not supported yet");
      } else if (kn == "function") {
        d.functions.push_back(function(k));
      } else if (kn == "checkData") {
        for (const xmlNode* s : elements_of(k)) {
          if (name_of(s) == "staticShot") {
            d.shots.push_back(shot(s));
          }
        }
      }
    }
    return d;
  }

 private:
  const std::string& file_;
};

/// The first error of a parse (libxml2 keeps only the last, which after a broken tag is often
/// "premature end of data" at the end of the file).
struct FirstError {
  bool set = false;
  int line = 0;
  std::string message;
};

void keep_first_error(void* user, xmlErrorPtr e) {
  auto* ctxt = static_cast<xmlParserCtxtPtr>(user);
  auto* first = ctxt != nullptr ? static_cast<FirstError*>(ctxt->_private) : nullptr;
  if (first != nullptr && !first->set && e != nullptr && e->level >= XML_ERR_ERROR) {
    first->set = true;
    first->line = e->line;
    first->message = e->message != nullptr ? e->message : "";
  }
}

struct DocFree {
  void operator()(xmlDoc* d) const { xmlFreeDoc(d); }
};
struct CtxtFree {
  void operator()(xmlParserCtxt* c) const { xmlFreeParserCtxt(c); }
};

}  // namespace

Document parse_document(std::string_view xml, const std::string& file) {
  const std::string shown = printable(file, 256);
  if (trim(xml).empty()) {
    throw ConfigError(fmt::format("{}:1: the file is empty: a DAVE-ML file must hold a <DAVEfunc> element", shown));
  }
  if (xml.size() > static_cast<std::size_t>(INT_MAX)) {
    throw ConfigError(fmt::format("{}: too large for the XML reader", shown));
  }
  const std::unique_ptr<xmlParserCtxt, CtxtFree> ctxt(xmlNewParserCtxt());
  if (!ctxt) {
    throw ConfigError(fmt::format("{}: the XML reader could not start", shown));
  }
  FirstError first;
  ctxt->_private = &first;
  ctxt->sax->serror = keep_first_error;
  // No network, no DTD loading or entity substitution from outside the text, no messages on stderr.
  const int options = XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING | XML_PARSE_BIG_LINES;
  const std::unique_ptr<xmlDoc, DocFree> doc(
      xmlCtxtReadMemory(ctxt.get(), xml.data(), static_cast<int>(xml.size()), nullptr, nullptr, options));
  if (!doc) {
    const xmlError* err = xmlCtxtGetLastError(ctxt.get());
    if (!first.set && err != nullptr) {
      first = {true, err->line, err->message != nullptr ? err->message : ""};
    }
    std::string reason = first.message.empty() ? "unknown reason" : first.message;
    while (!reason.empty() && (reason.back() == '\n' || reason.back() == ' ')) {
      reason.pop_back();
    }
    throw ConfigError(fmt::format("{}:{}: not well-formed XML: {}", shown, first.line, printable(reason, 160)));
  }
  const xmlNode* root = xmlDocGetRootElement(doc.get());
  if (root == nullptr || name_of(root) != "DAVEfunc") {
    throw ConfigError(fmt::format("{}:{}: the root element is <{}>: a DAVE-ML file's root must be <DAVEfunc>", shown,
                                  root != nullptr ? line_of(root) : 1,
                                  root != nullptr ? printable(name_of(root), 40) : std::string("none")));
  }
  return Parser(shown).document(root);
}

}  // namespace uavdyn::daveml
