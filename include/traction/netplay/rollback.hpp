#pragma once
// GGPO-style prediction and rollback over a NetGame (docs/netplay.md,
// "Prediction and rollback").
//
// Frame f is the step that takes the game from tick f to f + 1 with every
// seat's input of frame f. A seat needs inputs while its car is a
// player's: from the frame its car came (0, or a late joiner's AddPlayer
// event) to the frame an AI driver took it (a ToBot event); bots and empty
// seats need none. An input not here yet is predicted as that seat's last
// known one. When the real input of a frame already played arrives and
// differs from what was used (or a seat event for such a frame arrives),
// the session restores that frame's slot and plays every frame since again:
// a rollback, of depth now − that frame. A frame is confirmed once every
// seat's input for it and all before it is known and every seat event the
// host has announced is here; its hash is then final, the same on every
// peer. The session plays at most max_prediction frames beyond its
// confirmed ones (GGPO's prediction barrier): rollback depth, the slots it
// keeps and the memory are bounded by it.
#include <cstdint>
#include <limits>
#include <vector>

#include "traction/netplay/game.hpp"
#include "traction/netplay/wire.hpp"

namespace traction::netplay {

inline constexpr std::uint32_t kNever = std::numeric_limits<std::uint32_t>::max();
/// Frames of inputs a session keeps per seat (68 s at 60 Hz): an input for a
/// frame that far beyond the confirmed ones is refused (an honest peer is
/// never so far ahead), and a host relays to a peer that lags behind it by
/// up to this much (one further behind is dropped: the inputs it needs are gone).
inline constexpr std::uint32_t kInputWindow = 4096;
/// Frames of hashes a session keeps (the desync check compares within them).
inline constexpr std::uint32_t kHashWindow = 1024;
/// Seat events in one match, at most (joins and leaves).
inline constexpr std::size_t kMaxEvents = 64;

struct RollbackStats {
    std::uint64_t frames_played = 0;     ///< first plays of a frame
    std::uint64_t predicted_frames = 0;  ///< first plays with some remote input predicted
    std::uint64_t mispredicted = 0;      ///< real inputs that differed from the prediction used
    std::uint64_t rollbacks = 0;
    std::uint64_t max_depth = 0;         ///< frames, the deepest rollback
    std::uint64_t resimulated = 0;       ///< frames stepped again in rollbacks
};

class RollbackSession {
public:
    /// The game at its tick now (the session's first frame); `slots` must be
    /// the game's slot count, at least max_prediction + 2.
    RollbackSession(NetGame& game, int seats, std::uint32_t max_prediction, std::size_t slots);

    /// The frame to play next (the game's tick).
    std::uint32_t frame() const { return game_.tick(); }
    std::uint32_t startFrame() const { return start_; }
    std::uint32_t maxPrediction() const { return max_prediction_; }

    enum class Take { Taken, Duplicate, Refused };
    /// A seat's real input of a frame. Refused: a seat out of range, a frame
    /// the seat needs no input for, or one beyond the window; Duplicate: known already.
    Take addInput(int seat, std::uint32_t frame, const WireInput& in);
    /// A seat event (applied before the step of its frame). Refused: out of
    /// order, a frame already confirmed, or beyond kMaxEvents.
    Take addEvent(const SeatEvent& e);
    /// Events 0..n-1 exist (the host said so): confirmation waits until all are here.
    void setEventsAnnounced(std::uint32_t n);
    std::uint32_t eventsKnown() const { return static_cast<std::uint32_t>(events_.size()); }
    const std::vector<SeatEvent>& events() const { return events_; }

    /// Restores and plays again from the oldest frame played with a wrong input.
    void rollbackIfNeeded();
    /// Whether frame() may be played now (within the prediction barrier).
    bool canAdvance() const { return frame() < confirmed() + max_prediction_; }
    /// Plays frame() with the inputs known and predictions for the rest.
    void advance();

    /// Frames before this have every input they need and every event.
    std::uint32_t confirmed() const { return confirmed_; }
    /// Frames whose hash is final (confirmed and played with those inputs).
    std::uint32_t finalFrames() const;
    /// Frames before this of seat s's inputs are known (kNever: it needs none
    /// any more, or not yet: no car).
    std::uint32_t known(int seat) const;
    /// Seat s's inputs: needed for frames [from, until) (kNever: not yet /
    /// never), real ones known for every frame in [from, realNext).
    std::uint32_t from(int seat) const { return from_[static_cast<std::size_t>(seat)]; }
    std::uint32_t until(int seat) const { return until_[static_cast<std::size_t>(seat)]; }
    std::uint32_t realNext(int seat) const { return real_next_[static_cast<std::size_t>(seat)]; }
    /// Whether seat s needs an input for frame f (its car is a player's then).
    bool needs(int seat, std::uint32_t f) const;
    /// The real input of a known frame (neutral for one it needs none for).
    WireInput input(int seat, std::uint32_t f) const;
    /// Whether the real input of frame f is still held (within the window).
    bool hasInput(int seat, std::uint32_t f) const;
    /// The hash after frame f as last played (f within kHashWindow of frame()).
    bool hasHash(std::uint32_t f) const;
    std::uint64_t hash(std::uint32_t f) const;
    /// The game's state bytes at tick t (a slot still held: within the
    /// barrier of frame()), for a late joiner or a desync dump; the game
    /// comes back to where it was (neutral saves).
    bool hasSlot(std::uint32_t tick) const;
    std::vector<std::uint8_t> stateBytesAt(std::uint32_t tick);
    const RollbackStats& stats() const { return stats_; }
    NetGame& game() { return game_; }

private:
    struct Cell {
        std::uint32_t frame = kNever;
        WireInput used, real;
        bool has_real = false;
    };
    Cell& cell(int seat, std::uint32_t f) { return inputs_[static_cast<std::size_t>(seat)][f % kInputWindow]; }
    const Cell& cell(int seat, std::uint32_t f) const { return inputs_[static_cast<std::size_t>(seat)][f % kInputWindow]; }
    WireInput predicted(int seat, std::uint32_t f) const;
    void refreshConfirmed();
    void play(std::uint32_t f);

    NetGame& game_;
    int seats_;
    std::uint32_t max_prediction_;
    std::size_t slots_;
    std::uint32_t start_;
    std::vector<std::vector<Cell>> inputs_;
    std::vector<std::uint32_t> from_, until_;  ///< per seat: frames [from, until) need inputs
    std::vector<std::uint32_t> real_next_;     ///< per seat: the first frame ≥ from without a real input
    std::vector<SeatEvent> events_;
    std::uint32_t events_announced_ = 0;
    std::uint32_t confirmed_ = 0;
    std::uint32_t wrong_from_ = kNever;
    std::vector<std::uint32_t> slot_tick_;
    std::vector<std::uint64_t> hashes_;
    std::vector<std::uint32_t> hash_frame_;
    FrameInput frame_input_;
    RollbackStats stats_;
};

}  // namespace traction::netplay
