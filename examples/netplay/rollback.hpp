#pragma once
// GGPO-style prediction and rollback over a traction World.
//
// Frame f is the step that takes the World from tick f to tick f + 1, with
// every player's input of frame f. The local player's input is known when
// the frame is played; a remote one usually is not (it is 100 ms away), so
// it is predicted: the remote player's last known input (GGPO's rule: pads
// and AI drivers change their inputs slowly). Every tick is saved
// (WorldConfig::neutral_saves: saving changes nothing). When a remote input
// arrives for a frame already played and differs from what was used, the
// session restores the snapshot of that frame's tick and plays again to
// now with the inputs as now known: a rollback, of depth now − that frame.
//
// A frame is confirmed once every player's input for it and all before it
// is known; its hash (World::stateHash after it) is then final, the same on
// every peer, and is what the peers compare (desync.hpp). A peer does not
// run more than max_prediction frames beyond its confirmed ones (it stalls:
// GGPO's prediction barrier), which bounds rollback depth and memory.
#include <cstdint>
#include <functional>
#include <map>
#include <vector>

#include "traction/world.hpp"
#include "wire.hpp"

namespace netplay {

struct RollbackStats {
    std::uint64_t frames_played = 0;     ///< first plays of a frame
    std::uint64_t predicted_frames = 0;  ///< first plays with a remote input predicted
    std::uint64_t mispredicted = 0;      ///< remote inputs that arrived and differed from the prediction
    std::uint64_t rollbacks = 0;
    std::uint64_t max_depth = 0;         ///< frames, the deepest rollback
    std::uint64_t resimulated = 0;       ///< ticks stepped again in rollbacks
    std::uint64_t stalls = 0;            ///< frames not played: at the prediction barrier
    double rollback_us_total = 0.0, rollback_us_max = 0.0;  ///< wall time of a rollback (restore + re-steps + saves), µs
};

class RollbackSession {
public:
    /// Runs before each step of frame f, first play or replay (a test's
    /// injected desync uses it: it must perturb the World the same each time).
    using BeforeStep = std::function<void(traction::World&, std::uint32_t frame)>;

    RollbackSession(traction::World& world, int local_player, std::uint32_t max_prediction);

    /// The frame to play next (the World's tick).
    std::uint32_t frame() const { return static_cast<std::uint32_t>(world_.tick()); }
    /// A remote (or the local) player's real input for a frame; duplicates are ignored.
    void addInput(int player, std::uint32_t frame, const WireInput& in);
    /// Restores and plays again from the oldest frame played with a wrong input.
    void rollbackIfNeeded();
    /// Whether frame() may be played now (within the prediction barrier).
    bool canAdvance() const { return frame() < confirmed() + max_prediction_; }
    /// Plays frame() with the local input already given (addInput) and
    /// predictions for the rest; saves the tick after.
    void advance();
    /// Counts a frame of the clock in which nothing was played.
    void stall() { ++stats_.stalls; }

    /// Frames 0..confirmed()-1 have every player's input.
    std::uint32_t confirmed() const;
    /// Frames whose hash is final (confirmed and played with those inputs).
    std::uint32_t finalFrames() const;
    /// Frames 0..known(p)-1 have player p's input.
    std::uint32_t known(int player) const { return known_[static_cast<std::size_t>(player)]; }
    const WireInput& input(int player, std::uint32_t frame) const;
    /// World::stateHash after frame f as last played.
    std::uint64_t hash(std::uint32_t frame) const { return hashes_[frame]; }

    /// The World's state at tick t as bytes, for a desync dump or a late
    /// joiner (restores that tick's snapshot, saves bytes, and comes back).
    std::vector<std::uint8_t> stateBytesAt(std::uint32_t tick);
    /// Snapshots of ticks before `tick` are no longer needed.
    void forgetBefore(std::uint32_t tick);

    void setBeforeStep(BeforeStep f) { before_step_ = std::move(f); }
    const RollbackStats& stats() const { return stats_; }
    const traction::World& world() const { return world_; }
    traction::World& world() { return world_; }

private:
    WireInput used(int player, std::uint32_t frame) const;  ///< real or predicted
    void play(std::uint32_t frame);

    traction::World& world_;
    std::vector<traction::VehicleId> cars_;
    int local_;
    std::uint32_t max_prediction_;
    std::vector<std::vector<WireInput>> inputs_;  ///< [player][frame]: real, or as predicted when played
    std::vector<std::vector<bool>> real_;         ///< [player][frame]: inputs_ holds the real one
    std::vector<std::uint32_t> known_;            ///< per player, contiguous real inputs
    std::vector<std::uint64_t> hashes_;           ///< [frame]
    std::map<std::uint32_t, traction::WorldSnapshot> snapshots_;  ///< by tick
    std::uint32_t wrong_from_ = UINT32_MAX;       ///< oldest frame played with a wrong input
    BeforeStep before_step_;
    RollbackStats stats_;
};

}  // namespace netplay
