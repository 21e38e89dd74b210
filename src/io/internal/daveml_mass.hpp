#pragma once
/// @file
/// Mass properties from a DAVE-ML mass model (the NESC F-16's F16_inertia.dml): the vehicle key
/// `mass_daveml` (src/io/daveml_mass_loader.cpp; docs/scenario_format.md, "DAVE-ML force
/// components").

#include <utility>

#include "io/internal/yaml_reader.hpp"
#include "uavdyn/dynamics/mass_properties.hpp"

namespace uavdyn::io_detail {

/// The model named by `entry` (a file name relative to the folder of its YAML file, or
/// {file, set: {input: value}} with the values of some inputs, in the file's units, e.g. the F-16's
/// CG_PCT_MAC) evaluated at its inputs (their defaults unless set); its outputs matched by the S-119 standard names, without regard to case:
/// totalMass, bodyMomentOfInertia_Roll / _Pitch / _Yaw (required), bodyProductOfInertia_XY / _YZ /
/// _ZX (default 0; the positive products of make_inertia, S-119's and Stevens & Lewis's sign), and
/// bodyPositionOfCmWrtMrc_X / _Y / _Z (default 0): the CG from the moment reference centre, which
/// is returned as the CG from the vehicle file's reference point (as `cg_m`), in SI.
/// Fails at `file`'s line: the file's load errors, a missing output, a unit that daveml/units.hpp
/// does not know, a value that is not finite.
std::pair<MassProperties, Vec3> read_daveml_mass(const Value& entry);

}  // namespace uavdyn::io_detail
