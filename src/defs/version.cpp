#include "traction/version.hpp"

namespace traction {

// TRACTION_VERSION is ${PROJECT_VERSION} (src/CMakeLists.txt).
const char* version() { return TRACTION_VERSION; }

}  // namespace traction
