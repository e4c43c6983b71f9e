#pragma once
// Where bundled data (vehicles, engines, levels) is found, first match wins:
//
//   1. $TRACTION_DATA_DIR, when set;
//   2. <exe>/../share/traction: the running program's own prefix (the installed
//      `traction` tool, or a game that ships the data beside its binary);
//   3. the data folder of the traction package the program was built against:
//      the source tree's levels/ for the build tree's targets, or
//      <prefix>/share/traction for the installed package, wherever it was
//      installed or moved to (its CMake config computes it from its own
//      location). It reaches the library through TRACTION_PACKAGE_DATA_DIR,
//      a compile definition the linked target carries (below);
//   4. the share/traction of the prefix the library was configured for
//      (CMAKE_INSTALL_PREFIX at configure time).
//
// The library itself compiles in no source-tree path: an installed package
// never reads the tree it was built from.
#include <string>
#include <vector>

namespace traction {

/// The folders searched for bundled data, in order, first match wins.
std::vector<std::string> dataDirs();

/// Whether a reference in a file or on a command line names a path (it has a
/// '/' or ends in ".json") rather than a bundled name ("buggy", "city").
bool isPathReference(const std::string& name_or_path);

/// The bundled name a reference means, or "" when it means a file: a
/// reference that is no path ("city") is the name itself; a bare
/// "NAME.json" (no folder) that is no file (beside `base_dir`, or here) but
/// is bundled in `folder` ("" for levels, "vehicles", "replays") is NAME,
/// so `play city.json` plays the bundled city as `play city` does. Every
/// loader that takes a name or a path decides with it.
std::string bundledNameFor(const std::string& name_or_path, const std::string& folder,
                           const std::string& base_dir = "");

/// `path` relative to `base_dir`, unless it is absolute or base_dir is empty.
std::string resolveRelative(const std::string& base_dir, const std::string& path);

/// The "format" member of a JSON file ("traction-level", "traction-replay",
/// …), or "" when it has none; throws LoadError when the file cannot be read
/// or is not JSON. For tools that take either kind of file.
std::string fileFormat(const std::string& path);

/// Path of a bundled file, e.g. bundledPath("vehicles/buggy.json"); throws
/// traction::LoadError naming `what`, the bundled names of that kind (the
/// nearest first, as "did you mean"), and every folder searched when no
/// data folder has it.
std::string bundledPath(const std::string& relative, const std::string& what);

/// The bundled names in `folder` of the data folders ("" for levels,
/// "vehicles", "vehicles/engines", "replays"): each "*.json" file's name
/// without ".json", sorted, each once (the first data folder's wins, as in
/// bundledPath).
std::vector<std::string> bundledNames(const std::string& folder);

/// The candidate nearest `word` (edit distance, a swap of two neighbours
/// counting one), when near enough to be a slip: at most a third of the
/// word's length (at least 1), or the only candidate `word` begins (3
/// characters or more). "" for none. For "did you mean" messages.
std::string nearestName(const std::string& word, const std::vector<std::string>& candidates);

namespace detail {
/// Adds the data folder of the package the program was built against (step 3
/// above; a folder added twice is kept once). Called at start-up by the
/// variable below; returns true.
bool addPackageDataDir(const char* dir);
}  // namespace detail

// The linked target's data folder (docs: README "Using it from a game"). The
// CMake targets define TRACTION_PACKAGE_DATA_DIR for the programs that link
// them, never for traction's own libraries (TRACTION_BUILDING_LIBRARY), so the
// folder is the one of the package the program was built against. An inline
// variable is initialised once a program, before main and before any global
// defined after this header in the same file.
#if defined(TRACTION_PACKAGE_DATA_DIR) && !defined(TRACTION_BUILDING_LIBRARY)
namespace detail {
inline const bool package_data_dir_added = addPackageDataDir(TRACTION_PACKAGE_DATA_DIR);
}  // namespace detail
#endif

}  // namespace traction
