#include "traction/level_checkpoints.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include <utility>

namespace traction {

bool crossesSegment(Vec2 p0, Vec2 p1, Vec2 a, Vec2 b) {
    // Written as "accept when …" with ordered comparisons, so that a NaN
    // anywhere (a car gone non-finite) crosses nothing.
    const Vec2 ab = b - a;
    const double s0 = cross(ab, p0 - a);
    const double s1 = cross(ab, p1 - a);
    // Start strictly off the line, end on the other side or on it.
    const bool changes_side = (s0 > 0.0 && s1 <= 0.0) || (s0 < 0.0 && s1 >= 0.0);
    if (!changes_side) return false;
    // The move's line must separate a and b (or touch one of them).
    const Vec2 move = p1 - p0;
    const double ta = cross(move, a - p0);
    const double tb = cross(move, b - p0);
    return (ta <= 0.0 && tb >= 0.0) || (ta >= 0.0 && tb <= 0.0);
}

CheckpointTracker::CheckpointTracker(std::vector<LevelCheckpoint> checkpoints)
    : checkpoints_(std::make_shared<const std::vector<LevelCheckpoint>>(std::move(checkpoints))) {}

CheckpointTracker::CheckpointTracker(std::shared_ptr<const std::vector<LevelCheckpoint>> checkpoints)
    : checkpoints_(checkpoints ? std::move(checkpoints) : std::make_shared<const std::vector<LevelCheckpoint>>()) {}

std::optional<CheckpointEvent> CheckpointTracker::update(Vec2 previous, Vec2 current) {
    if (checkpoints_->empty()) return std::nullopt;
    const LevelCheckpoint& cp = (*checkpoints_)[static_cast<std::size_t>(next_)];
    if (!crossesSegment(previous, current, cp.a, cp.b)) return std::nullopt;
    CheckpointEvent e;
    e.checkpoint = next_;
    e.lap_completed = next_ + 1 == static_cast<int>(checkpoints_->size());
    if (e.lap_completed) ++laps_;
    e.laps = laps_;
    next_ = e.lap_completed ? 0 : next_ + 1;
    return e;
}

void CheckpointTracker::reset() {
    next_ = 0;
    laps_ = 0;
}

void CheckpointTracker::restore(int next_checkpoint, int laps) {
    const int n = static_cast<int>(checkpoints_->size());
    if (next_checkpoint < 0 || next_checkpoint >= std::max(n, 1) || laps < 0)
        throw std::invalid_argument("CheckpointTracker::restore: next checkpoint " + std::to_string(next_checkpoint) +
                                    " of " + std::to_string(n) + ", laps " + std::to_string(laps));
    next_ = next_checkpoint;
    laps_ = laps;
}

}  // namespace traction
