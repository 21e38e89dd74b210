#include "io/internal/yaml_reader.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <system_error>

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>

#include "io/internal/suggest.hpp"
#include "uavdyn/core/printable.hpp"
#include "uavdyn/core/renamed_name.hpp"
#include "uavdyn/io/input_file.hpp"

namespace uavdyn::io_detail {

namespace fs = std::filesystem;

void throw_config_error(const std::string& file, int line, const std::string& message) {
  if (line > 0) {
    throw ConfigError(fmt::format("{}:{}: {}", file, line, message));
  }
  throw ConfigError(fmt::format("{}: {}", file, message));
}

YAML::Node load_yaml_file(const std::string& path) { return parse_yaml_text(read_input_file(path), path); }

namespace {

/// Receives a document's events and drops them: for counting documents.
class DroppingHandler final : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

}  // namespace

int count_documents(const std::string& text, int cap) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  DroppingHandler handler;
  int n = 0;
  while (n < cap && parser.HandleNextDocument(handler)) {
    ++n;
  }
  return n;
}

namespace {

/// Whether a line of `text` starts with a document marker ("---", "...") or a directive ("%").
bool has_marker_line(std::string_view text) {
  for (std::size_t at = 0; at < text.size();) {
    const std::string_view line = text.substr(at);
    if (line.front() == '%' || line.substr(0, 3) == "---" || line.substr(0, 3) == "...") {
      return true;
    }
    const std::size_t end = text.find_first_of("\n\r", at);
    if (end == std::string_view::npos) {
      break;
    }
    at = end + 1;
  }
  return false;
}

}  // namespace

bool is_only_document(const YAML::Node& first, std::string_view text) {
  if (!first.IsMap() || first.Style() != YAML::EmitterStyle::Block || first.size() == 0) {
    return false;
  }
  const YAML::Mark key = first.begin()->first.Mark();
  return !key.is_null() && key.column == 0 && !has_marker_line(text);
}

YAML::Node parse_yaml_text(const std::string& text, const std::string& path) {
  constexpr int kDocumentCap = 1000;  // no configuration file holds this many documents
  int documents = 0;
  YAML::Node root(YAML::NodeType::Null);
  try {
    root = YAML::Load(text);
    documents = is_only_document(root, text) ? 1 : count_documents(text, kDocumentCap);
    if (documents != 1) {
      root = YAML::Node(YAML::NodeType::Null);
    }
  } catch (const YAML::DeepRecursion& e) {
    throw_config_error(path, e.mark.is_null() ? 0 : e.mark.line + 1,
                       "malformed YAML: nested too deeply (lists or mappings inside each other more than the "
                       "parser's limit of about 2,000 levels)");
  } catch (const YAML::Exception& e) {
    throw_config_error(path, e.mark.is_null() ? 0 : e.mark.line + 1,
                       fmt::format("malformed YAML: {}", printable(e.msg, 200)));
  }
  if (documents >= kDocumentCap) {
    throw_config_error(path, 1,
                       "malformed YAML: the parser makes no progress (a ',' or another flow indicator outside a "
                       "[list] or {mapping}?)");
  }
  if (documents > 1) {
    throw_config_error(path, 0, fmt::format("holds {} YAML documents (separated by ---): expected one", documents));
  }
  return root;
}

// ------------------------------------------------------------------------------------------------
// Value
// ------------------------------------------------------------------------------------------------

namespace {

bool is_quoted(const YAML::Node& node) { return node.Tag() == "!"; }

/// A scalar with an explicit tag (!!str, !!int, !custom): yaml-cpp keeps the text, so without this
/// check `!!str 5` would read as the number 5 although the tag says it is a string.
bool is_tagged(const YAML::Node& node) { return node.Tag() != "?" && node.Tag() != "!" && !node.Tag().empty(); }

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

// The YAML 1.2 core-schema spellings of NaN and infinity, and the words from_chars would take.
bool is_non_finite_word(std::string_view s) {
  std::string t = lower(s);
  if (!t.empty() && (t.front() == '+' || t.front() == '-')) {
    t.erase(0, 1);
  }
  return t == ".nan" || t == ".inf" || t == "nan" || t == "inf" || t == "infinity";
}

}  // namespace

std::string Value::text() const { return node_.IsScalar() ? node_.Scalar() : std::string(); }

std::string Value::describe() const {
  switch (node_.Type()) {
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      return "nothing (null)";
    case YAML::NodeType::Sequence:
      return fmt::format("a list of {} item{}", node_.size(), node_.size() == 1 ? "" : "s");
    case YAML::NodeType::Map:
      return "a mapping";
    case YAML::NodeType::Scalar:
      break;
  }
  return fmt::format("'{}'", printable(node_.Scalar()));
}

void Value::fail(std::string_view rule) const {
  if (node_.IsScalar() && !path_.empty()) {
    throw_config_error(file_, line_, fmt::format("{} = {}: {}", path_, printable(node_.Scalar()), rule));
  }
  fail_plain(rule);
}

void Value::fail_plain(std::string_view rule) const {
  if (path_.empty()) {
    throw_config_error(file_, line_, std::string(rule));
  }
  throw_config_error(file_, line_, fmt::format("{}: {}", path_, rule));
}

double Value::number() const {
  if (!node_.IsScalar()) {
    fail_plain(fmt::format("expected a number, got {}", describe()));
  }
  const std::string& s = node_.Scalar();
  if (is_quoted(node_)) {
    fail(fmt::format("expected a number, got the quoted string \"{}\"", printable(s)));
  }
  if (is_tagged(node_)) {
    fail_plain(
        fmt::format("expected a plain number, got a value with the YAML tag {} (write the number "
                    "without a tag)",
                    printable(node_.Tag())));
  }
  if (is_non_finite_word(s)) {
    fail("must be finite (NaN and infinity are not allowed)");
  }
  std::string_view digits = s;
  if (!digits.empty() && digits.front() == '+') {  // YAML allows a leading +, from_chars does not
    digits.remove_prefix(1);
  }
  double value = 0.0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (ec == std::errc::result_out_of_range) {
    fail("out of the range of a double");
  }
  if (ec != std::errc() || end != digits.data() + digits.size() || digits.empty()) {
    fail("expected a number");
  }
  if (!std::isfinite(value)) {
    fail("must be finite");
  }
  return value;
}

double Value::number_in(double lo, double hi) const {
  const double v = number();
  if (!(v >= lo && v <= hi)) {
    fail(fmt::format("must be in [{}, {}]", lo, hi));
  }
  return v;
}

double Value::positive() const {
  const double v = number();
  if (!(v > 0.0)) {
    fail("must be finite and > 0");
  }
  return v;
}

bool Value::boolean() const {
  if (!node_.IsScalar()) {
    fail_plain(fmt::format("expected true or false, got {}", describe()));
  }
  if (is_quoted(node_) || is_tagged(node_)) {
    fail("expected true or false, got a quoted or tagged value");
  }
  const std::string t = lower(node_.Scalar());
  if (t == "true") {
    return true;
  }
  if (t == "false") {
    return false;
  }
  fail("expected true or false");
}

std::string Value::string() const {
  if (!node_.IsScalar()) {
    fail_plain(fmt::format("expected a word or a string, got {}", describe()));
  }
  if (node_.Scalar().empty()) {
    fail_plain("must not be empty");
  }
  return node_.Scalar();
}

Vec3 Value::vec3(std::string_view what) const {
  if (!node_.IsSequence() || node_.size() != 3) {
    fail_plain(fmt::format("expected a list of 3 numbers [{}], got {}", what, describe()));
  }
  Vec3 v;
  for (std::size_t i = 0; i < 3; ++i) {
    const YAML::Node item = node_[i];
    const int item_line = item.Mark().is_null() ? line_ : item.Mark().line + 1;
    v[static_cast<Eigen::Index>(i)] = Value(item, file_, fmt::format("{}[{}]", path_, i), item_line).number();
  }
  return v;
}

std::vector<Value> Value::items() const {
  if (!node_.IsSequence()) {
    fail_plain(fmt::format("expected a list, got {}", describe()));
  }
  std::vector<Value> out;
  for (std::size_t i = 0; i < node_.size(); ++i) {
    const YAML::Node item = node_[i];
    const int item_line = item.Mark().is_null() ? line_ : item.Mark().line + 1;
    out.emplace_back(item, file_, fmt::format("{}[{}]", path_, i), item_line);
  }
  return out;
}

// ------------------------------------------------------------------------------------------------
// MapReader
// ------------------------------------------------------------------------------------------------

Value make_root_value(const YAML::Node& node, const std::string& file) {
  if (node.IsNull()) {
    throw_config_error(file, 1, "the file is empty: expected a mapping of keys");
  }
  return Value(node, file, "", node.Mark().is_null() ? 1 : node.Mark().line + 1);
}

MapReader::MapReader(const Value& value, std::initializer_list<std::string_view> allowed) : self_(value) {
  for (std::string_view a : allowed) {
    allowed_.emplace_back(a);
  }
  if (!self_.is_map()) {
    self_.fail_plain(fmt::format("expected a mapping, got {}", self_.describe()));
  }
  const std::string where = path().empty() ? std::string("at the top level") : fmt::format("in {}", path());
  for (const auto& kv : self_.node()) {
    const YAML::Node& key = kv.first;
    const int line = key.Mark().is_null() ? self_.line() : key.Mark().line + 1;
    if (!key.IsScalar()) {
      throw_config_error(file(), line, fmt::format("keys {} must be plain words", where));
    }
    const std::string& name = key.Scalar();
    if (is_tagged(key) || is_quoted(key)) {
      throw_config_error(
          file(), line,
          fmt::format("key '{}' {}: keys must be plain words (no quotes or tags)", printable(name), where));
    }
    if (std::find(allowed_.begin(), allowed_.end(), name) == allowed_.end()) {
      // The closest allowed key, or the closest old name of one, reported as its new name.
      std::vector<std::string> candidates = allowed_;
      for (std::string& old_name : find_old_names(allowed_)) {
        candidates.push_back(std::move(old_name));
      }
      std::optional<std::string> guess = find_closest_key(name, candidates);
      if (guess) {
        if (std::optional<std::string> renamed_to = find_renamed_name(*guess, allowed_)) {
          guess = std::move(renamed_to);
        }
      }
      std::string message = fmt::format("unknown key '{}' {}", printable(name), where);
      const std::string renamed_as = renamed_hint(name, allowed_);
      message += !renamed_as.empty() ? renamed_as
                 : guess             ? fmt::format(" (did you mean '{}'?)", *guess)
                                     : fmt::format(" (allowed: {})", fmt::join(allowed_, ", "));
      throw_config_error(file(), line, message);
    }
    if (const Entry* first = find_entry(name)) {
      throw_config_error(file(), line,
                         fmt::format("duplicate key '{}' {} (first given on line {})", name, where, first->line));
    }
    entries_.push_back(Entry{name, kv.second, line});
  }
}

std::string MapReader::child_path(std::string_view key) const {
  return path().empty() ? std::string(key) : fmt::format("{}.{}", path(), key);
}

const MapReader::Entry* MapReader::find_entry(std::string_view key) const {
  for (const Entry& e : entries_) {
    if (e.key == key) {
      return &e;
    }
  }
  return nullptr;
}

std::optional<Value> MapReader::find(std::string_view key) const {
  if (const Entry* e = find_entry(key)) {
    return Value(e->value, file(), child_path(key), e->line);
  }
  return std::nullopt;
}

Value MapReader::require(std::string_view key) const {
  if (std::optional<Value> v = find(key)) {
    return *v;
  }
  throw_config_error(file(), self_.line(), fmt::format("missing required key '{}'", child_path(key)));
}

double MapReader::number_or(std::string_view key, double fallback) const {
  const std::optional<Value> v = find(key);
  return v ? v->number() : fallback;
}

double MapReader::positive_or(std::string_view key, double fallback) const {
  const std::optional<Value> v = find(key);
  return v ? v->positive() : fallback;
}

bool MapReader::boolean_or(std::string_view key, bool fallback) const {
  const std::optional<Value> v = find(key);
  return v ? v->boolean() : fallback;
}

Vec3 MapReader::vec3_or(std::string_view key, const Vec3& fallback, std::string_view what) const {
  const std::optional<Value> v = find(key);
  return v ? v->vec3(what) : fallback;
}

void MapReader::forbid(std::string_view key, std::string_view reason) const {
  if (const std::optional<Value> v = find(key)) {
    v->fail_plain(reason);
  }
}

int MapReader::find_line(std::string_view dotted_key) const {
  const std::size_t dot = dotted_key.find('.');
  const Entry* e = find_entry(dotted_key.substr(0, dot));
  if (e == nullptr) {
    return self_.line();
  }
  if (dot == std::string_view::npos || !e->value.IsMap()) {
    return e->line;
  }
  // Look one level further down: the nested mapping's own key lines.
  const std::string_view rest = dotted_key.substr(dot + 1);
  for (const auto& kv : e->value) {
    if (kv.first.IsScalar() && rest.substr(0, rest.find('.')) == kv.first.Scalar() && !kv.first.Mark().is_null()) {
      return kv.first.Mark().line + 1;
    }
  }
  return e->line;
}

void MapReader::rethrow_located(const std::string& message,
                                std::initializer_list<std::pair<std::string_view, std::string_view>> aliases) const {
  const std::string prefix = std::string(kMarker) + ".";
  if (message.rfind(prefix, 0) != 0) {
    fail(message);
  }
  const std::string rest = message.substr(prefix.size());
  const std::size_t key_end = std::min(rest.find(' '), rest.find(':'));
  std::string key = rest.substr(0, key_end);
  const std::string tail = key_end == std::string::npos ? std::string() : rest.substr(key_end);
  for (const auto& [from, to] : aliases) {
    if (key == from) {
      key = std::string(to);
      break;
    }
  }
  throw_config_error(file(), find_line(key), child_path(key) + tail);
}

}  // namespace uavdyn::io_detail
