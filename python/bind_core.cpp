// core: the exceptions, the table of renamed names (old spellings), and the NumPy helpers of bindings.hpp.
#include <fmt/format.h>
#include <pybind11/stl.h>

#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "uavdyn/core/error.hpp"
#include "uavdyn/core/renamed_name.hpp"

namespace uavdyn::python {

namespace {

std::string shape_text(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) {
    s += fmt::format("{}{}", i ? ", " : "", a.shape(i));
  }
  return s + (a.ndim() == 1 ? ",)" : ")");
}

}  // namespace

py::ssize_t rows_of(const Array& a, const char* name, std::initializer_list<py::ssize_t> tail) {
  bool ok = a.ndim() == static_cast<py::ssize_t>(1 + tail.size());
  py::ssize_t k = 1;
  std::string want = "(N";
  for (const py::ssize_t t : tail) {
    want += fmt::format(", {}", t);
    ok = ok && a.shape(k) == t;
    ++k;
  }
  want += tail.size() == 0 ? ",)" : ")";
  if (!ok) {
    throw py::value_error(fmt::format("{} must have shape {}, got {}", name, want, shape_text(a)));
  }
  return a.shape(0);
}

void require_rows(const Array& a, const char* name, py::ssize_t n, const char* first) {
  if (a.shape(0) != n) {
    throw py::value_error(fmt::format("{} has {} rows, {} has {}", name, a.shape(0), first, n));
  }
}

std::string row_name(const char* name, py::ssize_t i, py::ssize_t n) {
  return n == 1 ? std::string(name) : fmt::format("{}[{}]", name, i);
}

void throw_bad_row(const char* name, py::ssize_t i, py::ssize_t n, const std::string& value, const std::string& rule) {
  throw ConfigError(fmt::format("{} = {}: {}", row_name(name, i, n), value, rule));
}

void require_finite_rows(const Array& a, const char* name) {
  const py::ssize_t n = a.ndim() == 0 ? 1 : a.shape(0);
  const py::ssize_t width = n == 0 ? 0 : a.size() / n;
  const double* p = a.data();
  for (py::ssize_t i = 0; i < n; ++i) {
    for (py::ssize_t k = 0; k < width; ++k) {
      if (!std::isfinite(p[i * width + k])) {
        std::string value = width == 1 || a.ndim() == 1 ? fmt::format("{}", p[i * width]) : "[";
        if (!(width == 1 || a.ndim() == 1)) {
          for (py::ssize_t j = 0; j < width; ++j) {
            value += fmt::format("{}{}", j ? ", " : "", p[i * width + j]);
          }
          value += "]";
        }
        throw_bad_row(name, i, n, value, "must be finite");
      }
    }
  }
}

py::array_t<double> new_array(std::vector<py::ssize_t> shape) { return py::array_t<double>(shape); }

py::array_t<double> array_owning(std::vector<double>&& data, std::vector<py::ssize_t> shape) {
  auto owned = std::make_unique<std::vector<double>>(std::move(data));
  double* ptr = owned->data();
  py::capsule owner(owned.get(), [](void* p) { delete static_cast<std::vector<double>*>(p); });
  owned.release();  // the capsule owns it now
  return py::array_t<double>(shape, ptr, owner);
}

void bind_core(py::module_& m) {
  // A configuration error is a ValueError, with the C++ message (file:line: key = value: rule).
  py::register_exception<ConfigError>(m, "ConfigError", PyExc_ValueError);
  m.attr("ConfigError").attr("__doc__") =
      "Bad configuration or input (uavdyn::ConfigError), a ValueError. The message names the file "
      "and line where known, the key, the value and the rule, e.g. "
      "'s.yaml:14: simulation.step_s = -1: must be finite and > 0'.";
  m.def(
      "_renamed_name",
      [](const std::string& name, const std::vector<std::string>& candidates) {
        return find_renamed_name(name, candidates);
      },
      py::arg("name"), py::arg("candidates"),
      "The new spelling of an old name when it is one of candidates (uavdyn::find_renamed_name: "
      "altitude -> h, heading -> yaw, phi/theta/psi -> roll/pitch/yaw), else None.");
}

}  // namespace uavdyn::python
