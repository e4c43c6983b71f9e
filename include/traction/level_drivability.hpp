#pragma once
// What makes a valid level hard or impossible to drive: warnings, not errors
// (the loader accepts such a level). `traction check` prints them, the level
// editor lists them beside the validation problems. Each names the JSON
// pointer a designer would edit.
#include <string>
#include <vector>

#include "traction/level.hpp"

namespace traction {

struct LevelWarning {
    std::string where;   ///< JSON pointer, e.g. "/spawns/0/heading_deg"
    std::string detail;  ///< what is wrong and why it matters
};

/// A gap narrower than this (m) stops a car: a little less than the bundled
/// cars' 2.1 m width. A checkpoint end further than this from any wall leaves
/// room to drive round it; a passage narrower is treated as closed.
constexpr double kCarPassage = 2.0;

/// The warnings of a level that validateLevel accepts (on an invalid level the
/// answers are undefined but the call is safe):
///  - a spawn facing away (more than 90°) from where it should go: along the
///    driving line near it, or else towards the first checkpoint;
///  - a driving line that misses a checkpoint, or meets them out of order
///    (against the order: the line runs the lap backwards);
///  - a checkpoint end more than kCarPassage from every wall and static
///    obstacle (a car can go round it) in a level that has walls;
///  - a spawn or a checkpoint that cannot be reached from spawn 0 without
///    crossing a wall (a flood fill on a grid of at most ~2 million cells, walls
///    and static obstacles widened to close gaps narrower than kCarPassage);
///  - walls or static obstacles that are copies of one before them (the same
///    points or shape, filter, friction, restitution and height: the World
///    makes their shape once), the first five named, the rest counted;
///  - a pile: a static shape whose box (a wall's segment's, one by one)
///    overlaps more than 64 others' (copies left out), the worst one named.
std::vector<LevelWarning> drivabilityWarnings(const LevelDef& level);

}  // namespace traction
