// traction._traction: the C++ side of the Python package (docs/python.md).
#include "bindings.hpp"
#include "traction/version.hpp"

PYBIND11_MODULE(_traction, m) {
    m.doc() = "traction's C++ core: levels, vehicles, the World, replays and the racing environment";
    // The library's version, from CMakeLists.txt's project(VERSION) (traction/version.hpp).
    m.attr("__version__") = traction::version();
    traction::python::bindCore(m);
    traction::python::bindEnv(m);
    traction::python::bindPictures(m);
    traction::python::bindWindow(m);
}
