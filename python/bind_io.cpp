// io: scenarios from YAML files and text (uavdyn/io/scenario.hpp, scenario_text.hpp) and CSV logs
// read back (uavdyn/io/csv_log_reader.hpp).
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <fmt/format.h>

#include "bindings.hpp"
#include "record_dict.hpp"
#include "uavdyn/io/csv_log_reader.hpp"
#include "uavdyn/io/scenario.hpp"
#include "uavdyn/io/scenario_record.hpp"
#include "uavdyn/io/scenario_text.hpp"

namespace uavdyn::python {

void bind_io(py::module_& m) {
  py::class_<VehicleConfig>(m, "VehicleConfig", "A vehicle of a scenario (uavdyn::VehicleConfig), read-only.")
      .def_readonly("name", &VehicleConfig::name, "key `name`")
      .def_readonly("source", &VehicleConfig::source, "key `source`: where the numbers come from")
      .def_readonly("file", &VehicleConfig::file,
                    "the vehicle file, or the scenario's file (or text name) for an inline vehicle")
      .def_property_readonly("mass_kg", [](const VehicleConfig& v) { return v.mass.mass; }, "mass (kg)")
      .def_property_readonly(
          "I_Bo_B_kgm2",
          [](const VehicleConfig& v) {
            py::array_t<double> a = new_array({3, 3});
            double* p = a.mutable_data();
            for (int i = 0; i < 3; ++i) {
              for (int j = 0; j < 3; ++j) {
                p[3 * i + j] = v.mass.I_Bo_B(i, j);
              }
            }
            return a;
          },
          "inertia tensor about the CG Bo, in B (3, 3) (kg m^2)")
      .def("__repr__", [](const VehicleConfig& v) { return fmt::format("VehicleConfig(name='{}')", v.name); });

  py::class_<Scenario>(m, "Scenario",
                       "A validated scenario (uavdyn::Scenario): vehicle, Earth, gravity, atmosphere, wind, "
                       "initial condition and run settings. Load it with load_scenario or "
                       "scenario_from_dict. `simulation` can be changed in place (a copy first: "
                       "copy.copy(scenario)); the rest is read-only.")
      .def_readonly("file", &Scenario::file, "the scenario file as passed to load_scenario (or the text's name)")
      .def_readonly("vehicle", &Scenario::vehicle, "the vehicle (VehicleConfig)")
      .def_readwrite("simulation", &Scenario::simulation,
                     "run settings (SimSettings), by reference: scenario.simulation.duration_s = 5 changes "
                     "this scenario")
      .def_readonly("output_file", &Scenario::output_file, "key output.file as written ('' when absent)")
      .def_readwrite("component_forces", &Scenario::component_forces,
                     "key output.component_forces: the log also holds each component's force and moment "
                     "(Fx_aero_N ... Fz_gravity_N)")
      .def_property_readonly("earth_model",
                             [](const Scenario& s) { return s.earth.kind == EarthKind::flat ? "flat" : "ellipsoidal"; },
                             "'flat' (state position p_NoBo_N) or 'ellipsoidal' (state position p_EoBo_E, ECEF)")
      .def_property_readonly("origin_lat_deg", [](const Scenario& s) { return s.earth.origin.lat * kDegPerRad; },
                             "latitude of the NED origin No (deg)")
      .def_property_readonly("origin_lon_deg", [](const Scenario& s) { return s.earth.origin.lon * kDegPerRad; },
                             "longitude of the NED origin No (deg)")
      .def_property_readonly("origin_h_m", [](const Scenario& s) { return s.earth.origin.h; },
                             "height of the NED origin No above the ellipsoid (m)")
      .def("to_dict", [](const Scenario& s) { return to_dict(to_record(s)); },
           "The resolved settings (defaults filled in, SI and rad) as `uavdyn sim --settings-json` writes "
           "them (uavdyn/io/scenario_record.hpp): file, vehicle, earth, gravity, atmosphere, wind, "
           "turbulence, gusts, initial (the trim spec when it starts from a trim), simulation, output.")
      .def("__copy__", [](const Scenario& s) { return s; })
      .def("__deepcopy__", [](const Scenario& s, py::dict) { return s; }, py::arg("memo"))
      .def("__repr__", [](const Scenario& s) {
        return fmt::format("Scenario(file='{}', vehicle='{}', duration_s={})", s.file, s.vehicle.name,
                           s.simulation.duration);
      });

  m.def(
      "load_scenario", [](const std::filesystem::path& path) { return load_scenario(path.string()); },
      py::arg("path"),
      "Reads and validates a scenario file (YAML, docs/scenario_format.md) and the vehicle file it "
      "names. Raises ConfigError 'path:line: key = value: rule'.");
  m.def("load_scenario_from_string", &load_scenario_from_string, py::arg("text"), py::arg("name"),
        "Reads and validates a scenario from YAML text; `name` stands for the file name in messages "
        "and in Scenario.file, and a `vehicle:` file name is relative to its folder. Raises "
        "ConfigError 'name:line: key = value: rule', the line counted in `text`.");
  m.def(
      "_read_csv_log",
      [](const std::filesystem::path& path) {
        CsvLog log;
        {
          py::gil_scoped_release unlocked;  // a long log takes a while to parse
          log = read_csv_log(path.string());
        }
        const auto rows = static_cast<py::ssize_t>(log.rows);
        const auto columns = static_cast<py::ssize_t>(log.column_names.size());
        py::list names;
        for (const std::string& name : log.column_names) {
          names.append(name);
        }
        return py::make_tuple(names, array_owning(std::move(log.values), {rows, columns}), log.reason, log.message);
      },
      py::arg("path"),
      "Reads a CSV log of uavdyn sim (uavdyn::read_csv_log): (column_names, data of shape (rows, "
      "columns), reason, message). Raises ConfigError 'path:line: reason' (also 'path: file not "
      "found'). uavdyn.read_csv_log wraps it.");
}

}  // namespace uavdyn::python
