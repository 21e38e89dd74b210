#pragma once
/// @file
/// A DAVE-ML model as the parts that use it hold it (forces/daveml_forces.hpp,
/// loop/daveml_controller.hpp): the file as data and its compiled program. io/daveml_file.hpp
/// loads one from disk.

#include "uavdyn/daveml/document.hpp"
#include "uavdyn/daveml/program.hpp"

namespace uavdyn {

/// A loaded DAVE-ML model: the file as data (its check data included) and its compiled program.
struct DavemlModel {
  daveml::Document document;
  daveml::Program program;
};

}  // namespace uavdyn
