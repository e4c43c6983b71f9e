#pragma once
// The AI's test runs (F6: a lap, F7: a race) on a worker thread (issue 35: a
// 64-car race froze the window for ~47 s with no progress and no cancel).
// The worker computes the course and steps a traction::Race a tick at a
// time, publishing its progress and the cars' poses as it goes; the window
// keeps drawing, shows the progress and the cars where they are now, and Esc
// cancels (the worker looks at the flag every tick, so it stops within a
// tick's time once the course is computed, which takes ~0.1 s). The poses
// are kept for every other tick, for an animated replay of the race on the
// map (not yet drawn). Nothing of the editor is touched from the worker: it reads
// only the level and vehicle it was handed (immutable, shared).
#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "lap_trace.hpp"
#include "traction/race.hpp"

namespace traction::editor {

/// The cars' poses through a race, for the animation: one frame every
/// `every_ticks` ticks from tick 0, each `cars` poses (x, y, heading).
struct RaceFrames {
    int cars = 0;
    int every_ticks = 2;  ///< 30 frames a second of race time at 60 Hz: smooth at ×1; 64 cars over 11 minutes ~15 MB
    double dt = 1.0 / 60.0;  ///< s a tick
    struct Pose {
        float x = 0, y = 0, heading = 0;  ///< m, m, rad
    };
    std::vector<Pose> poses;  ///< frame-major
    std::size_t frames() const { return cars > 0 ? poses.size() / static_cast<std::size_t>(cars) : 0; }
    /// Seconds of race the frames cover.
    double seconds() const { return frames() > 0 ? static_cast<double>(frames() - 1) * every_ticks * dt : 0.0; }
    /// Car `car`'s pose at race time `t` (s), between the frames either side.
    Pose at(int car, double t) const;
};

/// What a run asks: the race (a lap is a race of one car and one lap).
struct TestRunRequest {
    bool lap = false;  ///< F6 (one car, one lap) rather than F7
    std::shared_ptr<const LevelDef> level;
    std::string vehicle_ref;
    std::shared_ptr<const VehicleDef> vehicle;
    RaceConfig config;  ///< its after_tick is the run's own
};

/// How far it got, as the worker last published it.
struct TestRunProgress {
    double fraction = 0.0;       ///< 0..1: the checkpoints the field has passed of all it must
    double race_s = 0.0;         ///< simulated seconds so far
    int finished = 0;            ///< cars over the line for the last time
    int leader_lap = 0;          ///< the lap the leader is on, from 1
    bool course_ready = false;   ///< past computing the racing line
};

/// What came of it, once done.
struct TestRunOutcome {
    bool cancelled = false;
    std::string error;  ///< why it could not run ("the level gives no racing line: …"), or ""
    std::shared_ptr<const RaceCourse> course;
    RaceResult result;
    std::vector<LapTrace> traces;  ///< each car's route, by car index
};

class TestRun {
public:
    /// Starts the worker.
    explicit TestRun(TestRunRequest request);
    /// Cancels and waits for the worker.
    ~TestRun();
    TestRun(const TestRun&) = delete;
    TestRun& operator=(const TestRun&) = delete;

    const TestRunRequest& request() const { return request_; }
    /// Asks the worker to stop after the tick it is in.
    void cancel() { cancel_ = true; }
    bool cancelling() const { return cancel_; }
    bool done() const { return done_; }
    TestRunProgress progress() const;
    /// The frames recorded so far (a copy of those from `from` on is cheap:
    /// the animation takes the new ones each frame).
    void framesSince(std::size_t from_frame, RaceFrames& into) const;
    /// After done(): the outcome (once; the worker has been joined).
    TestRunOutcome take();

private:
    void work();

    TestRunRequest request_;
    std::atomic<bool> cancel_{false};
    std::atomic<bool> done_{false};
    mutable std::mutex mutex_;  ///< guards progress_ and frames_
    TestRunProgress progress_;
    RaceFrames frames_;
    TestRunOutcome outcome_;  ///< the worker's until done_
    std::thread worker_;
};

/// The F7 summary: finished count, winner and last of the finishers (by
/// their finish), 1-based cars; a race nobody finished says so and names the
/// leader and how far it got instead of a winner (issue 35: "0 of 64
/// finished; winner car 5 in 669.47 s, last +0.00 s").
std::string raceSummary(const RaceResult& r, const std::string& vehicle, int cars, int laps);

/// The progress line of a run going: "34 %, 120.5 s, lap 2 of 5, 3 of 64
/// finished" (a lap: "34 % of the lap, 20.5 s").
std::string runProgressText(const TestRunProgress& p, bool lap_only, int cars, int laps);

}  // namespace traction::editor
