// The ordered (name, value) record of a result.
#include "uavdyn/core/record.hpp"

#include <cmath>
#include <stdexcept>

namespace uavdyn {

Record::Record() = default;
Record::Record(const Record&) = default;
Record::Record(Record&&) noexcept = default;
Record& Record::operator=(const Record&) = default;
Record& Record::operator=(Record&&) noexcept = default;
Record::~Record() = default;

const std::vector<Record::Field>& Record::fields() const { return fields_; }
std::size_t Record::size() const { return fields_.size(); }
bool Record::operator==(const Record& other) const { return fields_ == other.fields_; }

Record& Record::add(std::string name, RecordValue value) {
  if (contains(name)) {
    throw std::logic_error("Record::add: the name '" + name + "' is already in the record");
  }
  fields_.emplace_back(std::move(name), std::move(value));
  return *this;
}

bool Record::contains(std::string_view name) const {
  for (const Field& f : fields_) {
    if (f.first == name) {
      return true;
    }
  }
  return false;
}

const RecordValue& Record::at(std::string_view name) const {
  for (const Field& f : fields_) {
    if (f.first == name) {
      return f.second;
    }
  }
  throw std::out_of_range("Record::at: no field '" + std::string(name) + "'");
}

RecordValue finite_or_null(double x) { return std::isfinite(x) ? RecordValue(x) : RecordValue(RecordNull{}); }

RecordMatrix matrix_rows(const Eigen::MatrixXd& M) {
  RecordMatrix rows(static_cast<std::size_t>(M.rows()));
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    std::vector<double>& row = rows[static_cast<std::size_t>(i)];
    row.resize(static_cast<std::size_t>(M.cols()));
    for (Eigen::Index j = 0; j < M.cols(); ++j) {
      row[static_cast<std::size_t>(j)] = M(i, j);
    }
  }
  return rows;
}

std::vector<double> vector_values(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }

Record named_numbers(const std::vector<std::string>& names, const std::vector<double>& values) {
  if (names.size() != values.size()) {
    throw std::logic_error("named_numbers: " + std::to_string(names.size()) + " names for " +
                           std::to_string(values.size()) + " values");
  }
  Record r;
  for (std::size_t i = 0; i < names.size(); ++i) {
    r.add(names[i], values[i]);
  }
  return r;
}

}  // namespace uavdyn
