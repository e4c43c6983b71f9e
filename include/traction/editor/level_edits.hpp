#pragma once
// Edits a designer makes to a level, as plain functions on a LevelDef: move,
// drag a handle, insert and delete corners, duplicate, delete, reorder
// layers and checkpoints, add surfaces. Each leaves every other object as it
// was. They do not validate: the editor runs the loader's own checks
// (levelProblems) after each edit and lists what is wrong.
#include <string>
#include <vector>

#include "traction/editor/level_objects.hpp"

namespace traction::editor {

/// Moves the objects by `delta`, m.
void translate(LevelDef& level, const std::vector<ObjectRef>& objects, Vec2 delta);

/// Drags a handle to `to` (m): a corner moves, a rect resizes about its
/// opposite corner or turns, a circle's rim sets its radius, a spawn's or a
/// slope's arrow points at `to`. `angle_step_deg` rounds angles (0: none).
/// An EdgeMiddle handle must be turned into a Vertex first (insertVertex).
void dragHandle(LevelDef& level, const Handle& handle, Vec2 to, double angle_step_deg = 0.0);

/// The point list of a polygon region, a wall or the driving line; nullptr for
/// objects without one (circles, rects, obstacles, spawns, checkpoints).
std::vector<Vec2>* pointsOf(LevelDef& level, ObjectRef ref);
/// Whether that list closes back on itself (polygons, loops, the driving line).
bool pointsClosed(const LevelDef& level, ObjectRef ref);

/// Inserts a corner at `p` after point `edge` (so it becomes point edge + 1);
/// returns its index, or −1 when the object has no points.
int insertVertex(LevelDef& level, ObjectRef ref, int edge, Vec2 p);

/// Deletes corner `vertex`; false (and no change) when that would leave too
/// few (3 for closed shapes, 2 for an open wall).
bool deleteVertex(LevelDef& level, ObjectRef ref, int vertex);

/// Copies of the objects offset by `offset`, each added right after the last
/// of its kind (regions on top of the paint order); returns the copies. The
/// driving line, of which a level has one, is not copied.
std::vector<ObjectRef> duplicate(LevelDef& level, const std::vector<ObjectRef>& objects, Vec2 offset);

/// What a repaint painted: the plain regions and the tracks (each whole,
/// both halves of its ring and its stored surface, so the next change of the
/// track makes it in the new paint too).
struct RepaintResult {
    int regions = 0;          ///< plain regions repainted
    std::vector<int> tracks;  ///< ids of the tracks repainted, in the order met
    bool any() const { return regions > 0 || !tracks.empty(); }
};
/// What repaint would paint of these objects: a region a track made stands
/// for its whole track; other kinds of object are not painted.
RepaintResult repaintTargets(const LevelDef& level, const std::vector<ObjectRef>& objects);
/// Paints them (repaintTargets) with `surface`, an index into the level's surfaces.
void repaint(LevelDef& level, const std::vector<ObjectRef>& objects, int surface);
/// "track 1 (2 regions)", "3 regions", "track 1 (2 regions) and 1 region": what a repaint painted.
std::string repaintText(const RepaintResult& painted);

/// Removes the objects (the driving line: its points).
void erase(LevelDef& level, std::vector<ObjectRef> objects);

/// Moves a region from paint position `ref.index` to `to` (0 is painted
/// first, the bottom), a checkpoint in the crossing order, or a spawn in the
/// starting order; returns where it went (other kinds stay).
ObjectRef reorder(LevelDef& level, ObjectRef ref, int to);

/// Adds a surface to the level's table (after the built-ins, in name order, as
/// the loader keeps them), moving region and default indices along; returns
/// its index. A name the table has already gets its values replaced instead.
int addSurface(LevelDef& level, const SurfaceDef& surface);

/// Removes an added surface no region and not the default uses; false when it
/// is a built-in or in use.
bool removeSurface(LevelDef& level, int index);

/// A new level: a walled square of the default surface (asphalt), 200 m ×
/// 120 m unless `size_m` says (m; `traction edit --new --level-size`), with
/// one spawn 20 m in from its west side, ready to paint.
LevelDef newLevel(const std::string& name, Vec2 size_m = {200, 120});

}  // namespace traction::editor
