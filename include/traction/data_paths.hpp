#pragma once
// Where bundled data (vehicles, engines, levels) is found: $TRACTION_DATA_DIR
// if set, then the source tree the library was built from, then the installed
// share/traction. So a bundled name works from the build tree, from an
// installed prefix and from any working directory.
#include <string>
#include <vector>

namespace traction {

/// The folders searched for bundled data, first match wins.
std::vector<std::string> dataDirs();

/// Whether a reference in a file or on a command line names a path (it has a
/// '/' or ends in ".json") rather than a bundled name ("buggy", "city").
bool isPathReference(const std::string& name_or_path);

/// `path` relative to `base_dir`, unless it is absolute or base_dir is empty.
std::string resolveRelative(const std::string& base_dir, const std::string& path);

/// The "format" member of a JSON file ("traction-level", "traction-replay",
/// …), or "" when it has none; throws LoadError when the file cannot be read
/// or is not JSON. For tools that take either kind of file.
std::string fileFormat(const std::string& path);

/// Path of a bundled file, e.g. bundledPath("vehicles/buggy.json"); throws
/// traction::LoadError naming `what` when no data folder has it.
std::string bundledPath(const std::string& relative, const std::string& what);

}  // namespace traction
