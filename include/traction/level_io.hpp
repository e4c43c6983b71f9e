#pragma once
// Reading and checking level files ("format": "traction-level", docs/level-format.md).
// Every problem throws traction::LoadError naming the file and the JSON path
// (or line:column for text that is not JSON).
#include <string>
#include <vector>

#include "traction/data_paths.hpp"  // the package's data folder, for bundled names
#include "traction/level.hpp"
#include "traction/load_error.hpp"

namespace traction {

/// The newest level format version this build reads (and the only one so far).
constexpr int kLevelFormatVersion = 1;

/// Clearance a spawn needs from every wall segment and obstacle, m: a little
/// more than half the buggy's 4.8 m length, so a car fits whichever way it faces.
constexpr double kSpawnClearance = 2.5;

/// Shortest checkpoint, m; anything shorter is treated as zero length.
constexpr double kMinCheckpointLength = 0.01;

/// Parses and validates a level; `file_label` names it in errors.
LevelDef loadLevelText(const std::string& text, const std::string& file_label);

/// Parses a level without the value and geometry checks: text that is not
/// JSON, a wrong type, an unknown key or surface name still throw LoadError,
/// but a self-crossing polygon or a spawn in a wall do not (levelProblems
/// lists those). For an editor that opens a broken level to mend it.
LevelDef parseLevelText(const std::string& text, const std::string& file_label);

/// Reads a file and parses it as parseLevelText does (the path names it in errors).
LevelDef parseLevelFile(const std::string& path);

/// Reads, parses and validates a level file.
LevelDef loadLevelFile(const std::string& path);

/// A bundled level by name ("city" is levels/city.json, found as
/// traction/data_paths.hpp says), or a path (contains '/' or ends in ".json").
LevelDef loadLevel(const std::string& name_or_path);

/// The bundled levels' names: city, offroad, snow.
std::vector<std::string> bundledLevelNames();

/// The checks the loader runs after parsing, for levels built in code too:
/// value ranges, polygons (at least 3 points, no repeated neighbours, not
/// crossing themselves), surface indices, walls, spawns clear of walls and
/// obstacles and inside the walls, checkpoints of non-zero length that do not
/// cross each other, a driving line whose corners fit their legs. Throws
/// LoadError(file_label, JSON pointer, detail) for the first problem.
void validateLevel(const LevelDef& level, const std::string& file_label);

/// The same checks, every problem instead of the first: each surface, region,
/// wall, obstacle, spawn and checkpoint, the default surface and the driving
/// line report at most one (their first) each, in file order. Empty for a
/// valid level; validateLevel throws the first of these.
std::vector<LoadError> levelProblems(const LevelDef& level, const std::string& file_label);

/// The level as a "traction-level" v1 file that loadLevelText reads back to an
/// equal LevelDef (notes included): fixed key order, one element a line
/// (point lists longer than 8 run 8 points a line), numbers in their
/// shortest exact form, defaults left out; the same level
/// always gives the same bytes. Built-in surfaces the level leaves as they
/// are are not written; added surfaces (after the built-ins) must be sorted
/// by name, as the loader makes them. Throws std::invalid_argument naming the
/// JSON path of a value JSON cannot hold (NaN, infinity) or of a surface
/// index out of range.
std::string saveLevelText(const LevelDef& level);

}  // namespace traction
