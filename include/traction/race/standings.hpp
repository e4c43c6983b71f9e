#pragma once
// A race's standings from a World (traction::race, docs/race.md): each car's
// position, laps, how far along the race it is, its gaps to the leader and
// to the car ahead, whether it is going the wrong way or is off the track,
// and the nearest point on the track for a respawn. No SDL, no renderer: a
// game with its own drawing ranks its cars with this.
//
// Position rule (the one the renderer's race panel and the play window's
// HUD had): a car that has done the race's laps ranks by the tick it did
// them; the others by checkpoints passed (laps × checkpoints + the next
// one), then by the straight distance from the car's centre to the middle of
// its next checkpoint, the nearer first; ties keep World::vehicles() order.
//
// Everything is read from the World after a tick, and what it keeps between
// ticks (when each car passed each metre of the race, and whether it went
// the wrong way in the last second) is stamped with the tick and taken back
// when the World's tick goes back: after a rollback, update() at each
// re-simulated tick gives what a run without the rollback gave.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "traction/level.hpp"
#include "traction/vec2.hpp"
#include "traction/world.hpp"

namespace traction::race {

struct StandingsConfig {
    /// The race's laps: a car that has done them is finished and keeps its
    /// place (the World goes on counting laps as it rolls on). 0: no end.
    int laps = 0;
    /// Wrong way: moving back along the track faster than this, m/s, facing
    /// more than 90° from the race's way, ...
    double wrong_way_speed_mps = 1.0;
    /// ... for this long without a break, s (a spin is not a wrong way).
    double wrong_way_s = 1.0;
    /// Off track: at least this many of the four wheels on a surface the
    /// road is not (4: all four, as a track-limits rule has it).
    int off_track_wheels = 4;
    /// The race's progress is kept at a mark every this many metres (the
    /// gaps are interpolated between them), m.
    double mark_m = 1.0;
};

/// A point on the track's line (Standings::nearestOnTrack).
struct TrackPoint {
    Vec2 position;            ///< on the line, m
    double heading_rad = 0.0; ///< along the line, the way the race goes
    double s_m = 0.0;         ///< distance along the line from its start, m, [0, length)
    double distance_m = 0.0;  ///< from the point asked about, m
    /// Where a car respawned there would stand, facing the race's way.
    Pose pose() const { return Pose{position, heading_rad}; }
};

/// One car's line in the standings.
struct CarStanding {
    VehicleId vehicle = 0;
    int position = 0;         ///< 1 = the leader
    int laps = 0;             ///< laps completed (at most the race's once finished)
    int next_checkpoint = 0;  ///< the checkpoint it must cross next (its index in the level)
    bool finished = false;    ///< has done the race's laps
    std::uint64_t finish_tick = 0;  ///< World::tick() when it did (0: not yet)
    /// How far along the race it is, m: laps × the lap's length plus the
    /// way along this lap from the line that completes one (the level's
    /// last checkpoint); negative behind that line before the start.
    double progress_m = 0.0;
    /// How long ago the leader was where this car is now, s (0 for the
    /// leader, and while the leader has not been here); for a finisher, how
    /// long after the winner it finished.
    double gap_to_leader_s = 0.0;
    /// The same for the car one place ahead.
    double gap_to_ahead_s = 0.0;
    bool wrong_way = false;   ///< going back along the track (StandingsConfig)
    int wheels_off = 0;       ///< wheels on a surface the road is not
    bool off_track = false;   ///< wheels_off ≥ StandingsConfig::off_track_wheels
};

class Standings {
public:
    /// The track is the level's driving line (rounded, as
    /// drivingLinePath gives it) or, without one, the middles of its
    /// checkpoints in order; `track`, when given, is the line instead (a
    /// racing line's points: RaceCourse::line.points), a closed loop the
    /// way the race goes. The road's surfaces are those under the track.
    /// Throws std::invalid_argument for a null level, negative laps, a
    /// value of the config out of its range or a track of fewer than 3
    /// points or a non-finite one.
    explicit Standings(std::shared_ptr<const LevelDef> level, StandingsConfig config = {},
                       std::vector<Vec2> track = {});

    /// After each tick (and once at the start): the standings of `world`'s
    /// cars now. Cars added or removed since the last call are taken in or
    /// dropped. A World whose tick went back (a restore) takes back what was
    /// kept of the ticks after it.
    void update(const World& world);

    /// Every car, in World::vehicles() order.
    const std::vector<CarStanding>& cars() const { return cars_; }
    /// Indices into cars() by position, the leader first.
    const std::vector<std::size_t>& order() const { return order_; }
    /// The car of this id, or nullptr.
    const CarStanding* car(VehicleId id) const;

    /// The point of the track nearest `point` (a respawn: put the car at
    /// its pose()); none when the level gives no track.
    std::optional<TrackPoint> nearestOnTrack(Vec2 point) const;
    /// The track's line (closed: the last point joins the first), m.
    const std::vector<Vec2>& track() const { return track_; }
    /// Its length, m (0: no track).
    double lapLength() const { return length_; }
    /// The names of the surfaces the track runs on (the road's).
    const std::vector<std::string>& roadSurfaces() const { return road_; }

    const StandingsConfig& config() const { return config_; }

private:
    /// Per car, what update() keeps between ticks, each entry stamped with
    /// its tick (a restore takes back the later ones).
    struct Kept {
        VehicleId vehicle = 0;
        /// When it first reached each mark of progress (mark k: k × mark_m
        /// from the lap's line), in ticks, between the ticks either side of
        /// the crossing (ascending), and how fast it went then, m a tick.
        struct Mark {
            double tick = 0.0;
            double rate = 0.0;  ///< along the track, m a tick, ≥ 0
            /// The progress the tick is of: the mark's own, or beyond it for
            /// the marks it was already past when it was first seen (a car
            /// added, standings made, or gone on while nobody looked).
            double at_m = 0.0;
        };
        std::vector<Mark> marks;
        /// A ring of the last ticks: twice the wrong way's window and 16
        /// more (a rollback that deep is exact).
        struct Tick {
            std::uint64_t tick_plus_1 = 0;  ///< the tick it is of, + 1 (0: none)
            bool wrong = false;             ///< going the wrong way in it
            double progress_m = 0.0;
        };
        std::vector<Tick> ring;
    };
    std::size_t segmentNear(Vec2 p, double* s_out, Vec2* at_out, double* d_out) const;
    /// The race's progress of a car `s` metres along the track, m.
    double progressOf(double s, const RaceProgress& race) const;
    bool onRoad(const SurfaceDef* s);
    double passedAt(const std::vector<Kept::Mark>& marks, double progress_m, double now) const;

    std::shared_ptr<const LevelDef> level_;
    StandingsConfig config_;
    std::vector<Vec2> track_;
    std::vector<double> s_;         ///< distance along the track to each point, m
    double length_ = 0.0;
    std::vector<double> checkpoint_u_;  ///< each checkpoint's way along a lap from the lap's line, m
    double finish_s_ = 0.0;             ///< the lap's line (the last checkpoint) along the track, m
    // A grid of the track's segments (nearestOnTrack without history).
    double cell_m_ = 10.0;
    Vec2 grid_origin_;
    int grid_w_ = 0, grid_h_ = 0;
    std::vector<std::vector<std::uint32_t>> grid_;
    std::vector<std::string> road_;
    std::vector<std::pair<const SurfaceDef*, bool>> road_seen_;  ///< a cache: a surface's answer
    std::vector<CarStanding> cars_;
    std::vector<Kept> kept_;
    std::vector<std::size_t> order_;
    std::vector<long> passed_;     ///< by car: checkpoints passed
    std::vector<double> to_next_;  ///< by car: to its next checkpoint's middle, m
};

}  // namespace traction::race
