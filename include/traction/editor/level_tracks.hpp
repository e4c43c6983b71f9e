#pragma once
// The track tool's circuits in a level: each centreline (a TrackSpec) kept in
// the level's `_editor` note as `{"tracks": [{"id": 1, "points": [[x, y, width],
// …], "margin": 2, "checkpoints": 8, "spawns": 4, "surface": "asphalt", "lap":
// true}]}`, and every object a track made (its two surface polygons, its two
// loop walls, and when it owns the lap its checkpoints, spawns and the
// driving line) carrying `"_editor": {"track": 1}`. Editing the centreline
// makes those objects again, in the places they held, until the designer
// detaches the track (the objects stay, plain). The game ignores both notes;
// the format is unchanged (docs/level-format.md).
#include <string>
#include <vector>

#include "traction/editor/level_objects.hpp"
#include "traction/track_shape.hpp"

namespace traction::editor {

struct LevelTrack {
    int id = 0;                       ///< > 0, unique within the level
    TrackSpec spec;
    std::string surface = "asphalt";  ///< the surface the track is painted with (a surface name)
    /// Whether the track makes the level's lap: its checkpoints, spawns and
    /// driving line (a level has one of each; the newest track takes them).
    bool lap = true;
};

/// The level's tracks (entries of the note that do not make sense are left out).
std::vector<LevelTrack> levelTracks(const LevelDef& level);
/// The track of that id, or none.
std::optional<LevelTrack> findTrack(const LevelDef& level, int id);

/// The id of the track that made the object, 0 when none did (or the track is gone).
int madeBy(const LevelDef& level, ObjectRef ref);
/// Every object the track made, in section order.
std::vector<ObjectRef> trackObjects(const LevelDef& level, int id);

/// Adds a track: its surface polygons on top of the paint order, its walls
/// after the others, its checkpoints, spawns and driving line in place of the
/// level's (the lap is the newest track's), and loop walls that enclose the
/// whole track removed (nested loops would wall its spawns in). Returns the
/// new id, or 0 with `report` saying why not; on success `report` says what
/// it made and what it replaced.
int addTrack(LevelDef& level, LevelTrack track, std::string& report);

/// Stores a new definition of the track and makes its objects again; false
/// (objects as they were, definition stored) with `why` when the centreline
/// gives no track.
bool setTrack(LevelDef& level, const LevelTrack& track, std::string* why = nullptr);

/// The objects stay as they are, plain; the definition goes.
void detachTrack(LevelDef& level, int id);
/// The objects and the definition go.
void deleteTrack(LevelDef& level, int id);

/// The handles of a track, shown on any object it made: a square at each
/// control point (TrackPoint: drag to move, right click to delete), a knob
/// out to the left edge at each (TrackWidth: drag for the width), a dot
/// half way along each stretch of the spline (TrackInsert: drag to add a point).
std::vector<Handle> trackHandles(const LevelDef& level, ObjectRef on, int id);
/// Drags one of those to `to` (m): the track's objects are made again.
void dragTrackHandle(LevelDef& level, const Handle& handle, Vec2 to);
/// Inserts a control point after point `segment` at `p` (its width half way
/// between its neighbours'); returns its index, or −1.
int insertTrackPoint(LevelDef& level, int id, int segment, Vec2 p);
/// Deletes a control point; false when the track would have fewer than 3.
bool deleteTrackPoint(LevelDef& level, int id, int point);

/// A loop wall round a region's outline (a circle: 32 sides); returns its index.
int regionToWall(LevelDef& level, int region);
/// A polygon region of `surface` inside a wall's points (an open wall as if
/// closed), on top of the paint order; returns its index, or −1 for fewer than 3 points.
int wallToRegion(LevelDef& level, int wall, int surface);

}  // namespace traction::editor
