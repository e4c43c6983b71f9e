#pragma once
// The checks a designer needs beyond traction check's (issue 35, point 3):
// what a level accepts but a race then shows wrong. Each warning says where
// (a JSON pointer to the object to select, or "") and the point to look at,
// so the editor's check list can jump there.
//  - a track's centreline (or the driving line) that crosses itself: a
//    figure-8 meets flat, as levels have no bridges;
//  - a grid place (a spawn, or a place a race adds behind them) off the road;
//  - the racing line leaving the road;
//  - a loop wall (not a track's own) that a track's centreline, or the
//    driving line of a level without tracks, runs out through: the level's
//    outer wall not enclosing the track (a new level's square the track
//    outgrew stands across its road).
// "Off the road": where the level has tracks (the track tool's), outside
// every track's surface; anywhere, on a surface slower than the road beside
// it (the surface at the nearest point of the driving line) by the racing
// line's measure: a speed score (surfaceSpeedScore) more than the line's
// surface_tolerance (10 %) below. Without a driving line and without tracks
// there is no road to be off.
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

/// Loop walls, other than a track's own, that a track's centreline (or, in a
/// level without tracks, the driving line) is partly inside and partly
/// outside of: one warning a wall and lap, at the first place the lap runs
/// out through it (pointer /walls/K). A loop wholly apart from the lap (a
/// building, a walled-off field) is not an outer wall and says nothing.
std::vector<DesignWarning> outerWallWarnings(const LevelDef& level);

/// Grid places off the road: the first `spawns` of `places` are the level's
/// spawns (pointers /spawns/K), the rest those a race of places.size() cars
/// adds behind them (pointer /spawns).
std::vector<DesignWarning> gridWarnings(const LevelDef& level, const std::vector<Pose>& places);

/// Stretches of the racing line (a closed polyline, m) off the road: one
/// warning a stretch, at its start, with its length.
std::vector<DesignWarning> racingLineWarnings(const LevelDef& level, const std::vector<Vec2>& line);

/// The live checks: crossings, outer walls, and the level's spawns off the road.
std::vector<DesignWarning> designWarnings(const LevelDef& level);

}  // namespace traction::editor
