#pragma once
// An input tape: the driver's controls as a list of changes. Each entry sets
// the controls it names from its tick on; the others keep their value; all
// start at 0 (docs/replay-format.md). Playing a tape into a fresh world gives
// the same run, bit for bit.
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "traction/driver_input.hpp"

namespace traction {

struct TapeEntry {
    std::uint64_t tick = 0;           ///< applies from this tick on
    std::optional<double> throttle;   ///< 0..1
    std::optional<double> brake;      ///< 0..1
    std::optional<double> steer;      ///< −1..1
    std::optional<double> handbrake;  ///< 0..1
    std::optional<bool> reverse;      ///< automatic selector
    int shift = 0;                    ///< manual: +1/−1 for this tick only

    /// Sets the controls this entry names in `in`.
    void applyTo(DriverInput& in) const;
};

using InputTape = std::vector<TapeEntry>;

/// Walks a tape tick by tick. The tape's ticks must strictly increase.
/// The player keeps its own copy of the tape (a tape is changes only, small),
/// so it may be made from a temporary and outlive the caller's tape.
class TapePlayer {
public:
    explicit TapePlayer(InputTape tape) : tape_(std::move(tape)) {}
    /// The input for `tick`; call with tick 0, 1, 2, … in order.
    const DriverInput& inputAt(std::uint64_t tick);
    /// The tape being played (the player's copy).
    const InputTape& tape() const { return tape_; }
    /// Goes to `tick` (back or on): the next inputAt(tick) gives what
    /// playing from tick 0 gives there. Walks the tape from its start.
    void seek(std::uint64_t tick);
    /// Where it is, to come back to at once (a rollback every tick).
    struct Place {
        std::size_t next = 0;
        DriverInput current;
    };
    Place place() const { return {next_, current_}; }
    void restore(const Place& p) {
        next_ = p.next;
        current_ = p.current;
    }

private:
    InputTape tape_;
    std::size_t next_ = 0;
    DriverInput current_;
};

/// Builds a tape from inputs given tick by tick, keeping only the changes.
class TapeRecorder {
public:
    void record(std::uint64_t tick, const DriverInput& in);
    const InputTape& tape() const { return tape_; }

private:
    InputTape tape_;
    DriverInput last_;
};

}  // namespace traction
