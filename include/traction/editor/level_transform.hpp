#pragma once
// Shape tools (issue 35, point 4): rotate, scale and mirror any object or a
// selection about a pivot, and align or distribute several. Plain functions
// on a LevelDef, as the other edits (level_edits.hpp); a part a track made
// stands for its whole track (its centreline is turned, scaled or mirrored
// and the track made again), once however many of its parts are listed.
// Points come out to the centimetre and angles to the tenth of a degree, as
// the panels show them.
#include <vector>

#include "traction/editor/level_objects.hpp"
#include "traction/level_geometry.hpp"

namespace traction::editor {

/// A map of the plane about a pivot: p -> pivot + M·(p − pivot), with M a
/// rotation, a uniform scale or a mirror (columns `x` and `y`, the images of
/// the unit axes). Lengths (radii, rect sizes, track widths) scale by `scale`.
struct PlaneMap {
    Vec2 pivot;
    Vec2 x{1, 0}, y{0, 1};
    double scale = 1.0;
    Vec2 apply(Vec2 p) const;
    /// A heading, degrees, mapped as a direction (the result in (−180, 180]).
    double heading(double deg) const;
};
/// Turns by `deg` counter-clockwise about `pivot`.
PlaneMap rotation(Vec2 pivot, double deg);
/// Scales by `factor` (> 0) about `pivot`.
PlaneMap scaling(Vec2 pivot, double factor);
/// Mirrors across the vertical line through `pivot` (left-right, x -> −x) or,
/// `up_down`, across the horizontal one.
PlaneMap mirroring(Vec2 pivot, bool up_down);

/// The bounds of the objects, a track's part counting as its whole track.
Aabb selectionBounds(const LevelDef& level, const std::vector<ObjectRef>& objects);
/// Where a selection turns, scales and mirrors about: the mean of its
/// objects' centres (a polygon's, a wall's or the driving line's corners'
/// mean, a rect's or circle's centre, a spawn's position, a checkpoint's
/// middle, a track's control points' mean). Each of the three maps keeps it
/// where it is, so a key pressed again turns about the same place (a
/// bounds' centre drifts as a shape turns).
Vec2 selectionPivot(const LevelDef& level, const std::vector<ObjectRef>& objects);

/// Maps the objects: every shape (polygon corners, a rect's centre, angle
/// and size, a circle's centre and radius), walls, spawns (position and
/// heading), checkpoints, the driving line, a region's slope and ramp
/// headings, and tracks.
void transform(LevelDef& level, const std::vector<ObjectRef>& objects, const PlaneMap& map);

/// Which edge or middle of the selection's bounds the objects line up on.
enum class AlignTo { Left, CentreX, Right, Bottom, CentreY, Top };
/// Moves each object (a track as one) so its bounds' edge or middle lines up
/// with the selection's: one move per object, none turned.
void align(LevelDef& level, const std::vector<ObjectRef>& objects, AlignTo to);
/// Spaces the objects' centres evenly along x (`up` false) or y between the
/// two outermost, which stay; fewer than 3 objects: nothing moves.
void distribute(LevelDef& level, const std::vector<ObjectRef>& objects, bool up);

}  // namespace traction::editor
