#pragma once
/// @file
/// One record per result (CONVENTIONS, "Examples to follow"): the names and values of a result
/// (a trim, a linear model, a mode, the transfer-function coefficients, a scenario's resolved
/// settings) in a fixed order, written once at library level (uavdyn/analysis/records.hpp,
/// uavdyn/io/scenario_record.hpp) and serialized by one generic function per front end: the
/// CLI's JSON (apps/uavdyn/record_json.cpp) and Python's dicts (python/record_dict.cpp). A name
/// carries its unit where it could be ambiguous (CONVENTIONS, "Units"): `h_m`, `airspeed_mps`,
/// `roll_rad`; values are SI and rad.
///
/// No JSON or Python here: a Record is a plain ordered list of (name, value).

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include <Eigen/Dense>

namespace uavdyn {

class Record;
struct RecordValue;

/// The rows of a matrix, each the same length (row-major, as JSON and NumPy's tolist() write it).
using RecordMatrix = std::vector<std::vector<double>>;

/// "No value" (JSON null, Python None): e.g. the radius of straight flight, the damping ratio of
/// a zero eigenvalue.
struct RecordNull {
  bool operator==(const RecordNull&) const = default;
};

/// An ordered list of (name, value), names unique. Built with add(), read with fields() or at().
class Record {
 public:
  using Field = std::pair<std::string, RecordValue>;

  Record();
  Record(const Record&);
  Record(Record&&) noexcept;
  Record& operator=(const Record&);
  Record& operator=(Record&&) noexcept;
  ~Record();

  /// Appends `name` = `value`; throws std::logic_error for a name already in the record (a
  /// programming error: each name is written once).
  Record& add(std::string name, RecordValue value);

  /// The fields in the order they were added.
  const std::vector<Field>& fields() const;
  std::size_t size() const;
  bool contains(std::string_view name) const;
  /// The value of `name`; throws std::out_of_range naming it when there is none.
  const RecordValue& at(std::string_view name) const;

  bool operator==(const Record& other) const;

 private:
  std::vector<Field> fields_;
};

/// One value of a record: null, a bool, an integer (a count), a number, a string, a list of
/// numbers, a list of strings (names), a matrix, a nested record or a list of records. Made
/// implicitly from any of them (an int becomes an integer, a const char* a string).
struct RecordValue {
  using Variant = std::variant<RecordNull, bool, std::int64_t, double, std::string, std::vector<double>,
                               std::vector<std::string>, RecordMatrix, Record, std::vector<Record>>;
  Variant value;

  RecordValue() = default;
  RecordValue(RecordNull) {}
  RecordValue(bool b) : value(b) {}
  RecordValue(int i) : value(static_cast<std::int64_t>(i)) {}
  RecordValue(std::int64_t i) : value(i) {}
  RecordValue(double x) : value(x) {}
  RecordValue(std::string s) : value(std::move(s)) {}
  RecordValue(std::string_view s) : value(std::string(s)) {}
  RecordValue(const char* s) : value(std::string(s)) {}
  RecordValue(std::vector<double> v) : value(std::move(v)) {}
  RecordValue(std::vector<std::string> v) : value(std::move(v)) {}
  RecordValue(RecordMatrix m) : value(std::move(m)) {}
  RecordValue(Record r) : value(std::move(r)) {}
  RecordValue(std::vector<Record> v) : value(std::move(v)) {}

  template <class T>
  bool holds() const {
    return std::holds_alternative<T>(value);
  }
  template <class T>
  const T& get() const {
    return std::get<T>(value);
  }
  bool operator==(const RecordValue&) const = default;
};

/// `x` when finite, else null (JSON has no NaN or infinity).
RecordValue finite_or_null(double x);

/// The rows of `M` (M.rows() lists of M.cols() numbers).
RecordMatrix matrix_rows(const Eigen::MatrixXd& M);

/// The entries of a vector as a list of numbers.
std::vector<double> vector_values(const Eigen::VectorXd& v);

/// A record of numbers with the given names (names.size() == values.size(), else
/// std::logic_error): e.g. the residuals by name.
Record named_numbers(const std::vector<std::string>& names, const std::vector<double>& values);

}  // namespace uavdyn
