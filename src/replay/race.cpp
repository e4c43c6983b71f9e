#include "traction/race.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <optional>
#include <stdexcept>

#include "traction/physics/constants.hpp"
#include "traction/replay_runner.hpp"
#include "traction/level_io.hpp"
#include "traction/limits.hpp"
#include "defs/byte_codec.hpp"
#include <nlohmann/json.hpp>

namespace traction {

namespace {

// Impacts closing slower than this are a touch, not an incident, m/s.
constexpr double kIncidentSpeed = 1.0;
// Each grid row starts this much after the one ahead of it, s.
constexpr double kStartStagger = 0.6;
// Gap between grid rows, bumper to bumper, m.
constexpr double kRowGap = 3.0;
// A pass counts once the passer has stayed ahead this long, s (cars side by
// side trade places tick by tick: that is not a pass yet).
constexpr double kOvertakeHold = 1.0;
// The order on the road is looked at every this many ticks.
constexpr std::uint64_t kOrderEvery = 6;

std::size_t nearestStation(const RacingLine& line, Vec2 p) {
    std::size_t best = 0;
    double bd = 1e300;
    for (std::size_t i = 0; i < line.size(); ++i) {
        const Vec2 d = line.points[i] - p;
        if (dot(d, d) < bd) {
            bd = dot(d, d);
            best = i;
        }
    }
    return best;
}

}  // namespace

bool RaceResult::all_finished() const {
    return std::all_of(cars.begin(), cars.end(), [](const RaceCarResult& c) { return c.finished; });
}

std::vector<Pose> gridPoses(const LevelDef& level, const RacingLine& line, const VehicleDef& vehicle, int cars) {
    std::vector<Pose> poses;
    const int spawns = static_cast<int>(level.spawns.size());
    for (int i = 0; i < std::min(cars, spawns); ++i) {
        const LevelSpawn& s = level.spawns[static_cast<std::size_t>(i)];
        poses.push_back({s.position, physics::degToRad(s.heading_deg)});
    }
    if (cars <= spawns) return poses;
    const std::size_t n = line.size();
    // The rearmost spawn along the line (the spawns lie within a few rows).
    double back = 0.0;
    std::size_t back_at = spawns > 0 ? nearestStation(line, level.spawns[0].position) : 0;
    for (int i = 0; i < spawns; ++i) {
        const Vec2 p = level.spawns[static_cast<std::size_t>(i)].position;
        const std::size_t k = nearestStation(line, p);
        // Signed distance along the line from spawn 0's station, within half a lap.
        double ds = line.s_m[k] - line.s_m[back_at];
        if (ds > 0.5 * line.length_m) ds -= line.length_m;
        if (ds < -0.5 * line.length_m) ds += line.length_m;
        ds += dot(p - line.points[k], line.tangents[k]);
        back = std::min(back, ds);
    }
    const double length = vehicle.body.length_m, width = vehicle.body.width_m;
    const double pitch = length + kRowGap;
    double at = line.s_m[back_at] + back;  // along the line, m (wraps)
    int placed = spawns;
    for (int row = 0; placed < cars; ++row) {
        at -= row == 0 ? pitch : pitch;
        double s = std::fmod(at, line.length_m);
        if (s < 0.0) s += line.length_m;
        // The station at s.
        std::size_t k = static_cast<std::size_t>(std::upper_bound(line.s_m.begin(), line.s_m.end(), s) -
                                                 line.s_m.begin());
        k = k == 0 ? 0 : k - 1;
        const double room_l = line.room_left_m[k], room_r = line.room_right_m[k];
        const double half_pitch = 0.5 * (width + 1.2);
        const double heading = std::atan2(line.tangents[k].y, line.tangents[k].x);
        if (room_l >= half_pitch && room_r >= half_pitch) {
            for (double side : {1.0, -1.0}) {
                if (placed >= cars) break;
                poses.push_back({line.points[k] + line.normals[k] * (side * half_pitch), heading});
                ++placed;
            }
        } else {
            poses.push_back({line.points[k], heading});
            ++placed;
        }
        if (static_cast<std::size_t>(row) > 4 * n) throw std::invalid_argument("gridPoses: no room behind the spawns");
    }
    return poses;
}

// ---- a race, tick by tick ----

struct Race::Impl {
    std::string level_ref, level_source;
    std::shared_ptr<const LevelDef> level;
    RaceConfig config;
    std::vector<RaceVehicle> vehicles;  ///< a car, in grid order
    std::vector<ReplayCar> replay_cars; ///< where each starts (inputs at the end)
    std::unique_ptr<World> world;
    std::shared_ptr<CourseCache> courses;
    DriverSet drivers;
    std::vector<VehicleId> ids;
    double predicted_lap_s = 0.0;
    std::uint64_t max_ticks = 0;
    std::vector<RaceCarResult> cars;
    std::vector<std::uint64_t> lap_start, finish_tick;
    std::uint64_t tick = 0;
    std::size_t finished = 0;
    /// The inputs recorded before the World's own record began (a resume):
    /// the World records from resumed_at on.
    std::vector<InputTape> tapes_before;
    std::uint64_t resumed_at = 0;
    // The order on the road, for the overtakes: each car's distance in laps
    // (from its station on its course's line, carried across the finish),
    // and for each pair who was ahead when last counted and how long the
    // other has been (a pass counts once it holds for kOvertakeHold).
    std::vector<double> dist_laps;
    std::vector<std::uint64_t> road_station;
    std::vector<std::int8_t> pair_ahead;   ///< [i·n + j], i < j: 1 when i was ahead
    std::vector<std::uint32_t> pair_flip;  ///< ticks the order has been the other way
    std::vector<std::vector<int>> lap_chart;
    std::vector<RaceOvertake> overtakes;

    double skillOf(std::size_t i) const { return config.skills.empty() ? config.skill : config.skills[i]; }
    double aggressionOf(std::size_t i) const {
        return config.aggressions.empty() ? RaceDriverConfig{}.aggression : config.aggressions[i];
    }
    /// The tick the rain starts at (none when dry) and what it does then.
    std::optional<std::uint64_t> rainTick() const;
    std::vector<WorldCommand> rainCommands() const;
    InputTape tapeOf(std::size_t i) const;
    void driverConfigs();
    /// The cars' stations and distances now; `first`: found anew (the start).
    void followRoad(bool first);
    void countOvertakes();
};

namespace {

void checkConfig(const RaceConfig& cfg) {
    if (cfg.cars < 1) throw std::invalid_argument("runRace: at least one car");
    if (cfg.laps < 1) throw std::invalid_argument("runRace: at least one lap");
    if (!cfg.skills.empty() && cfg.skills.size() != static_cast<std::size_t>(cfg.cars))
        throw std::invalid_argument("runRace: " + std::to_string(cfg.skills.size()) + " skills for " +
                                    std::to_string(cfg.cars) + " cars (one a car, or none)");
    for (double s : cfg.skills)
        if (!(s >= 0.0 && s <= 1.0)) throw std::invalid_argument("runRace: a skill outside 0..1");
    if (!cfg.vehicles.empty() && cfg.vehicles.size() != static_cast<std::size_t>(cfg.cars))
        throw std::invalid_argument("runRace: " + std::to_string(cfg.vehicles.size()) + " vehicles for " +
                                    std::to_string(cfg.cars) + " cars (one a car, or none)");
    for (const RaceVehicle& v : cfg.vehicles)
        if (!v.def) throw std::invalid_argument("runRace: a vehicle without a definition");
    if (!cfg.aggressions.empty() && cfg.aggressions.size() != static_cast<std::size_t>(cfg.cars))
        throw std::invalid_argument("runRace: " + std::to_string(cfg.aggressions.size()) + " aggressions for " +
                                    std::to_string(cfg.cars) + " cars (one a car, or none)");
    for (double g : cfg.aggressions)
        if (!(g >= 0.0 && g <= 1.0)) throw std::invalid_argument("runRace: an aggression outside 0..1");
    if (std::isnan(cfg.rain_at_s) || std::isinf(cfg.rain_at_s))
        throw std::invalid_argument("runRace: the rain's start is not a finite number of seconds");
    if (!(cfg.line_margin_m >= 0.0 && cfg.line_margin_m <= kMaxLineMargin))
        throw std::invalid_argument("runRace: the line margin is not 0..10 m");
}


/// The tape recorded before a resume at `from`, then the World's from
/// there: the World's record starts from a zero input, so its first tick is
/// written out whole (a control it leaves out would keep the old tape's value).
InputTape joinTapes(const InputTape& before, const InputTape& after, std::uint64_t from) {
    InputTape out = before;
    DriverInput first;
    std::size_t k = 0;
    for (; k < after.size() && after[k].tick == from; ++k) after[k].applyTo(first);
    TapeEntry e;
    e.tick = from;
    e.throttle = first.throttle;
    e.brake = first.brake;
    e.steer = first.steer;
    e.handbrake = first.handbrake;
    e.reverse = first.reverse;
    e.shift = first.shift;
    out.push_back(e);
    out.insert(out.end(), after.begin() + static_cast<std::ptrdiff_t>(k), after.end());
    return out;
}

}  // namespace

InputTape Race::Impl::tapeOf(std::size_t i) const {
    const InputTape& now = world->recordedInputs(ids[i]);
    if (tapes_before.empty()) return now;
    return joinTapes(tapes_before[i], now, resumed_at);
}

std::optional<std::uint64_t> Race::Impl::rainTick() const {
    if (config.rain_at_s < 0.0) return std::nullopt;
    return static_cast<std::uint64_t>(std::llround(config.rain_at_s * config.tick_hz));
}

std::vector<WorldCommand> Race::Impl::rainCommands() const {
    // Each surface X with a wet_X beside it in the level's table turns wet:
    // wet_X's grip, under X's name (so every region painted X changes).
    std::vector<WorldCommand> out;
    const auto at = rainTick();
    if (!at) return out;
    for (const SurfaceDef& dry : level->surfaces) {
        const auto wet = std::find_if(level->surfaces.begin(), level->surfaces.end(),
                                      [&](const SurfaceDef& s) { return s.name == "wet_" + dry.name; });
        if (wet == level->surfaces.end()) continue;
        WorldCommand c;
        c.kind = WorldCommand::Kind::SetSurface;
        c.tick = *at;
        c.surface = dry.name;
        c.values = *wet;
        c.values.name = dry.name;
        out.push_back(c);
    }
    return out;
}

void Race::Impl::driverConfigs() {
    for (std::size_t i = 0; i < ids.size(); ++i) {
        RaceDriverConfig dc;
        dc.skill = skillOf(i);
        dc.aggression = aggressionOf(i);
        dc.seed = config.seed * 1000 + i;
        dc.rubber_banding = config.rubber_banding;
        drivers.add(ids[i], courses->course(*vehicles[i].def), dc);
    }
}

void Race::Impl::followRoad(bool first) {
    const std::size_t nc = ids.size();
    if (first) {
        dist_laps.assign(nc, 0.0);
        road_station.assign(nc, 0);
    }
    for (std::size_t i = 0; i < nc; ++i) {
        const RacingLine& line = drivers.driver(i).course().line;
        const Vec2 p = world->state(ids[i]).position;
        const std::size_t n = line.size();
        // Near where it was (the whole line at the start).
        std::size_t best = static_cast<std::size_t>(road_station[i]);
        double bd = 1e300;
        auto look = [&](std::size_t k) {
            const Vec2 d = line.points[k] - p;
            if (dot(d, d) < bd) bd = dot(d, d), best = k;
        };
        if (first) {
            for (std::size_t k = 0; k < n; ++k) look(k);
        } else {
            const std::size_t at = static_cast<std::size_t>(road_station[i]);
            for (std::size_t k = 0; k <= 40; ++k) look((at + k) % n), look((at + n - k % n) % n);
        }
        const double s_now = line.s_m[best], L = line.length_m;
        if (first) {
            // Behind the finish (the line's station 0) or past it.
            dist_laps[i] = s_now < 0.5 * L ? s_now / L : s_now / L - 1.0;
        } else {
            double ds = s_now - line.s_m[static_cast<std::size_t>(road_station[i])];
            if (ds > 0.5 * L) ds -= L;
            if (ds < -0.5 * L) ds += L;
            dist_laps[i] += ds / L;
        }
        road_station[i] = best;
    }
    if (first) {
        pair_ahead.assign(nc * nc, 0);
        pair_flip.assign(nc * nc, 0);
        for (std::size_t i = 0; i < nc; ++i)
            for (std::size_t j = i + 1; j < nc; ++j) pair_ahead[i * nc + j] = dist_laps[i] >= dist_laps[j] ? 1 : -1;
    }
}

void Race::Impl::countOvertakes() {
    const std::size_t nc = ids.size();
    const auto hold = static_cast<std::uint32_t>(kOvertakeHold * config.tick_hz);
    for (std::size_t i = 0; i < nc; ++i)
        for (std::size_t j = i + 1; j < nc; ++j) {
            const std::size_t k = i * nc + j;
            // (Not once either has finished: the race between them is over.)
            if (cars[i].finished || cars[j].finished) {
                pair_flip[k] = 0;
                continue;
            }
            const std::int8_t now = dist_laps[i] >= dist_laps[j] ? 1 : -1;
            if (now == pair_ahead[k]) {
                pair_flip[k] = 0;
                continue;
            }
            pair_flip[k] += static_cast<std::uint32_t>(kOrderEvery);
            if (pair_flip[k] < hold) continue;
            pair_ahead[k] = now;
            pair_flip[k] = 0;
            const int passer = static_cast<int>(now > 0 ? i : j), passed = static_cast<int>(now > 0 ? j : i);
            overtakes.push_back({tick, passer, passed, cars[static_cast<std::size_t>(passer)].laps + 1});
            ++cars[static_cast<std::size_t>(passer)].overtakes;
            ++cars[static_cast<std::size_t>(passed)].overtaken;
        }
}

RacingLineConfig raceLineConfig(const RaceConfig& config) {
    RacingLineConfig lc;
    lc.margin_m = config.line_margin_m;
    return lc;
}

Race::Race(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Race::~Race() = default;

Race::Race(const std::string& level_ref, std::shared_ptr<const LevelDef> level, const std::string& vehicle_ref,
           std::shared_ptr<const VehicleDef> vehicle, const RaceConfig& cfg, std::shared_ptr<const RaceCourse> course,
           std::string level_source)
    : impl_(std::make_unique<Impl>()) {
    checkConfig(cfg);
    Impl& r = *impl_;
    r.level_ref = level_ref;
    r.level_source = level_source.empty() ? level_ref : std::move(level_source);
    r.level = std::move(level);
    r.config = cfg;
    r.courses = std::make_shared<CourseCache>(r.level, raceLineConfig(cfg));
    r.drivers = DriverSet(r.courses);
    if (!course) course = computeCourse(*r.level, *vehicle, raceLineConfig(cfg));
    r.courses->add(course);
    for (int i = 0; i < cfg.cars; ++i)
        r.vehicles.push_back(cfg.vehicles.empty() ? RaceVehicle{vehicle_ref, vehicle} : cfg.vehicles[static_cast<std::size_t>(i)]);
    WorldConfig wc{cfg.tick_hz};
    wc.neutral_saves = cfg.neutral_saves;
    r.world = std::make_unique<World>(r.level, wc);
    World& world = *r.world;
    std::vector<Pose> poses = gridPoses(*r.level, course->line, *vehicle, cfg.cars);
    for (std::size_t i = 0; i < cfg.starts.size() && i < poses.size(); ++i) poses[i] = cfg.starts[i];
    const int spawns = static_cast<int>(r.level->spawns.size());
    for (int i = 0; i < cfg.cars; ++i) {
        ReplayCar car;
        car.vehicle = r.vehicles[static_cast<std::size_t>(i)].ref;
        car.def = r.vehicles[static_cast<std::size_t>(i)].def;
        const bool on_spawn = i < spawns && i >= static_cast<int>(cfg.starts.size());
        car.spawn = on_spawn ? i : 0;
        Pose pose = poses[static_cast<std::size_t>(i)];
        if (!on_spawn) {
            // A grid place beyond the spawns is the racing line's, with the
            // room it has to the walls at one station: on a bend or a narrow
            // street a car there can touch a wall, and Box2D would push it
            // out, through the wall if that is nearest. The nearest place it
            // fits instead (World::nearestFreePose, this side of the walls).
            if (const std::optional<Pose> free = world.nearestFreePose(*car.def, pose)) pose = *free;
            // Through the replay's own form (degrees), so a playback starts bit for bit here.
            car.start = ReplayStart{pose.position, physics::radToDeg(pose.heading_rad), std::nullopt};
            pose = startPose(*car.start);
        } else {
            pose = world.spawnPose(i);
        }
        try {
            r.ids.push_back(world.addVehicle(car.def, pose));
        } catch (const std::invalid_argument& e) {
            // A spawn of the level the car is too large for, or no free place near a grid spot.
            throw std::invalid_argument("race: car " + std::to_string(i + 1) + " (" + car.vehicle + ") at " +
                                        (on_spawn ? "spawn " + std::to_string(i) : "grid place " + std::to_string(i + 1)) +
                                        ": " + e.what());
        }
        r.replay_cars.push_back(std::move(car));
    }
    world.setRecording(true);
    r.driverConfigs();
    r.predicted_lap_s = r.drivers.driver(0).plan().lap_time_s;
    const double max_s = cfg.max_seconds > 0.0 ? cfg.max_seconds : 2.5 * cfg.laps * r.predicted_lap_s + 60.0;
    r.max_ticks = static_cast<std::uint64_t>(max_s * cfg.tick_hz);
    r.cars.resize(r.ids.size());
    r.lap_start.assign(r.ids.size(), 0);
    r.finish_tick.assign(r.ids.size(), 0);
    r.followRoad(true);
}

bool Race::over() const { return impl_->tick >= impl_->max_ticks || impl_->finished >= impl_->ids.size(); }
std::uint64_t Race::tick() const { return impl_->tick; }
const World& Race::world() const { return *impl_->world; }
const DriverSet& Race::drivers() const { return impl_->drivers; }
const RaceConfig& Race::config() const { return impl_->config; }

void Race::step() {
    Impl& r = *impl_;
    World& world = *r.world;
    const RaceConfig& cfg = r.config;
    const std::vector<VehicleId>& ids = r.ids;
    // Rain: before the tick at its second is stepped (a replay's event acts
    // before its tick's step too), so the drivers read the wet grip at once.
    if (const auto rain = r.rainTick(); rain && *rain == world.tick())
        for (const WorldCommand& c : r.rainCommands()) world.setSurface(c.surface, c.values);
    for (std::size_t i = 0; i < ids.size(); ++i) {
        // A staggered start: row k of the grid (two cars a row) goes
        // kStartStagger·k after the first, so the field reaches the first
        // bend strung out rather than eight abreast. A held car's driver
        // is not asked yet (it would count the wait as being stuck).
        DriverInput in;
        if (static_cast<double>(r.tick) < kStartStagger * cfg.tick_hz * static_cast<double>(i / 2))
            in.brake = 1.0;
        else
            in = r.drivers.driver(i).drive(world, ids[i]);
        world.setInput(ids[i], in);
    }
    world.step();
    ++r.tick;
    const std::uint64_t tick = r.tick;
    for (const ContactEvent& c : world.contacts()) {
        if (c.a.kind != BodyKind::Vehicle || c.approach_speed_mps < kIncidentSpeed) continue;
        const auto it = std::find(ids.begin(), ids.end(), c.a.id);
        if (it == ids.end()) continue;
        RaceCarResult& rc = r.cars[static_cast<std::size_t>(it - ids.begin())];
        if (c.b.kind == BodyKind::Vehicle) {
            ++rc.car_contacts;
            const auto jt = std::find(ids.begin(), ids.end(), c.b.id);
            if (jt != ids.end()) ++r.cars[static_cast<std::size_t>(jt - ids.begin())].car_contacts;
        } else if (c.b.kind == BodyKind::Wall || c.b.kind == BodyKind::Obstacle) {
            ++rc.wall_contacts;
            rc.wall_impacts.push_back({tick, c.b, c.approach_speed_mps});
        }
    }
    for (std::size_t i = 0; i < ids.size(); ++i) {
        RaceCarResult& rc = r.cars[i];
        const RaceProgress& p = world.progress(ids[i]);
        if (p.laps > rc.laps && !rc.finished) {
            rc.lap_times_s.push_back(static_cast<double>(tick - r.lap_start[i]) / cfg.tick_hz);
            r.lap_start[i] = tick;
            rc.laps = p.laps;
            if (r.lap_chart.size() < static_cast<std::size_t>(rc.laps)) r.lap_chart.resize(static_cast<std::size_t>(rc.laps));
            std::vector<int>& across = r.lap_chart[static_cast<std::size_t>(rc.laps) - 1];
            across.push_back(static_cast<int>(i));
            rc.positions_by_lap.push_back(static_cast<int>(across.size()));
            if (rc.laps >= cfg.laps) {
                rc.finished = true;
                r.finish_tick[i] = tick;
                ++r.finished;
            }
        }
    }
    r.followRoad(false);
    if (tick % kOrderEvery == 0) r.countOvertakes();
    if (cfg.after_tick) cfg.after_tick(world);
}

RaceResult Race::result() const {
    const Impl& r = *impl_;
    const World& world = *r.world;
    const RaceConfig& cfg = r.config;
    const std::vector<VehicleId>& ids = r.ids;
    RaceResult result;
    result.predicted_lap_s = r.predicted_lap_s;
    result.cars = r.cars;
    result.lap_chart = r.lap_chart;
    result.laps = cfg.laps;
    result.overtakes = r.overtakes;
    const std::uint64_t tick = r.tick;
    ReplayDef& rp = result.replay;
    rp.level = r.level_ref;
    rp.level_def = r.level;
    rp.tick_hz = cfg.tick_hz;
    if (cfg.neutral_saves) rp.neutral_saves = true;
    rp.cars = r.replay_cars;
    if (const auto rain = r.rainTick(); rain && *rain < world.tick())
        for (const WorldCommand& c : r.rainCommands()) rp.events.push_back(ReplayEvent{-1, c});
    rp.ticks = tick;
    result.ticks = tick;
    result.state_hash = world.stateHash();
    ReplayExpect e;
    e.state_hash = result.state_hash;
    for (std::size_t i = 0; i < ids.size(); ++i) {
        RaceCarResult& rc = result.cars[i];
        const RaceDriver& driver = r.drivers.driver(i);
        rc.car = static_cast<int>(i);
        rc.skill = r.skillOf(i);
        rc.vehicle = r.vehicles[i].def->name;
        rc.mistakes = driver.mistakes();
        rc.stuck_s = driver.stuckSeconds();
        rc.replans = driver.replans();
        rc.total_s = static_cast<double>(rc.finished ? r.finish_tick[i] : tick) / cfg.tick_hz;
        if (!rc.lap_times_s.empty()) rc.best_lap_s = *std::min_element(rc.lap_times_s.begin(), rc.lap_times_s.end());
        if (!rc.finished) {
            const VehicleState& s = world.state(ids[i]);
            char buf[200];
            std::snprintf(buf, sizeof buf, "%d of %d laps after %.0f s, at (%.0f, %.0f) heading for checkpoint %d (/checkpoints/%d)%s",
                          rc.laps, cfg.laps, rc.total_s, s.position.x, s.position.y,
                          world.progress(ids[i]).next_checkpoint + 1, world.progress(ids[i]).next_checkpoint,
                          driver.mode() == DriverMode::Reversing || s.speed_mps < 0.5 ? ", stuck" : ", still going when the time ran out");
            rc.why_not = buf;
        }
        rp.cars[i].inputs = r.tapeOf(i);
        ReplayCarExpect ce;
        ce.laps = world.progress(ids[i]).laps;
        e.cars.push_back(ce);
    }
    rp.expect = e;
    // The order: finishers by their finish, then the rest by laps, then checkpoints.
    result.order.resize(ids.size());
    for (std::size_t i = 0; i < ids.size(); ++i) result.order[i] = static_cast<int>(i);
    std::vector<int> checkpoints(ids.size());
    for (std::size_t i = 0; i < ids.size(); ++i) {
        const RaceProgress& p = world.progress(ids[i]);
        checkpoints[i] = p.laps * static_cast<int>(r.level->checkpoints.size()) + p.next_checkpoint;
    }
    std::stable_sort(result.order.begin(), result.order.end(), [&](int a, int b) {
        const RaceCarResult &x = result.cars[static_cast<std::size_t>(a)], &y = result.cars[static_cast<std::size_t>(b)];
        if (x.finished != y.finished) return x.finished;
        if (x.finished) return r.finish_tick[static_cast<std::size_t>(a)] < r.finish_tick[static_cast<std::size_t>(b)];
        return checkpoints[static_cast<std::size_t>(a)] > checkpoints[static_cast<std::size_t>(b)];
    });
    for (std::size_t k = 0; k < result.order.size(); ++k)
        result.cars[static_cast<std::size_t>(result.order[k])].position = static_cast<int>(k) + 1;
    return result;
}

// ---- the race's state: the World's extension (docs/ai.md, "Rollback") ----

namespace {

constexpr const char* kResume = "Race::resume";
constexpr char kRaceTag[4] = {'T', 'R', 'R', 'C'};
/// 1: the first; 2: the aggressions and the rain's start after the seed;
/// 3: the racing line's margin after the rain's start.
constexpr std::uint32_t kRaceVersion = 3;

// The visitor's fields for both directions (the codec's Writer and Reader
// take each by reference, so one list writes and reads).
template <class A> void io(A& a, InputTape& tape) {
    const std::size_t n = a.count(tape.size(), 10, "tape entries");
    if (A::reading) tape.resize(n);
    for (TapeEntry& e : tape) {
        std::uint8_t mask = static_cast<std::uint8_t>((e.throttle ? 1 : 0) | (e.brake ? 2 : 0) | (e.steer ? 4 : 0) |
                                                      (e.handbrake ? 8 : 0) | (e.reverse ? 16 : 0));
        a.f(e.tick, "tape tick"), a.f(mask, "tape entry");
        if (mask > 31) a.refuse("a tape entry's controls " + std::to_string(mask));
        auto opt = [&](std::optional<double>& v, int bit) {
            if (!(mask & bit)) return;
            double x = v.value_or(0.0);
            a.f(x, "tape control");
            if (!(x >= -1.0 && x <= 1.0)) a.refuse("a tape control of " + std::to_string(x));
            v = x;
        };
        opt(e.throttle, 1), opt(e.brake, 2), opt(e.steer, 4), opt(e.handbrake, 8);
        if (mask & 16) {
            bool r = e.reverse.value_or(false);
            a.f(r, "tape reverse");
            e.reverse = r;
        }
        a.f(e.shift, "tape shift");
        if (e.shift < -1 || e.shift > 1) a.refuse("a tape shift of " + std::to_string(e.shift));
    }
}

template <class A> void io(A& a, RaceCarResult::Impact& i) {
    std::uint8_t kind = static_cast<std::uint8_t>(i.body.kind);
    a.f(i.tick, "impact"), a.f(kind, "impact"), a.f(i.body.id, "impact"), a.f(i.approach_mps, "impact");
    if (kind > static_cast<std::uint8_t>(BodyKind::Prop)) a.refuse("an impact with body kind " + std::to_string(kind));
    i.body.kind = static_cast<BodyKind>(kind);
}

template <class A> void io(A& a, double& d) { a.f(d, "number"); }
template <class A> void io(A& a, int& d) { a.f(d, "number"); }
template <class A> void io(A& a, std::uint32_t& d) { a.f(d, "number"); }
template <class A> void io(A& a, std::int8_t& d) {
    std::uint8_t b = static_cast<std::uint8_t>(d);
    a.f(b, "order");
    d = static_cast<std::int8_t>(b);
}
template <class A> void io(A& a, RaceOvertake& o) { a.f(o.tick, "overtake"), a.f(o.car, "overtake"), a.f(o.passed, "overtake"), a.f(o.lap, "overtake"); }
template <class A> void io(A& a, std::vector<int>& v);
template <class A, class T> void list(A& a, std::vector<T>& v, std::size_t min_item, const char* what) {
    const std::size_t n = a.count(v.size(), min_item, what);
    if (A::reading) v.resize(n);
    for (T& x : v) io(a, x);
}
template <class A> void io(A& a, std::vector<int>& v) { list(a, v, 4, "cars"); }

/// The race's own part, in order: how it was set up, then each car's race so far.
template <class A>
void io(A& a, Race::Impl& r, std::vector<std::uint32_t>& ids, std::vector<InputTape>& tapes, std::uint32_t version) {
    RaceConfig& c = r.config;
    a.f(r.level_ref, "level"), a.f(r.level_source, "level");
    std::uint32_t cars = static_cast<std::uint32_t>(r.replay_cars.size());
    a.f(cars, "cars");
    if (cars < 1 || cars > limits::kDefaultMaxCars) a.refuse(std::to_string(cars) + " cars");
    c.cars = static_cast<int>(cars);
    a.f(c.laps, "laps"), a.f(c.tick_hz, "tick rate"), a.f(c.skill, "skill");
    list(a, c.skills, 8, "skills");
    a.f(c.seed, "seed"), a.f(c.rubber_banding, "rubber banding"), a.f(c.neutral_saves, "mode");
    if (version >= 2) list(a, c.aggressions, 8, "aggressions"), a.f(c.rain_at_s, "rain");
    if (version >= 3) a.f(c.line_margin_m, "line margin");
    a.f(c.max_seconds, "max seconds"), a.f(r.max_ticks, "max ticks"), a.f(r.predicted_lap_s, "predicted lap");
    if (A::reading) {
        if (c.laps < 1 || c.laps > 1000000) a.refuse("laps " + std::to_string(c.laps));
        if (!(c.tick_hz >= kMinTickHz && c.tick_hz <= kMaxTickHz)) a.refuse("tick rate " + std::to_string(c.tick_hz));
        if (!(c.skill >= 0.0 && c.skill <= 1.0)) a.refuse("skill " + std::to_string(c.skill));
        if (!c.skills.empty() && c.skills.size() != cars) a.refuse(std::to_string(c.skills.size()) + " skills");
        for (double k : c.skills)
            if (!(k >= 0.0 && k <= 1.0)) a.refuse("a skill of " + std::to_string(k));
        if (!c.aggressions.empty() && c.aggressions.size() != cars) a.refuse(std::to_string(c.aggressions.size()) + " aggressions");
        for (double g : c.aggressions)
            if (!(g >= 0.0 && g <= 1.0)) a.refuse("an aggression of " + std::to_string(g));
        if (!std::isfinite(c.rain_at_s)) a.refuse("the rain's start " + std::to_string(c.rain_at_s));
        if (!(c.line_margin_m >= 0.0 && c.line_margin_m <= kMaxLineMargin))
            a.refuse("a line margin of " + std::to_string(c.line_margin_m) + " m");
        r.replay_cars.resize(cars), r.vehicles.resize(cars), r.cars.resize(cars);
        r.lap_start.resize(cars), r.finish_tick.resize(cars), ids.resize(cars), tapes.resize(cars);
        r.dist_laps.resize(cars), r.road_station.resize(cars);
    }
    for (std::size_t i = 0; i < cars; ++i) {
        ReplayCar& car = r.replay_cars[i];
        RaceCarResult& res = r.cars[i];
        a.f(car.vehicle, "vehicle"), a.f(car.spawn, "spawn");
        bool start = car.start.has_value();
        a.f(start, "start");
        if (start) {
            ReplayStart st = car.start.value_or(ReplayStart{});
            a.f(st.position.x, "start"), a.f(st.position.y, "start"), a.f(st.heading_deg, "start");
            car.start = st;
        }
        a.f(ids[i], "car id");
        a.f(res.laps, "laps done");
        list(a, res.lap_times_s, 8, "lap times");
        a.f(res.finished, "finished"), a.f(r.finish_tick[i], "finish"), a.f(r.lap_start[i], "lap start");
        a.f(res.wall_contacts, "wall contacts");
        list(a, res.wall_impacts, 21, "impacts");
        a.f(res.car_contacts, "car contacts");
        a.f(res.overtakes, "overtakes"), a.f(res.overtaken, "overtaken");
        list(a, res.positions_by_lap, 4, "positions by lap");
        a.f(r.dist_laps[i], "distance"), a.f(r.road_station[i], "station");
        io(a, tapes[i]);
    }
    list(a, r.pair_ahead, 1, "order");
    list(a, r.pair_flip, 4, "order");
    list(a, r.lap_chart, 8, "lap chart");
    list(a, r.overtakes, 20, "overtakes");
    if (A::reading) {
        if (r.pair_ahead.size() != std::size_t{cars} * cars || r.pair_flip.size() != r.pair_ahead.size())
            a.refuse("the order of " + std::to_string(r.pair_ahead.size()) + " pairs for " + std::to_string(cars) + " cars");
        for (const std::vector<int>& lap : r.lap_chart)
            for (int k : lap)
                if (k < 0 || static_cast<std::uint32_t>(k) >= cars) a.refuse("car " + std::to_string(k) + " in the lap chart");
        for (const RaceOvertake& o : r.overtakes)
            if (o.car < 0 || o.passed < 0 || static_cast<std::uint32_t>(o.car) >= cars ||
                static_cast<std::uint32_t>(o.passed) >= cars)
                a.refuse("an overtake of car " + std::to_string(o.car));
    }
    a.f(r.tick, "tick");
    std::uint64_t finished = r.finished;
    a.f(finished, "finished cars");
    if (finished > cars) a.refuse(std::to_string(finished) + " cars finished of " + std::to_string(cars));
    r.finished = static_cast<std::size_t>(finished);
}

}  // namespace

std::vector<std::uint8_t> Race::saveStateBytes() const {
    Impl& r = *impl_;  // (the writer takes fields by reference; nothing changes)
    std::vector<std::uint32_t> ids(r.ids.begin(), r.ids.end());
    std::vector<InputTape> tapes;
    for (std::size_t i = 0; i < r.ids.size(); ++i) tapes.push_back(r.tapeOf(i));
    bytes::Writer w;
    w.put(kRaceTag, 4);
    w.u32(kRaceVersion);
    w.u64(0);  // the race part's length, below
    io(w, r, ids, tapes, kRaceVersion);
    std::vector<std::uint8_t> ext = w.finish();
    const std::uint64_t length = ext.size();
    for (int i = 0; i < 8; ++i) ext[8 + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(length >> (8 * i));
    r.drivers.saveBytes(ext);
    return r.world->saveStateBytes(ext);
}

std::unique_ptr<Race> Race::resume(const std::uint8_t* data, std::size_t size, std::function<void(World&)> after_tick) {
    const std::vector<std::uint8_t> ext = World::stateBytesExtension(data, size);
    bytes::Reader head(ext.data(), ext.size(), kResume);
    if (ext.size() < 16 || std::memcmp(ext.data(), kRaceTag, 4) != 0)
        head.refuse("the state bytes hold no race (saved by a World or drivers alone, not by traction race)");
    head.u32("tag");
    const std::uint32_t version = head.u32("version");
    if (version < 1 || version > kRaceVersion)
        head.refuse("race version " + std::to_string(version) + ", this build reads versions 1 to " + std::to_string(kRaceVersion));
    const std::uint64_t length = head.u64("length");
    if (length < 16 || length > ext.size()) head.refuse("the race's part is truncated");
    auto impl = std::make_unique<Impl>();
    Impl& r = *impl;
    std::vector<std::uint32_t> ids;
    std::vector<InputTape> tapes;
    bytes::Reader body(ext.data() + 16, static_cast<std::size_t>(length) - 16, kResume);
    io(body, r, ids, tapes, version);
    if (body.left() != 0) body.refuse(std::to_string(body.left()) + " bytes after the race (corrupted)");
    r.config.after_tick = std::move(after_tick);
    r.level = std::make_shared<const LevelDef>(loadLevel(r.level_source));
    WorldConfig wc{r.config.tick_hz};
    wc.neutral_saves = r.config.neutral_saves;
    r.world = std::make_unique<World>(r.level, wc);
    // The cars' definitions from the World's part: each car's vehicle and course.
    const std::vector<World::StateBytesCar> in_bytes = r.world->stateBytesCars(data, size);
    for (std::size_t i = 0; i < ids.size(); ++i) {
        const auto it = std::find_if(in_bytes.begin(), in_bytes.end(),
                                     [&](const World::StateBytesCar& c) { return c.id == ids[i]; });
        if (it == in_bytes.end()) head.refuse("the race's car " + std::to_string(i + 1) + " is not in the World's state");
        r.vehicles[i] = RaceVehicle{r.replay_cars[i].vehicle, it->def};
        r.replay_cars[i].def = it->def;
        r.ids.push_back(ids[i]);
    }
    r.courses = std::make_shared<CourseCache>(r.level, raceLineConfig(r.config));
    r.drivers = DriverSet(r.courses);
    const std::uint8_t* drivers = ext.data() + length;
    r.drivers.restoreStateBytes(*r.world, data, size, drivers, ext.size() - static_cast<std::size_t>(length));
    if (r.drivers.cars() != r.ids) head.refuse("the race's drivers are not its cars (corrupted)");
    r.tapes_before = std::move(tapes);
    r.resumed_at = r.tick;
    if (r.world->tick() != r.tick) head.refuse("the race's tick differs from the World's (corrupted)");
    for (std::size_t i = 0; i < r.ids.size(); ++i)
        if (r.road_station[i] >= r.drivers.driver(i).course().line.size())
            head.refuse("car " + std::to_string(i + 1) + "'s station beyond its line (corrupted)");
    return std::unique_ptr<Race>(new Race(std::move(impl)));
}

RaceResult runRace(const std::string& level_ref, std::shared_ptr<const LevelDef> level,
                   const std::string& vehicle_ref, std::shared_ptr<const VehicleDef> vehicle,
                   const RaceConfig& cfg, std::shared_ptr<const RaceCourse> course) {
    Race race(level_ref, std::move(level), vehicle_ref, std::move(vehicle), cfg, std::move(course));
    while (!race.over()) race.step();
    return race.result();
}

std::string raceResultsJson(const RaceResult& res) {
    using nlohmann::json;
    json cars = json::array();
    for (const RaceCarResult& c : res.cars) {
        json positions = json::array();
        for (int p : c.positions_by_lap) positions.push_back(p);
        cars.push_back({{"car", c.car + 1},
                        {"grid", c.car + 1},
                        {"vehicle", c.vehicle},
                        {"skill", c.skill},
                        {"position", c.position},
                        {"finished", c.finished},
                        {"laps", c.laps},
                        {"lap_times_s", c.lap_times_s},
                        {"best_lap_s", c.best_lap_s},
                        {"total_s", c.total_s},
                        {"wall_contacts", c.wall_contacts},
                        {"car_contacts", c.car_contacts},
                        {"stuck_s", c.stuck_s},
                        {"mistakes", c.mistakes},
                        {"overtakes", c.overtakes},
                        {"overtaken", c.overtaken},
                        {"positions_by_lap", positions}});
        if (!c.finished) cars.back()["why_not"] = c.why_not;
    }
    json chart = json::array();
    for (const std::vector<int>& lap : res.lap_chart) {
        json order = json::array();
        for (int c : lap) order.push_back(c + 1);
        chart.push_back(order);
    }
    json passes = json::array();
    const double hz = res.replay.tick_hz;
    for (const RaceOvertake& o : res.overtakes)
        passes.push_back({{"time_s", static_cast<double>(o.tick) / hz}, {"car", o.car + 1}, {"passed", o.passed + 1}, {"lap", o.lap}});
    json order = json::array();
    for (int c : res.order) order.push_back(c + 1);
    json j = {{"format", "traction-race-results"},
              {"version", 1},
              {"level", res.replay.level},
              {"laps", res.laps},
              {"ticks", res.ticks},
              {"tick_hz", hz},
              {"state_hash", hashToHex(res.state_hash)},
              {"predicted_lap_s", res.predicted_lap_s},
              {"finishing_order", order},
              {"cars", cars},
              {"lap_chart", chart},
              {"overtakes", passes}};
    return j.dump(2) + "\n";
}

std::string raceTable(const RaceResult& res) {
    std::string out = "pos  car  laps  best lap   total     gap       walls  cars  passes  stuck\n";
    const RaceCarResult* winner = res.order.empty() ? nullptr : &res.cars[static_cast<std::size_t>(res.order[0])];
    char buf[256];
    for (int idx : res.order) {
        const RaceCarResult& c = res.cars[static_cast<std::size_t>(idx)];
        char gap[32];
        if (&c == winner) std::snprintf(gap, sizeof gap, "-");
        else if (c.finished && winner->finished) std::snprintf(gap, sizeof gap, "+%.2f s", c.total_s - winner->total_s);
        else std::snprintf(gap, sizeof gap, "+%d lap%s", winner->laps - c.laps, winner->laps - c.laps == 1 ? "" : "s");
        char best[32];
        if (c.best_lap_s > 0.0) std::snprintf(best, sizeof best, "%.2f s", c.best_lap_s);
        else std::snprintf(best, sizeof best, "-");
        char total[32];
        if (c.finished) std::snprintf(total, sizeof total, "%.2f s", c.total_s);
        else std::snprintf(total, sizeof total, "DNF");
        std::snprintf(buf, sizeof buf, "%-4d %-4d %-5d %-10s %-9s %-9s %-6d %-5d %-7d %.1f s%s%s\n", c.position,
                      c.car + 1, c.laps, best, total, gap, c.wall_contacts, c.car_contacts, c.overtakes, c.stuck_s,
                      c.finished ? "" : "  ",
                      c.finished ? "" : c.why_not.c_str());
        out += buf;
    }
    return out;
}

}  // namespace traction
