#pragma once
// The checks a designer needs beyond traction check's (issue 35, point 3):
// what a level accepts but a race then shows wrong. Each warning says where
// (a JSON pointer to the object to select, or "") and the point to look at,
// so the editor's check list can jump there.
//  - a track's centreline (or the driving line) that crosses itself: a
//    figure-8 meets flat, as levels have no bridges;
//  - a grid place (a spawn, or a place a race adds behind them) off the road;
//  - the racing line leaving the road.
// "Off the road": where the level has tracks (the track tool's), outside
// every track's surface; anywhere, on a surface slower than the road beside
// it (the surface at the nearest point of the driving line): less adhesion,
// more rolling resistance or sinking. Without a driving line and without
// tracks there is no road to be off.
#include <string>
#include <vector>

#include "traction/level.hpp"
#include "traction/world.hpp"

namespace traction::editor {

struct DesignWarning {
    std::string where;   ///< JSON pointer of the object to select, or ""
    Vec2 at;             ///< m: where to look
    std::string detail;  ///< what is wrong and why it matters
};

/// Centrelines of the level's tracks, and its driving line, that cross themselves.
std::vector<DesignWarning> crossingWarnings(const LevelDef& level);

/// Grid places off the road: the first `spawns` of `places` are the level's
/// spawns (pointers /spawns/K), the rest those a race of places.size() cars
/// adds behind them (pointer /spawns).
std::vector<DesignWarning> gridWarnings(const LevelDef& level, const std::vector<Pose>& places);

/// Stretches of the racing line (a closed polyline, m) off the road: one
/// warning a stretch, at its start, with its length.
std::vector<DesignWarning> racingLineWarnings(const LevelDef& level, const std::vector<Vec2>& line);

/// The live checks: crossings, and the level's spawns off the road.
std::vector<DesignWarning> designWarnings(const LevelDef& level);

}  // namespace traction::editor
