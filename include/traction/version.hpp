#pragma once
// The version of traction, from one place: CMakeLists.txt's project(VERSION)
// (`traction --version`, the CMake package's tractionConfigVersion.cmake and
// Python's traction.__version__ all read it; CHANGELOG.md says what each
// version changed).
namespace traction {

/// "MAJOR.MINOR.PATCH", as the project was configured (e.g. "0.2.0").
const char* version();

}  // namespace traction
