#pragma once
// The pieces of the uavdyn._uavdyn extension module: one bind_<area>.cpp per area of the library
// (CONVENTIONS: Layout), called in order by module.cpp, plus the small NumPy helpers they share.
//
// Python names follow the C++ names with a unit suffix where the unit could be ambiguous
// (CONVENTIONS: Units): Controls::elevator is `elevator_rad`, SimSettings::step is `step_s`.
// Arrays are float64, C-contiguous, one row per point; quaternions scalar first.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstddef>
#include <initializer_list>
#include <string>
#include <vector>

namespace uavdyn::python {

namespace py = pybind11;

/// A float64 C-contiguous array; other dtypes and layouts are converted on the way in.
using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// Checks that `a` has shape (N, tail...) and returns N; otherwise ValueError
/// "<name> must have shape (N, 3), got (4, 2)".
py::ssize_t rows_of(const Array& a, const char* name, std::initializer_list<py::ssize_t> tail = {});

/// Checks that every array has `n` rows: ValueError "<name> has 4 rows, <first> has 5".
void require_rows(const Array& a, const char* name, py::ssize_t n, const char* first);

/// A new, uninitialized float64 array of the given shape.
py::array_t<double> new_array(std::vector<py::ssize_t> shape);

/// Hands a buffer to NumPy without a copy: the array owns the vector through a capsule.
/// `data.size()` must equal the product of `shape`.
py::array_t<double> array_owning(std::vector<double>&& data, std::vector<py::ssize_t> shape);

void bind_core(py::module_& m);      // ConfigError
void bind_math(py::module_& m);      // Euler angles, quaternions, DCMs (vectorized)
void bind_frames(py::module_& m);    // geodetic, ECEF, NED, wind triangle (vectorized)
void bind_dynamics(py::module_& m);  // Controls, EulerAngles, AirData, FlightCondition
void bind_sim_settings(py::module_& m);  // SimSettings (before Scenario, which holds one)
void bind_io(py::module_& m);        // Scenario, load_scenario, load_scenario_from_string
void bind_sim(py::module_& m);       // simulate, Stepper
void bind_analysis(py::module_& m);  // Model, trim, linearize, modes, transfer functions

}  // namespace uavdyn::python
