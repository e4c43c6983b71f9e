#pragma once
// Checkpoints and laps, without Box2D: the World feeds each car's motion over
// a tick (its position before and after) and reports the events this returns
// with the tick they happened in.
//
// A car must cross the checkpoints in order, starting with checkpoint 0;
// crossing any other one is ignored (no penalty, no credit). Crossing the last
// completes a lap and the next expected checkpoint is 0 again. The direction
// of a crossing does not matter.
#include <memory>
#include <optional>
#include <vector>

#include "traction/level.hpp"
#include "traction/vec2.hpp"

namespace traction {

/// Whether a move from p0 to p1 crosses the segment a–b: p0 strictly on one
/// side of the segment's line, p1 on the other side or on it, and the point
/// where the move meets the line within a–b (ends included). Half-open, so a
/// car that stops exactly on the line crosses it once, not twice. False when
/// any coordinate is NaN (a car that went non-finite crosses nothing).
bool crossesSegment(Vec2 p0, Vec2 p1, Vec2 a, Vec2 b);

struct CheckpointEvent {
    int checkpoint = -1;         ///< index into the level's checkpoints
    bool lap_completed = false;  ///< it was the last checkpoint
    int laps = 0;                ///< laps completed so far, this one included
};

class CheckpointTracker {
public:
    explicit CheckpointTracker(std::vector<LevelCheckpoint> checkpoints);
    /// The same on checkpoints shared with other trackers (a World's cars
    /// all race the level's: copying a tracker, as every save does, then
    /// copies no checkpoints). Null: none.
    explicit CheckpointTracker(std::shared_ptr<const std::vector<LevelCheckpoint>> checkpoints);

    /// One tick's motion of the car's reference point (m, world). At most one
    /// event per call: checkpoints lie further apart than a car moves in a
    /// tick (the loader rejects checkpoints that cross each other). No
    /// allocation. With no checkpoints it never reports anything.
    std::optional<CheckpointEvent> update(Vec2 previous, Vec2 current);

    /// The checkpoint the car must cross next.
    int nextCheckpoint() const { return next_; }
    int lapsCompleted() const { return laps_; }
    const std::vector<LevelCheckpoint>& checkpoints() const { return *checkpoints_; }

    /// Back to the start: next checkpoint 0, no laps.
    void reset();
    /// Where a saved state had it (World::restoreStateBytes). Throws
    /// std::invalid_argument for a checkpoint the loop has not (0 with none)
    /// or negative laps.
    void restore(int next_checkpoint, int laps);

private:
    std::shared_ptr<const std::vector<LevelCheckpoint>> checkpoints_;  ///< never null
    int next_ = 0;
    int laps_ = 0;
};

}  // namespace traction
