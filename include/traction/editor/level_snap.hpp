#pragma once
// Snapping to other objects (issue 35, point 4): while a point is dragged or
// clicked, or a selection moved, it is pulled onto the nearest object corner
// (a polygon's or a rect's corner, a wall's point, a checkpoint's end, a
// spawn, a circle's or a piece of scenery's centre) within a tolerance, else
// onto the nearest edge (a region's or obstacle's outline, a circle's rim, a
// wall, a checkpoint) — a track's road is two regions, so its edges are
// edges too. The objects being moved are left out, so a shape does not snap
// to itself. Plain functions on a LevelDef, as the other edits.
#include <optional>
#include <string>
#include <vector>

#include "traction/editor/level_objects.hpp"
#include "traction/level.hpp"

namespace traction::editor {

struct ObjectSnap {
    Vec2 point;              ///< where the point goes, m
    bool corner = false;     ///< a corner (else an edge)
    ObjectRef object;        ///< whose
};

/// The corner within `tolerance_m` of `p` nearest to it, else the nearest
/// edge point within it; none when nothing is that near. `exclude`: objects
/// not to snap to (those being dragged).
std::optional<ObjectSnap> snapToObjects(const LevelDef& level, Vec2 p, double tolerance_m,
                                        const std::vector<ObjectRef>& exclude = {});

/// For a selection moved by `offset`: the offset that puts one of its
/// corners onto another object's corner or edge (the smallest pull of any of
/// them within `tolerance_m`), or none.
std::optional<Vec2> snapMove(const LevelDef& level, const std::vector<ObjectRef>& moving, Vec2 offset,
                             double tolerance_m, ObjectSnap* hit = nullptr);

/// The corners an object offers (and snaps with when it is moved), m.
std::vector<Vec2> snapCorners(const LevelDef& level, ObjectRef ref);

/// "corner of region 2", "edge of wall 1": for the status line.
std::string snapText(const ObjectSnap& s);

}  // namespace traction::editor
