#pragma once
// The ruler's measures: the distance and heading between two points, and
// the width of the track at a point (wall to wall, across the nearest
// wall). Pure geometry on LevelDef, metres and degrees.
#include <optional>
#include <string>

#include "traction/level.hpp"

namespace traction::editor {

/// "12.35 m at 37.2°": the distance from a to b and its heading
/// (counter-clockwise from +x, as spawns face).
std::string rulerText(Vec2 a, Vec2 b);

/// The width of the way at `p`, wall to wall, m: from the nearest wall
/// point, straight through `p` on to the next wall beyond it (within
/// `reach_m`). None where no wall is within reach on either side.
std::optional<double> trackWidthAt(const LevelDef& level, Vec2 p, double reach_m = 200.0);

}  // namespace traction::editor
