#pragma once
// The pieces of the extension module traction._traction (python/src/): each
// file binds one part; module.cpp calls them in order.
#include <memory>
#include <string>

#include <pybind11/pybind11.h>

#include "traction/level.hpp"
#include "traction/vehicle_def.hpp"

namespace traction::python {

/// A loaded level as Python holds it: shared, never changed.
struct Level {
    std::shared_ptr<const LevelDef> def;
    std::string source;  ///< the name or path it was loaded from
};

/// A loaded vehicle definition as Python holds it: shared, never changed.
struct Vehicle {
    std::shared_ptr<const VehicleDef> def;
    std::string source;
};

void bindCore(pybind11::module_& m);
void bindEnv(pybind11::module_& m);
void bindPictures(pybind11::module_& m);

}  // namespace traction::python
