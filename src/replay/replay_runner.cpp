#include "traction/replay_runner.hpp"

#include "replay_events.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <memory>

#include "traction/physics/constants.hpp"
#include "traction/physics/turning.hpp"
#include "traction/surface.hpp"
#include "traction/vehicle_io.hpp"
#include "json/json_reader.hpp"

#include <nlohmann/json.hpp>

namespace traction {

using physics::mpsToKmh;
using physics::radToDeg;

bool RunSummary::passed() const {
    for (const auto& e : expects)
        if (!e.passed) return false;
    return true;
}

// ---- telemetry -------------------------------------------------------------

TelemetryWriter::TelemetryWriter(std::ostream& out) : out_(out) { line_.reserve(512); }

void TelemetryWriter::header() {
    out_ << "tick,car,x,y,heading_deg,speed_kmh,rpm,gear,throttle,brake,steer,handbrake";
    for (const char* t : {"fl_", "fr_", "rl_", "rr_"})
        for (const char* c : {"surface", "load_n", "slip_deg", "saturated", "force_long_n",
                              "force_lat_n", "budget_n", "spin_rad_s"})
            out_ << ',' << t << c;
    // Added after the first columns, so a reader by position keeps working.
    out_ << ",yaw_rate_deg_s,vx_mps,vy_mps,beta_deg,ax_mps2,ay_mps2";
    for (const char* t : {"fl_", "fr_", "rl_", "rr_"}) out_ << ',' << t << "slip_ratio";
    for (const char* t : {"fl_", "fr_", "rl_", "rr_"}) out_ << ',' << t << "slip_speed_mps";
    // Issue 34: the road-wheel angles, the torques on each wheel, the
    // aligning moments.
    for (const char* c : {"steer_deg", "drive_nm", "brake_nm", "aligning_nm"})
        for (const char* t : {"fl_", "fr_", "rl_", "rr_"}) out_ << ',' << t << c;
    out_ << ",steering_wheel_deg";
    out_ << '\n';
}

namespace {

// Appends a number with `decimals` fixed decimals. std::to_chars, not
// snprintf: no locale, and several times faster (telemetry is a row per tick).
void appendFixed(std::string& out, double v, int decimals) {
    char buf[48];
    const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
    out.push_back(',');
    out.append(buf, r.ptr);
}

void appendInt(std::string& out, long long v) {
    char buf[24];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    out.push_back(',');
    out.append(buf, r.ptr);
}

}  // namespace

void TelemetryWriter::row(std::uint64_t tick, int car, const VehicleState& s, const DriverInput& in) {
    line_.clear();
    {
        char buf[24];
        const auto r = std::to_chars(buf, buf + sizeof buf, tick);
        line_.append(buf, r.ptr);
    }
    appendInt(line_, car);
    appendFixed(line_, s.position.x, 4);
    appendFixed(line_, s.position.y, 4);
    appendFixed(line_, radToDeg(s.heading_rad), 3);
    appendFixed(line_, mpsToKmh(s.speed_mps), 3);
    appendFixed(line_, s.engine_rpm, 1);
    appendInt(line_, s.gear);
    appendFixed(line_, in.throttle, 3);
    appendFixed(line_, in.brake, 3);
    appendFixed(line_, in.steer, 3);
    appendFixed(line_, in.handbrake, 3);
    for (const TyreState& t : s.tyres) {
        line_.push_back(',');
        if (t.surface) line_ += t.surface->name;
        appendFixed(line_, t.load_n, 1);
        appendFixed(line_, radToDeg(t.slip_angle_rad), 3);
        appendInt(line_, t.saturated ? 1 : 0);
        appendFixed(line_, t.force_n.x, 1);
        appendFixed(line_, t.force_n.y, 1);
        appendFixed(line_, t.budget_n, 1);
        appendFixed(line_, t.spin_rad_s, 3);
    }
    // The dynamics a student plots: yaw rate, the velocity and (filtered)
    // acceleration in the car's frame (x forward, y left), body slip β.
    appendFixed(line_, radToDeg(s.yaw_rate), 3);
    appendFixed(line_, s.local_velocity.x, 4);
    appendFixed(line_, s.local_velocity.y, 4);
    appendFixed(line_, s.speed_mps < 1.0 ? 0.0 : radToDeg(std::atan2(s.local_velocity.y, s.local_velocity.x)), 3);
    appendFixed(line_, s.local_accel.x, 3);
    appendFixed(line_, s.local_accel.y, 3);
    for (const TyreState& t : s.tyres) appendFixed(line_, t.slip_ratio, 4);
    for (const TyreState& t : s.tyres) appendFixed(line_, t.slip_speed_mps, 3);
    for (const TyreState& t : s.tyres) appendFixed(line_, radToDeg(t.steer_rad), 3);
    for (const TyreState& t : s.tyres) appendFixed(line_, t.drive_torque_nm, 1);
    for (const TyreState& t : s.tyres) appendFixed(line_, t.brake_torque_nm, 1);
    for (const TyreState& t : s.tyres) appendFixed(line_, t.aligning_moment_nm, 2);
    appendFixed(line_, radToDeg(s.steering_wheel_rad), 2);
    line_.push_back('\n');
    out_.write(line_.data(), static_cast<std::streamsize>(line_.size()));
}

// ---- the run -----------------------------------------------------------------

namespace {

double wrapDegrees(double deg) {
    double w = std::remainder(deg, 360.0);  // [−180, 180]
    if (w <= -180.0) w += 360.0;
    return w == 0.0 ? 0.0 : w;  // no "-0"
}

void check(RunSummary& s, const std::string& name, bool ok, const std::string& detail) {
    s.expects.push_back({name, ok, detail});
}

std::string fmt(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3f", v);
    return buf;
}

void checkRange(RunSummary& s, const std::string& name, const std::optional<ExpectRange>& r, double v) {
    if (!r) return;
    check(s, name, v >= r->lo && v <= r->hi,
          "expected within [" + fmt(r->lo) + ", " + fmt(r->hi) + "], got " + fmt(v));
}

void checkExpectations(RunSummary& s, const ReplayDef& r) {
    if (!r.expect) return;
    const ReplayExpect& e = *r.expect;
    if (e.state_hash)
        check(s, "state_hash", *e.state_hash == s.state_hash,
              "expected " + hashToHex(*e.state_hash) + ", got " + hashToHex(s.state_hash));
    for (std::size_t i = 0; i < e.cars.size(); ++i) {
        const ReplayCarExpect& x = e.cars[i];
        const CarSummary& c = s.cars[i];
        const std::string at = "cars/" + std::to_string(i) + "/";
        const int laps = static_cast<int>(c.lap_times_s.size());
        if (x.laps)
            check(s, at + "laps", laps == *x.laps,
                  "expected " + std::to_string(*x.laps) + ", got " + std::to_string(laps));
        if (x.min_laps)
            check(s, at + "min_laps", laps >= *x.min_laps,
                  "expected at least " + std::to_string(*x.min_laps) + ", got " + std::to_string(laps));
        if (x.lap_time_s)
            for (std::size_t l = 0; l < c.lap_times_s.size(); ++l)
                checkRange(s, at + "lap_time_s/" + std::to_string(l), x.lap_time_s, c.lap_times_s[l]);
        if (x.min_checkpoints)
            check(s, at + "min_checkpoints", c.checkpoints >= *x.min_checkpoints,
                  "expected at least " + std::to_string(*x.min_checkpoints) + ", got " +
                      std::to_string(c.checkpoints));
        checkRange(s, at + "max_speed_kmh", x.max_speed_kmh, c.max_speed_kmh);
        checkRange(s, at + "final_speed_kmh", x.final_speed_kmh, c.final_speed_kmh);
        checkRange(s, at + "distance_m", x.distance_m, c.distance_m);
        checkRange(s, at + "max_body_slip_deg", x.max_body_slip_deg, c.max_body_slip_deg);
        if (x.final_surface)
            check(s, at + "final_surface", c.final_surface == *x.final_surface,
                  "expected " + *x.final_surface + ", got " + c.final_surface);
        if (x.final_near) {
            const double d = (c.final_position - x.final_near->first).length();
            check(s, at + "final_near", d <= x.final_near->second,
                  "expected within " + fmt(x.final_near->second) + " m of (" +
                      fmt(x.final_near->first.x) + ", " + fmt(x.final_near->first.y) + "), got " +
                      fmt(d) + " m away");
        }
    }
}

}  // namespace

Pose startPose(const ReplayStart& start) {
    return {start.position, start.heading_rad ? *start.heading_rad : physics::degToRad(start.heading_deg)};
}

ReplayPlayback::ReplayPlayback(const ReplayDef& replay, WorldConfig config)
    : replay_(std::make_shared<const ReplayDef>(replay)),
      config_(replayWorldConfig(replay, config)),
      ticks_(replay.ticks) {
    for (const ReplayCar& car : replay_->cars) players_.emplace_back(car.inputs);
    start();
}

void ReplayPlayback::start() {
    const ReplayDef& r = *replay_;
    world_ = std::make_unique<World>(r.level_def, config_);
    const std::vector<bool> joins = detail::joiningCars(r);
    ids_.assign(r.cars.size(), 0);
    for (std::size_t i = 0; i < r.cars.size(); ++i) {
        const ReplayCar& car = r.cars[i];
        if (!joins[i])
            ids_[i] = world_->addVehicle(car.def, car.start ? startPose(*car.start) : world_->spawnPose(car.spawn));
        players_[i].seek(0);
    }
    next_event_ = 0;
    tick_ = 0;
}

void ReplayPlayback::step() {
    // A keyframe at the start of the tick, before its events (only where
    // saving is neutral: elsewhere taking one would change the run).
    if (keyframe_every_ > 0 && tick_ % keyframe_every_ == 0 && world_->config().neutral_saves &&
        (keyframes_.empty() || keyframes_.back().tick < tick_))
        keyframes_.push_back(mark());
    const std::vector<ReplayEvent>& events = replay_->events;
    while (next_event_ < events.size() && events[next_event_].command.tick <= tick_)
        detail::applyReplayEvent(*world_, *replay_, ids_, events[next_event_++]);
    for (std::size_t i = 0; i < ids_.size(); ++i) {
        const DriverInput& in = players_[i].inputAt(tick_);  // every tape walks every tick
        if (ids_[i] != 0) world_->setInput(ids_[i], in);
    }
    world_->step();
    ++tick_;
}

ReplayPlayback::Mark ReplayPlayback::mark() {
    Mark m;
    m.tick = tick_;
    m.world = world_->saveState();
    m.players.reserve(players_.size());
    for (const TapePlayer& p : players_) m.players.push_back(p.place());
    m.next_event = next_event_;
    m.ids = ids_;
    return m;
}

void ReplayPlayback::rewind(const Mark& m) {
    world_->restoreState(m.world);
    for (std::size_t i = 0; i < players_.size() && i < m.players.size(); ++i) players_[i].restore(m.players[i]);
    next_event_ = m.next_event;
    ids_ = m.ids;
    tick_ = m.tick;
}

void ReplayPlayback::resumeFromBytes(const std::uint8_t* data, std::size_t size) {
    // First in a World of their own: the bytes must be of this run, and a
    // refusal leaves this playback as it was. The level and the settings
    // restoreStateBytes checks; the cars here: the replay's at the bytes'
    // tick, with the ids and the definitions the run gave them.
    const ReplayDef& r = *replay_;
    World probe(r.level_def, config_);
    probe.restoreStateBytes(data, size);
    const std::uint64_t t = probe.tick();
    if (t > ticks_)
        throw std::invalid_argument("saved at tick " + std::to_string(t) + ", past the replay's " +
                                    std::to_string(ticks_) + " ticks");
    // The ids as the run gave them: the cars that start the replay first,
    // then each added by an event, in order (a World's ids only grow).
    const std::vector<bool> joins = detail::joiningCars(r);
    std::vector<VehicleId> ids(r.cars.size(), 0);
    VehicleId next = 1;
    for (std::size_t i = 0; i < r.cars.size(); ++i)
        if (!joins[i]) ids[i] = next++;
    std::size_t next_event = 0;
    for (; next_event < r.events.size() && r.events[next_event].command.tick < t; ++next_event) {
        const ReplayEvent& e = r.events[next_event];
        if (e.command.kind == WorldCommand::Kind::AddVehicle) ids[static_cast<std::size_t>(e.car)] = next++;
        if (e.command.kind == WorldCommand::Kind::RemoveVehicle) ids[static_cast<std::size_t>(e.car)] = 0;
    }
    std::vector<std::size_t> racing;  // replay cars in the race at tick t, by id (the World's order)
    for (std::size_t i = 0; i < ids.size(); ++i)
        if (ids[i] != 0) racing.push_back(i);
    const std::vector<VehicleId> held = probe.vehicles();
    const std::string another = "the bytes are of another run than " + r.file + ": ";
    if (held.size() != racing.size())
        throw std::invalid_argument(another + "they hold " + std::to_string(held.size()) + " car" +
                                    (held.size() == 1 ? "" : "s") + " at tick " + std::to_string(t) + ", the replay has " +
                                    std::to_string(racing.size()) + " then");
    for (std::size_t k = 0; k < racing.size(); ++k) {
        const std::size_t i = racing[k];
        const std::string car = "car " + std::to_string(i + 1) + " (/cars/" + std::to_string(i) + ")";
        if (held[k] != ids[i])
            throw std::invalid_argument(another + car + " has id " + std::to_string(ids[i]) + " in the replay, " +
                                        std::to_string(held[k]) + " in the bytes");
        const VehicleDef& def = probe.definition(held[k]);
        if (&def != r.cars[i].def.get() && saveVehicle(def) != saveVehicle(*r.cars[i].def))
            throw std::invalid_argument(another + car + " is " + jsonio::quote(r.cars[i].def->name) +
                                        " in the replay, " + jsonio::quote(def.name) + " in the bytes (another definition)");
    }
    world_->restoreStateBytes(data, size);
    ids_ = std::move(ids);
    next_event_ = next_event;
    for (TapePlayer& p : players_) p.seek(t);
    tick_ = t;
    keyframes_.clear();  // of the run before: not this one's
}

void ReplayPlayback::seek(std::uint64_t tick) {
    if (tick > ticks_)
        throw std::out_of_range("ReplayPlayback::seek: tick " + std::to_string(tick) + " is past the replay's " +
                                std::to_string(ticks_) + " ticks");
    if (tick == tick_) return;
    const Mark* from = nullptr;  // the latest keyframe at or before `tick`
    for (const Mark& k : keyframes_)
        if (k.tick <= tick) from = &k;
    if (from && (from->tick > tick_ || tick < tick_)) rewind(*from);
    else if (tick < tick_) start();  // no keyframe to go back to: from the start again
    while (tick_ < tick) step();
}

RunSummary runReplay(const ReplayDef& r, TelemetryWriter* telemetry, WorldConfig config) {
    ReplayPlayback playback(r, config);
    World& world = playback.world();
    const std::vector<VehicleId>& ids = playback.vehicles();
    const std::size_t n = r.cars.size();
    RunSummary s;
    s.replay = r.file;
    s.tick_hz = r.tick_hz;
    s.cars.resize(n);
    std::vector<Vec2> last(n);
    std::vector<std::uint64_t> lap_start(n, 0);
    // A car that joins (an add_car event) counts from then; one that leaves
    // (remove_car) ends its summary where it left: only those cars' states
    // are kept, tick by tick, for the end.
    std::vector<VehicleState> left_state(n);
    std::vector<bool> seen(n, false), leaves(n, false);
    for (const ReplayEvent& e : r.events)
        if (e.command.kind == WorldCommand::Kind::RemoveVehicle) leaves[static_cast<std::size_t>(e.car)] = true;
    for (std::size_t i = 0; i < n; ++i) {
        s.cars[i].vehicle = r.cars[i].vehicle;
        if (ids[i] != 0) {
            last[i] = world.state(ids[i]).position;
            seen[i] = true;
            if (leaves[i]) left_state[i] = world.state(ids[i]);
        }
    }
    if (telemetry) telemetry->header();
    while (!playback.done()) {
        const std::uint64_t t = playback.tick();
        playback.step();
        for (std::size_t i = 0; i < n; ++i)
            if (ids[i] != 0 && !seen[i]) {  // joined in this tick: from where it was put
                seen[i] = true;
                last[i] = world.previousPose(ids[i]).position;
                lap_start[i] = t;
            }
        for (const WorldEvent& e : world.events()) {
            if (e.kind == WorldEvent::Kind::PropHeld) {
                s.held_props.emplace_back(e.prop, e.tick);
                continue;
            }
            for (std::size_t i = 0; i < n; ++i) {
                if (ids[i] != e.vehicle) continue;
                if (e.kind == WorldEvent::Kind::Held) {
                    s.cars[i].held_tick = e.tick;
                    continue;
                }
                ++s.cars[i].checkpoints;
                if (e.kind == WorldEvent::Kind::Lap) {
                    s.cars[i].lap_times_s.push_back(static_cast<double>(e.tick - lap_start[i]) / r.tick_hz);
                    lap_start[i] = e.tick;
                }
            }
        }
        for (std::size_t i = 0; i < n; ++i) {
            if (ids[i] == 0) continue;
            const VehicleState& st = world.state(ids[i]);
            if (leaves[i]) left_state[i] = st;
            CarSummary& c = s.cars[i];
            c.distance_m += (st.position - last[i]).length();
            last[i] = st.position;
            c.max_speed_kmh = std::max(c.max_speed_kmh, mpsToKmh(st.speed_mps));
            if (st.speed_mps > 3.0)
                c.max_body_slip_deg = std::max(
                    c.max_body_slip_deg,
                    std::fabs(radToDeg(physics::bodySideSlip(st.local_velocity.x, st.local_velocity.y))));
            if (telemetry) telemetry->row(t, static_cast<int>(i), st, world.input(ids[i]));
        }
    }
    s.ticks = r.ticks;
    s.time_s = static_cast<double>(r.ticks) / r.tick_hz;
    s.state_hash = world.stateHash();
    for (std::size_t i = 0; i < n; ++i) {
        const VehicleState& st = ids[i] != 0 ? world.state(ids[i]) : left_state[i];
        CarSummary& c = s.cars[i];
        c.final_position = st.position;
        // Wrapped to (−180, 180]: after two laps the body's angle is 720° on.
        c.final_heading_deg = wrapDegrees(radToDeg(st.heading_rad));
        c.final_speed_kmh = mpsToKmh(st.speed_mps);
        c.final_surface = world.ground().sample(st.position).surface->name;
    }
    checkExpectations(s, r);
    for (std::size_t i = 0; i < n; ++i)
        if (const auto& t = s.cars[i].held_tick)
            check(s, "cars/" + std::to_string(i) + "/finite", false,
                  "car " + std::to_string(i + 1) + " (" + s.cars[i].vehicle + ") went non-finite at tick " +
                      std::to_string(*t) + "; the world held it there");
    for (const auto& [prop, tick] : s.held_props)
        check(s, "props/" + std::to_string(prop) + "/finite", false,
              "prop " + std::to_string(prop) + " went non-finite at tick " + std::to_string(tick) +
                  "; the world held it there");
    return s;
}

std::string summaryJson(const RunSummary& s) {
    using nlohmann::json;
    json cars = json::array();
    for (const CarSummary& c : s.cars)
        cars.push_back({{"vehicle", c.vehicle},
                        {"final",
                         {{"x", c.final_position.x},
                          {"y", c.final_position.y},
                          {"heading_deg", c.final_heading_deg},
                          {"speed_kmh", c.final_speed_kmh}}},
                        {"max_speed_kmh", c.max_speed_kmh},
                        {"distance_m", c.distance_m},
                        {"max_body_slip_deg", c.max_body_slip_deg},
                        {"checkpoints", c.checkpoints},
                        {"laps", c.lap_times_s},
                        {"final_surface", c.final_surface}});
    json j = {{"replay", s.replay},   {"ticks", s.ticks},
              {"tick_hz", s.tick_hz}, {"time_s", s.time_s},
              {"state_hash", hashToHex(s.state_hash)}, {"cars", cars}};
    if (!s.expects.empty()) {
        json e = json::array();
        for (const ExpectResult& x : s.expects)
            e.push_back({{"name", x.name}, {"passed", x.passed}, {"detail", x.detail}});
        j["expect"] = {{"passed", s.passed()}, {"results", e}};
    }
    return j.dump(2) + "\n";
}

std::string summaryText(const RunSummary& s) {
    char buf[256];
    std::string out;
    std::snprintf(buf, sizeof buf, "%s: %llu ticks at %g Hz (%.1f s), state hash %s\n",
                  s.replay.c_str(), static_cast<unsigned long long>(s.ticks), s.tick_hz, s.time_s,
                  hashToHex(s.state_hash).c_str());
    out += buf;
    for (std::size_t i = 0; i < s.cars.size(); ++i) {
        const CarSummary& c = s.cars[i];
        std::snprintf(buf, sizeof buf,
                      "  car %zu %s: ends at (%.1f, %.1f) heading %.0f° at %.1f km/h on %s; "
                      "max %.1f km/h, %.0f m, %d checkpoints, %zu laps",
                      i + 1, c.vehicle.c_str(), c.final_position.x, c.final_position.y,
                      c.final_heading_deg, c.final_speed_kmh, c.final_surface.c_str(),
                      c.max_speed_kmh, c.distance_m, c.checkpoints, c.lap_times_s.size());
        out += buf;
        for (double t : c.lap_times_s) {
            std::snprintf(buf, sizeof buf, " %.2fs", t);
            out += buf;
        }
        out += '\n';
    }
    for (const ExpectResult& e : s.expects) {
        out += e.passed ? "  ok   " : "  FAIL ";
        out += e.name + ": " + e.detail + "\n";
    }
    return out;
}

}  // namespace traction
