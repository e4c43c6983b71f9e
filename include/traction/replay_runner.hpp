#pragma once
// Plays a replay headless: a fresh World from its level, the cars at their
// spawns, the tapes fed tick by tick. Returns the run's summary and checks
// its `expect` block; optionally streams telemetry rows.
#include <cstdint>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "traction/replay.hpp"
#include "traction/world.hpp"

namespace traction {

struct CarSummary {
    std::string vehicle;
    Vec2 final_position;          ///< centre of mass, m
    double final_heading_deg = 0.0;
    double final_speed_kmh = 0.0;
    double max_speed_kmh = 0.0;
    double distance_m = 0.0;      ///< path length of the centre of mass, m
    double max_body_slip_deg = 0.0;  ///< largest |β| above 3 m/s, degrees
    int checkpoints = 0;          ///< crossed in order, all laps together
    std::vector<double> lap_times_s;
    std::string final_surface;    ///< under the centre of mass at the end
    /// The tick its state went non-finite and the World held it (the run's
    /// figures for this car stop there); none for a healthy car.
    std::optional<std::uint64_t> held_tick;
};

struct ExpectResult {
    std::string name;    ///< e.g. "state_hash", "cars/0/laps"
    bool passed = false;
    std::string detail;  ///< "expected 2, got 1"
};

struct RunSummary {
    std::string replay;  ///< the replay's file
    std::uint64_t ticks = 0;
    double tick_hz = 60.0;
    double time_s = 0.0;
    std::uint64_t state_hash = 0;
    std::vector<CarSummary> cars;
    /// The expect block's results, then a failed "cars/i/finite" or
    /// "props/k/finite" for anything the World had to hold (so a run that
    /// went non-finite never passes, with or without an expect block).
    std::vector<ExpectResult> expects;
    std::vector<std::pair<int, std::uint64_t>> held_props;  ///< prop index, tick
    bool passed() const;
};

/// Telemetry: a CSV row per tick per car (header first). The row for tick t
/// holds the inputs of tick t and the state after it.
class TelemetryWriter {
public:
    explicit TelemetryWriter(std::ostream& out);
    void header();
    void row(std::uint64_t tick, int car, const VehicleState& s, const DriverInput& in);

private:
    std::ostream& out_;
    std::string line_;  ///< reused between rows
};

/// A replay being played: a fresh World from its level, the cars at their
/// spawns in replay order, each tape fed tick by tick, each event applied
/// before its tick's step (a car with an add_car event joins then). runReplay
/// and the renderer both play replays through it, so they play the same run.
/// It keeps nothing of the caller's: the World shares the replay's level and
/// vehicle definitions, and the cars' tapes and the events are copied, so a
/// playback may be made from a temporary ReplayDef and outlive it.
class ReplayPlayback {
public:
    /// The World takes `config` with the replay's tick rate and what the
    /// replay recorded of its settings (replayWorldConfig: a replay played
    /// with other ones is another run).
    explicit ReplayPlayback(const ReplayDef& replay, WorldConfig config = {});

    /// Applies tick tick()'s events, feeds its inputs and steps the world once.
    void step();
    /// All of the replay's ticks are played.
    bool done() const { return tick_ >= ticks_; }
    /// Ticks played so far.
    std::uint64_t tick() const { return tick_; }
    std::uint64_t ticks() const { return ticks_; }

    World& world() { return *world_; }
    const World& world() const { return *world_; }
    /// The World's id of the replay's car i; 0 while it is not in the race
    /// (before its add_car event, after its remove_car).
    const std::vector<VehicleId>& vehicles() const { return ids_; }

    /// A place in the playback to come back to: the World's snapshot and
    /// where the tapes and events are. Taking one is World::saveState (so it
    /// leaves the run as it was only with neutral saves).
    struct Mark {
        std::uint64_t tick = 0;
        WorldSnapshot world;
        std::vector<TapePlayer::Place> players;
        std::size_t next_event = 0;
        std::vector<VehicleId> ids;
    };
    Mark mark();
    /// Back (or on) to a mark of this playback.
    void rewind(const Mark& m);

    /// Goes to `tick` (0..ticks()): the World as playing from the start to it
    /// gives it, bit for bit. With neutral saves (the replay's or the
    /// config's) it starts from the latest keyframe at or before `tick` (one
    /// every keyframeInterval() ticks, taken as it plays), so a seek costs at
    /// most an interval of steps once the playback has been there; without
    /// them a keyframe would change the run, so going back plays from the
    /// start in a new World (take world() again after it). Throws
    /// std::out_of_range past the end.
    void seek(std::uint64_t tick);
    /// Goes on from state bytes (World::saveStateBytes of a playback of this
    /// replay, in this process or another): the World restored from them,
    /// the tapes and events at its tick. Throws what restoreStateBytes
    /// throws, or std::invalid_argument for bytes past the replay's end or
    /// of another run (their cars, their ids or definitions, are not the
    /// replay's at their tick), the playback unchanged.
    void resumeFromBytes(const std::uint8_t* data, std::size_t size);

    /// Ticks between keyframes (default 300: 5 s at 60 Hz); 0: none.
    void setKeyframeInterval(std::uint64_t ticks) { keyframe_every_ = ticks; }
    std::uint64_t keyframeInterval() const { return keyframe_every_; }
    /// Keyframes kept so far (each a World snapshot).
    std::size_t keyframes() const { return keyframes_.size(); }

private:
    void start();  ///< a fresh World with the cars that start the replay

    std::shared_ptr<const ReplayDef> replay_;  ///< a copy (cars, tapes, events)
    WorldConfig config_;
    std::uint64_t ticks_;  ///< the replay's length
    std::unique_ptr<World> world_;
    std::vector<VehicleId> ids_;
    std::vector<TapePlayer> players_;
    std::size_t next_event_ = 0;
    std::uint64_t tick_ = 0;
    std::uint64_t keyframe_every_ = 300;
    std::vector<Mark> keyframes_;  ///< by tick, ascending
};

/// Runs the replay. Deterministic: the same replay gives the same summary
/// (and state hash) in every run of the same build.
/// `config` as ReplayPlayback takes it.
RunSummary runReplay(const ReplayDef& replay, TelemetryWriter* telemetry = nullptr, WorldConfig config = {});

/// The summary as JSON (docs/replay-format.md, "Summary").
std::string summaryJson(const RunSummary& s);

/// A few lines for people.
std::string summaryText(const RunSummary& s);

}  // namespace traction
