#pragma once
// The pieces of the extension module traction._traction (python/src/): each
// file binds one part; module.cpp calls them in order.
#include <array>
#include <memory>
#include <string>

#include <pybind11/pybind11.h>

#include "traction/level.hpp"
#include "traction/vehicle_def.hpp"
#include "traction/vehicle_state.hpp"
#include "traction/world.hpp"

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

/// A tyre's state as Python holds it: the surface's name and adhesion copied
/// (TyreState's pointer is the World's, and the World may go first).
struct OwnedTyre {
    TyreState t;  ///< its surface pointer null
    std::string surface;
    double mu = 0.0;
};
/// A vehicle's state as Python holds it, owning everything it reads.
struct OwnedVehicleState {
    VehicleState s;  ///< its tyres' surface pointers null
    std::array<OwnedTyre, 4> tyres;
};
OwnedVehicleState ownedState(const VehicleState& s);
/// A surface change as Python holds it: the surfaces' names copied.
struct OwnedSurfaceChange {
    SurfaceEvent e;  ///< its pointers null
    std::string from, to;
};

void bindCore(pybind11::module_& m);
void bindEnv(pybind11::module_& m);
void bindPictures(pybind11::module_& m);
void bindWindow(pybind11::module_& m);

}  // namespace traction::python
