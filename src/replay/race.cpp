#include "traction/race.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "traction/physics/constants.hpp"
#include "traction/replay_runner.hpp"

namespace traction {

namespace {

// Impacts closing slower than this are a touch, not an incident, m/s.
constexpr double kIncidentSpeed = 1.0;
// Each grid row starts this much after the one ahead of it, s.
constexpr double kStartStagger = 0.6;
// Gap between grid rows, bumper to bumper, m.
constexpr double kRowGap = 3.0;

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

RaceResult runRace(const std::string& level_ref, std::shared_ptr<const LevelDef> level,
                   const std::string& vehicle_ref, std::shared_ptr<const VehicleDef> vehicle,
                   const RaceConfig& cfg, std::shared_ptr<const RaceCourse> course) {
    if (cfg.cars < 1) throw std::invalid_argument("runRace: at least one car");
    if (cfg.laps < 1) throw std::invalid_argument("runRace: at least one lap");
    if (!course) course = computeCourse(*level, *vehicle);
    RaceResult result;
    World world(level, WorldConfig{cfg.tick_hz});
    std::vector<Pose> poses = gridPoses(*level, course->line, *vehicle, cfg.cars);
    for (std::size_t i = 0; i < cfg.starts.size() && i < poses.size(); ++i) poses[i] = cfg.starts[i];
    const int spawns = static_cast<int>(level->spawns.size());
    std::vector<VehicleId> ids;
    ReplayDef& r = result.replay;
    r.level = level_ref;
    r.level_def = level;
    r.tick_hz = cfg.tick_hz;
    for (int i = 0; i < cfg.cars; ++i) {
        ReplayCar car;
        car.vehicle = vehicle_ref;
        car.def = vehicle;
        const bool on_spawn = i < spawns && i >= static_cast<int>(cfg.starts.size());
        car.spawn = on_spawn ? i : 0;
        Pose pose = poses[static_cast<std::size_t>(i)];
        if (!on_spawn) {
            // Through the replay's own form (degrees), so a playback starts bit for bit here.
            car.start = ReplayStart{pose.position, physics::radToDeg(pose.heading_rad), std::nullopt};
            pose = startPose(*car.start);
        } else {
            pose = world.spawnPose(i);
        }
        ids.push_back(world.addVehicle(vehicle, pose));
        r.cars.push_back(std::move(car));
    }
    world.setRecording(true);
    std::vector<RaceDriver> drivers;
    drivers.reserve(ids.size());
    for (std::size_t i = 0; i < ids.size(); ++i) {
        RaceDriverConfig dc;
        dc.skill = cfg.skill;
        dc.seed = cfg.seed * 1000 + i;
        dc.rubber_banding = cfg.rubber_banding;
        drivers.emplace_back(course, dc);
        drivers.back().setRivals(ids);
    }
    result.predicted_lap_s = drivers.front().plan().lap_time_s;
    const double max_s = cfg.max_seconds > 0.0 ? cfg.max_seconds : 2.5 * cfg.laps * result.predicted_lap_s + 60.0;
    const auto max_ticks = static_cast<std::uint64_t>(max_s * cfg.tick_hz);
    result.cars.resize(ids.size());
    std::vector<std::uint64_t> lap_start(ids.size(), 0), finish_tick(ids.size(), 0);
    std::uint64_t tick = 0;
    std::size_t finished = 0;
    while (tick < max_ticks && finished < ids.size()) {
        for (std::size_t i = 0; i < ids.size(); ++i) {
            // A staggered start: row k of the grid (two cars a row) goes
            // kStartStagger·k after the first, so the field reaches the first
            // bend strung out rather than eight abreast. A held car's driver
            // is not asked yet (it would count the wait as being stuck).
            DriverInput in;
            if (static_cast<double>(tick) < kStartStagger * cfg.tick_hz * static_cast<double>(i / 2))
                in.brake = 1.0;
            else
                in = drivers[i].drive(world, ids[i]);
            world.setInput(ids[i], in);
        }
        world.step();
        ++tick;
        for (const ContactEvent& c : world.contacts()) {
            if (c.a.kind != BodyKind::Vehicle || c.approach_speed_mps < kIncidentSpeed) continue;
            const auto it = std::find(ids.begin(), ids.end(), c.a.id);
            if (it == ids.end()) continue;
            RaceCarResult& rc = result.cars[static_cast<std::size_t>(it - ids.begin())];
            if (c.b.kind == BodyKind::Vehicle) {
                ++rc.car_contacts;
                const auto jt = std::find(ids.begin(), ids.end(), c.b.id);
                if (jt != ids.end()) ++result.cars[static_cast<std::size_t>(jt - ids.begin())].car_contacts;
            } else if (c.b.kind == BodyKind::Wall || c.b.kind == BodyKind::Obstacle) {
                ++rc.wall_contacts;
                rc.wall_impacts.push_back({tick, c.b, c.approach_speed_mps});
            }
        }
        for (std::size_t i = 0; i < ids.size(); ++i) {
            RaceCarResult& rc = result.cars[i];
            const RaceProgress& p = world.progress(ids[i]);
            if (p.laps > rc.laps && !rc.finished) {
                rc.lap_times_s.push_back(static_cast<double>(tick - lap_start[i]) / cfg.tick_hz);
                lap_start[i] = tick;
                rc.laps = p.laps;
                if (rc.laps >= cfg.laps) {
                    rc.finished = true;
                    finish_tick[i] = tick;
                    ++finished;
                }
            }
        }
        if (cfg.after_tick) cfg.after_tick(world);
    }
    r.ticks = tick;
    result.ticks = tick;
    result.state_hash = world.stateHash();
    ReplayExpect e;
    e.state_hash = result.state_hash;
    for (std::size_t i = 0; i < ids.size(); ++i) {
        RaceCarResult& rc = result.cars[i];
        rc.car = static_cast<int>(i);
        rc.stuck_s = drivers[i].stuckSeconds();
        rc.replans = drivers[i].replans();
        rc.total_s = static_cast<double>(rc.finished ? finish_tick[i] : tick) / cfg.tick_hz;
        if (!rc.lap_times_s.empty()) rc.best_lap_s = *std::min_element(rc.lap_times_s.begin(), rc.lap_times_s.end());
        if (!rc.finished) {
            const VehicleState& s = world.state(ids[i]);
            char buf[200];
            std::snprintf(buf, sizeof buf, "%d of %d laps after %.0f s, at (%.0f, %.0f) heading for checkpoint %d (/checkpoints/%d)%s",
                          rc.laps, cfg.laps, rc.total_s, s.position.x, s.position.y,
                          world.progress(ids[i]).next_checkpoint + 1, world.progress(ids[i]).next_checkpoint,
                          drivers[i].mode() == DriverMode::Reversing || s.speed_mps < 0.5 ? ", stuck" : ", still going when the time ran out");
            rc.why_not = buf;
        }
        r.cars[i].inputs = world.recordedInputs(ids[i]);
        ReplayCarExpect ce;
        ce.laps = world.progress(ids[i]).laps;
        e.cars.push_back(ce);
    }
    r.expect = e;
    // The order: finishers by their finish, then the rest by laps, then checkpoints.
    result.order.resize(ids.size());
    for (std::size_t i = 0; i < ids.size(); ++i) result.order[i] = static_cast<int>(i);
    std::vector<int> checkpoints(ids.size());
    for (std::size_t i = 0; i < ids.size(); ++i) {
        const RaceProgress& p = world.progress(ids[i]);
        checkpoints[i] = p.laps * static_cast<int>(level->checkpoints.size()) + p.next_checkpoint;
    }
    std::stable_sort(result.order.begin(), result.order.end(), [&](int a, int b) {
        const RaceCarResult &x = result.cars[static_cast<std::size_t>(a)], &y = result.cars[static_cast<std::size_t>(b)];
        if (x.finished != y.finished) return x.finished;
        if (x.finished) return finish_tick[static_cast<std::size_t>(a)] < finish_tick[static_cast<std::size_t>(b)];
        return checkpoints[static_cast<std::size_t>(a)] > checkpoints[static_cast<std::size_t>(b)];
    });
    for (std::size_t k = 0; k < result.order.size(); ++k)
        result.cars[static_cast<std::size_t>(result.order[k])].position = static_cast<int>(k) + 1;
    return result;
}

std::string raceTable(const RaceResult& res) {
    std::string out = "pos  car  laps  best lap   total     gap       walls  cars  stuck\n";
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
        std::snprintf(buf, sizeof buf, "%-4d %-4d %-5d %-10s %-9s %-9s %-6d %-5d %.1f s%s%s\n", c.position, c.car,
                      c.laps, best, total, gap, c.wall_contacts, c.car_contacts, c.stuck_s, c.finished ? "" : "  ",
                      c.finished ? "" : c.why_not.c_str());
        out += buf;
    }
    return out;
}

}  // namespace traction
