#pragma once
/// @file
/// Strict reading of YAML configuration files (yaml-cpp), with messages that name the place.
///
/// Every value read keeps the file, the 1-based line of its key and its dotted key path, so that
/// each ConfigError reads "<file>:<line>: <key path>[ = <value as written>]: <rule>". A mapping is
/// read through a MapReader that is told its allowed keys up front: any other key is an error
/// with a "did you mean" suggestion, so a misspelt key is never silently ignored. Numbers must be
/// plain (unquoted) finite numbers; booleans true/false; vectors lists of exactly 3 numbers.
///
/// Internal to the io area: yaml-cpp does not appear in the public headers.
///
/// yaml-cpp pitfall: a map iterator's `operator->` returns a temporary proxy, so
/// `const YAML::Node& k = it->first;` dangles at the end of the statement (GCC 12 warns with
/// -Wdangling-pointer; AddressSanitizer reports stack-use-after-scope). Iterate with
/// `for (const auto& kv : node)`, whose element is a value kept alive for the loop body.

#include <fmt/format.h>

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "uavdyn/core/error.hpp"
#include "uavdyn/math/types.hpp"

namespace uavdyn::io_detail {

/// Throws ConfigError "<file>:<line>: <message>" (or "<file>: <message>" when line <= 0).
[[noreturn]] void throw_config_error(const std::string& file, int line, const std::string& message);

/// Reads and parses a YAML file holding one document. Throws ConfigError when the file does not
/// exist, is a directory or cannot be read, when the YAML is malformed (with the line yaml-cpp
/// reports), or when it holds more than one document. An empty file gives a null node.
/// The file is read with read_input_file (include/uavdyn/io/input_file.hpp): a path that is not a
/// regular file, or is larger than kMaxInputFileBytes, fails with its reason.
YAML::Node load_yaml_file(const std::string& path);

/// Parses YAML text holding one document, with load_yaml_file's rules and messages; `path` names
/// the text in messages.
YAML::Node parse_yaml_text(const std::string& text, const std::string& path);

/// The number of documents in `text`, counted with yaml-cpp's event parser and stopped at `cap`.
/// yaml-cpp 0.7's LoadAll loops for ever on a text that starts with a flow indicator outside a
/// flow collection (",a", "!x,"): its parser returns an empty document without consuming the token,
/// again and again (found by fuzzing). The count stops at the cap instead. Throws yaml-cpp's
/// exceptions for malformed YAML.
int count_documents(const std::string& text, int cap);

/// Whether `first`, the first document that yaml-cpp parsed from `text`, is provably the text's
/// only one, so that the documents need not be counted by a second parse (issue #22, start-up:
/// the count was half of `uavdyn sim`'s YAML time). True for a block mapping whose first key is at
/// column 0 in a text with no line that starts with "---", "..." or "%": yaml-cpp ends such a
/// mapping only at the end of the stream or at a document marker or directive at the start of a
/// line (a flow indicator or a dedent at column 0 is an error inside it). False does not mean
/// that there are more documents: the text is then counted.
bool is_only_document(const YAML::Node& first, std::string_view text);

class MapReader;
class Value;

/// The top-level node of a file as a Value with the key path "" (its keys then have paths
/// "simulation", "mass_kg"). Throws "<file>:1: the file is empty ..." for an empty file.
Value make_root_value(const YAML::Node& node, const std::string& file);

/// A node of a file with where it is: the file, the line of its key and its key path.
class Value {
 public:
  Value(YAML::Node node, std::string file, std::string path, int line)
      : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)), line_(line) {}

  const YAML::Node& node() const { return node_; }
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  int line() const { return line_; }

  bool is_scalar() const { return node_.IsScalar(); }
  bool is_map() const { return node_.IsMap(); }

  /// The value as written in the file (scalars), for messages.
  std::string text() const;

  /// A plain, finite number. Rejects quoted strings, words, .nan/.inf, lists and mappings.
  double number() const;
  /// A number that is also >= lo and <= hi; the rule names the range.
  double number_in(double lo, double hi) const;
  /// A number that is also > 0.
  double positive() const;
  /// true or false (also True/TRUE/False/FALSE).
  bool boolean() const;
  /// A non-empty scalar.
  std::string string() const;
  /// A list of exactly 3 numbers, e.g. [0, 6.096, 0]; `what` names the components in messages.
  Vec3 vec3(std::string_view what = "x, y, z") const;

  /// The elements of a list, each with its path "<path>[i]" and line ("expected a list, got ...").
  std::vector<Value> items() const;

  /// One of the allowed words; otherwise "... = <word>: must be one of a, b, c".
  template <class E>
  E choice(std::initializer_list<std::pair<std::string_view, E>> allowed) const {
    const std::string word = string();
    std::string list;
    for (const auto& [name, value] : allowed) {
      if (word == name) {
        return value;
      }
      list += list.empty() ? "" : ", ";
      list += name;
    }
    fail(fmt::format("must be one of {}", list));
  }

  /// Throws "<file>:<line>: <path> = <text>: <rule>" (scalars) or "<file>:<line>: <path>: <rule>".
  [[noreturn]] void fail(std::string_view rule) const;
  /// Throws "<file>:<line>: <path>: <rule>", never quoting the value.
  [[noreturn]] void fail_plain(std::string_view rule) const;

  /// What the node is, for messages: "'abc'", "a list of 2 items", "a mapping", "nothing (null)".
  std::string describe() const;

 private:
  YAML::Node node_;
  std::string file_;
  std::string path_;
  int line_;
};

/// A mapping with a fixed set of allowed keys. The constructor rejects keys that are not allowed
/// (suggesting the closest allowed one), duplicate keys and keys that are not plain words.
class MapReader {
 public:
  /// `value` must be a mapping (else "expected a mapping, got ..."). An old spelling of an allowed
  /// key (core/renamed_name.hpp) fails as "unknown key 'CLq' in aerodynamics (renamed: use 'C_L_q')".
  MapReader(const Value& value, std::initializer_list<std::string_view> allowed);

  const Value& self() const { return self_; }
  const std::string& file() const { return self_.file(); }
  const std::string& path() const { return self_.path(); }

  /// Key path of a key of this mapping ("simulation.step_s"; "step_s" at the top level).
  std::string child_path(std::string_view key) const;

  bool has(std::string_view key) const { return find_entry(key) != nullptr; }
  /// The value of an optional key.
  std::optional<Value> find(std::string_view key) const;
  /// The value of a required key: "<file>:<line>: missing required key '<path>.<key>'".
  Value require(std::string_view key) const;

  /// Shorthands for the value of a key.
  double number(std::string_view key) const { return require(key).number(); }
  double number_or(std::string_view key, double fallback) const;
  double positive(std::string_view key) const { return require(key).positive(); }
  double positive_or(std::string_view key, double fallback) const;
  bool boolean_or(std::string_view key, bool fallback) const;
  Vec3 vec3_or(std::string_view key, const Vec3& fallback, std::string_view what = "x, y, z") const;

  /// A key that is allowed in the mapping but not with the choice made: error when present,
  /// "<file>:<line>: <path>.<key>: <reason>".
  void forbid(std::string_view key, std::string_view reason) const;

  /// Calls `check(prefix)`, a validate() of a parameter struct, with a marker prefix; a
  /// ConfigError it throws, "<prefix>.<key> = <value>: <rule>", is thrown again as
  /// "<file>:<line of key>: <path>.<key> = <value>: <rule>". `aliases` maps a key name that the
  /// validate() message uses to the key of the file ({"inertia", "inertia_kgm2"}); the key may be
  /// dotted ("stop.min_h_m") to reach into a nested mapping.
  template <class Check>
  void validated(Check&& check,
                 std::initializer_list<std::pair<std::string_view, std::string_view>> aliases = {}) const {
    try {
      check(std::string(kMarker));
    } catch (const ConfigError& e) {
      rethrow_located(e.what(), aliases);
    }
  }

  /// Throws "<file>:<line>: <path>: <rule>" at this mapping's line.
  [[noreturn]] void fail(std::string_view rule) const { self_.fail_plain(rule); }

 private:
  struct Entry {
    std::string key;
    YAML::Node value;
    int line;
  };
  static constexpr std::string_view kMarker = "@";

  const Entry* find_entry(std::string_view key) const;
  /// Line of a (possibly dotted) key below this mapping, or this mapping's line when absent.
  int find_line(std::string_view dotted_key) const;
  [[noreturn]] void rethrow_located(const std::string& message,
                                    std::initializer_list<std::pair<std::string_view, std::string_view>> aliases) const;

  Value self_;
  std::vector<Entry> entries_;
  std::vector<std::string> allowed_;
};

}  // namespace uavdyn::io_detail
