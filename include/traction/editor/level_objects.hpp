#pragma once
// The things a designer picks and drags in a level: each object of the level
// (a region, a wall, an obstacle, a spawn, a checkpoint, the driving line)
// named by its section and index, the handles it offers (corners, ends,
// rims, a rotation knob, a heading or downhill arrow), hit tests and bounds.
// Pure geometry on traction::LevelDef, metres and degrees; no SDL, no ImGui,
// so every edit can be tested without a window.
#include <optional>
#include <string>
#include <vector>

#include "traction/level.hpp"
#include "traction/level_geometry.hpp"

namespace traction::editor {

/// Scenery last: decorations, added in issue 35 (the order is the file's sections').
enum class ObjectKind { Region, Wall, Obstacle, Spawn, Checkpoint, DrivingLine, Scenery };

struct ObjectRef {
    ObjectKind kind = ObjectKind::Region;
    int index = 0;  ///< into its section of the LevelDef; 0 for the driving line

    bool operator==(const ObjectRef& o) const { return kind == o.kind && index == o.index; }
    bool operator!=(const ObjectRef& o) const { return !(*this == o); }
    bool operator<(const ObjectRef& o) const {
        return kind != o.kind ? kind < o.kind : index < o.index;
    }
};

/// The section's name in the file: "regions", "walls", …, "driving_line".
const char* sectionName(ObjectKind kind);
/// "region", "wall", …, "driving line": for menus and messages.
const char* kindLabel(ObjectKind kind);

/// The JSON pointer of an object: "/regions/3", "/driving_line".
std::string objectPointer(ObjectRef ref);
/// How a designer reads an object, one convention everywhere (issue 23): its
/// 1-based name beside its 0-based JSON path, "checkpoint 5 (/checkpoints/4)",
/// "driving line (/driving_line)".
std::string objectName(ObjectRef ref);
/// The 1-based name alone: "checkpoint 5", "driving line".
std::string objectShortName(ObjectRef ref);
/// The object a JSON pointer (a problem's path such as
/// "/regions/3/polygon/2") lies in, if it names one.
std::optional<ObjectRef> objectAtPointer(const std::string& pointer);

/// Whether `ref` names an object the level has.
bool exists(const LevelDef& level, ObjectRef ref);
/// How many objects of a kind the level has (0 or 1 for the driving line).
int countOf(const LevelDef& level, ObjectKind kind);

/// Bounds of the object, m (a spawn: its car-sized arrow; lines: their points).
Aabb objectBounds(const LevelDef& level, ObjectRef ref);
/// A point to label or centre on: a shape's centre, a wall's first point, …
Vec2 objectCenter(const LevelDef& level, ObjectRef ref);

/// What a handle does when dragged.
enum class HandleKind {
    Vertex,        ///< a polygon, wall or driving-line corner (index: the point)
    EdgeMiddle,    ///< the middle of an edge: dragging it inserts a corner (index: the edge)
    RectCorner,    ///< resizes a rect about the opposite corner (index 0..3, rectCorners order)
    RectRotate,    ///< turns a rect about its centre
    CircleRim,     ///< sets a circle's radius
    SpawnHeading,  ///< turns a spawn
    CheckpointEnd, ///< moves one end of a checkpoint (index 0: a, 1: b)
    SlopeArrow,    ///< sets a region's downhill direction
    TrackPoint,    ///< moves a track's control point (index: the point; level_tracks.hpp)
    TrackWidth,    ///< sets the track's width at a control point (index: the point)
    TrackInsert,   ///< half way along a stretch of a track: dragging adds a control point (index: the stretch)
    SceneryTurn,   ///< turns a scenery piece about its centre
    SceneryScale,  ///< sizes a scenery piece: its scale is the distance from its centre over its kind's half length
};

struct Handle {
    ObjectRef object;
    HandleKind kind = HandleKind::Vertex;
    int index = 0;
    Vec2 position;  ///< where it is drawn and grabbed, m
};

/// The handles of an object (of an object a track made: the track's, so
/// its centreline is what is reshaped); `knob_m` is how far a rotation knob or an arrow
/// tip sits out from its object, m (a few pixels' worth at the current zoom).
std::vector<Handle> handlesOf(const LevelDef& level, ObjectRef ref, double knob_m);

/// Whether `p` hits the object: inside a region's or obstacle's shape, within
/// `tolerance_m` of a wall, a checkpoint, the driving line, or on a spawn's arrow.
bool hits(const LevelDef& level, ObjectRef ref, Vec2 p, double tolerance_m);

/// Which objects pick and box selection may take.
struct PickFilter {
    bool regions = true;     ///< false: only walls, props, spawns, checkpoints, the line
    bool skip_hidden = true; ///< regions hidden or locked in the layer list are not picked
};

/// The object on top at `p`: spawns, then checkpoints, obstacles, walls, the
/// driving line, then regions from the top of the paint order down.
std::optional<ObjectRef> pickObject(const LevelDef& level, Vec2 p, double tolerance_m,
                                    PickFilter filter = {});

/// Every object at `p`, the top one first (pickObject's order): what a
/// click there may pick, one after another (a mud patch under the driving
/// line, the asphalt under it).
std::vector<ObjectRef> objectsAt(const LevelDef& level, Vec2 p, double tolerance_m, PickFilter filter = {});

/// Every object whose bounds lie wholly inside `box`, in section order.
std::vector<ObjectRef> objectsInBox(const LevelDef& level, const Aabb& box, PickFilter filter = {});

/// A region's editor flags, kept in its notes as `"_editor": {"hidden": true,
/// "locked": true}` so they survive undo, reordering and saving; the game
/// ignores them like any note.
bool regionHidden(const LevelRegion& region);
bool regionLocked(const LevelRegion& region);
void setRegionHidden(LevelRegion& region, bool hidden);
void setRegionLocked(LevelRegion& region, bool locked);

}  // namespace traction::editor
