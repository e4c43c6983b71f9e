#include "traction/replay.hpp"

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "json/json_reader.hpp"
#include "replay_events.hpp"
#include "traction/data_paths.hpp"
#include "traction/level_io.hpp"
#include "traction/vehicle_io.hpp"
#include "traction/world.hpp"

namespace fs = std::filesystem;

namespace traction {

using jsonio::JsonObject;
using jsonio::Range;
using nlohmann::json;

namespace {

constexpr const char* kFormat = "traction-replay";

ExpectRange readRange(JsonObject& o, const std::string& key) {
    const json& v = o.raw(key);
    const std::string at = o.pointerOf(key);
    if (!v.is_array() || v.size() != 2)
        throw LoadError(o.file(), at, "expected a range [low, high]");
    ExpectRange r{jsonio::checkedNumber(v[0], Range::any(), o.file(), at + "/0"),
                  jsonio::checkedNumber(v[1], Range::any(), o.file(), at + "/1")};
    if (r.lo > r.hi)
        throw LoadError(o.file(), at, "low end " + jsonio::formatNumber(r.lo) +
                                          " is above high end " + jsonio::formatNumber(r.hi));
    return r;
}

ReplayCarExpect readCarExpect(JsonObject o, const LevelDef& level) {
    ReplayCarExpect e;
    auto count = [&o](const char* key, std::optional<int>& out) {
        if (!o.has(key)) return;
        int n = 0;
        o.integer(key, n, 0, 100000000);
        out = n;
    };
    count("laps", e.laps);
    count("min_laps", e.min_laps);
    count("min_checkpoints", e.min_checkpoints);
    if (o.has("lap_time_s")) e.lap_time_s = readRange(o, "lap_time_s");
    if (o.has("max_speed_kmh")) e.max_speed_kmh = readRange(o, "max_speed_kmh");
    if (o.has("final_speed_kmh")) e.final_speed_kmh = readRange(o, "final_speed_kmh");
    if (o.has("distance_m")) e.distance_m = readRange(o, "distance_m");
    if (o.has("max_body_slip_deg")) e.max_body_slip_deg = readRange(o, "max_body_slip_deg");
    if (o.has("final_surface")) {
        std::string s;
        o.string("final_surface", s);
        if (level.findSurface(s) < 0)
            o.fail("final_surface", "unknown surface " + jsonio::quote(s) + " (not in the level)");
        e.final_surface = s;
    }
    if (o.has("final_near")) {
        JsonObject near = o.object("final_near");
        const jsonio::XY c = jsonio::checkedXY(near.raw("center"), o.file(), near.pointerOf("center"));
        const double r = near.requireNumber("radius", Range::positive());
        near.finish();
        e.final_near = std::make_pair(Vec2{c.x, c.y}, r);
    }
    o.finish();
    return e;
}

TapeEntry readInput(JsonObject o, std::uint64_t ticks, bool manual) {
    TapeEntry e;
    // Read as a double (exact below 2^53, far past any replay) so that a
    // huge or negative tick is reported as written, not wrapped.
    const double tick = o.requireNumber("tick", Range::nonNegative());
    if (std::floor(tick) != tick) o.fail("tick", "expected a whole tick, got " + jsonio::formatNumber(tick));
    if (tick >= static_cast<double>(ticks))
        o.fail("tick", "tick " + jsonio::formatNumber(tick) + " is past the replay's end (ticks " +
                           std::to_string(ticks) + ")");
    e.tick = static_cast<std::uint64_t>(tick);
    auto control = [&o](const char* key, std::optional<double>& out, double lo) {
        if (!o.has(key)) return;
        double v = 0.0;
        o.number(key, v, Range::closed(lo, 1.0));
        out = v;
    };
    control("throttle", e.throttle, 0.0);
    control("brake", e.brake, 0.0);
    control("steer", e.steer, -1.0);
    control("handbrake", e.handbrake, 0.0);
    if (o.has("reverse")) {
        bool b = false;
        o.boolean("reverse", b);
        e.reverse = b;
    }
    if (o.has("shift")) {
        if (!manual) o.fail("shift", "a shift request needs a manual gearbox (this vehicle is automatic)");
        int s = 0;
        o.integer("shift", s, -1, 1);
        if (s == 0) o.fail("shift", "must be 1 (up) or -1 (down), got 0");
        e.shift = s;
    }
    o.finish();
    return e;
}

// Keys of format version 2: in a version 1 file they are refused by name.
void needsVersion2(JsonObject& o, const std::string& key, int version) {
    if (version < 2 && o.has(key)) o.fail(key, "needs \"version\": 2 (this file says version " + std::to_string(version) + ")");
}

ReplayCar readCar(JsonObject o, const ReplayDef& r, const std::string& base_dir, int version) {
    ReplayCar c;
    c.vehicle = o.requireString("vehicle");
    needsVersion2(o, "definition", version);
    if (o.has("definition")) {
        const json& d = o.raw("definition");
        if (!d.is_object()) o.fail("definition", "expected a vehicle definition (an object)");
        try {
            c.def = std::make_shared<const VehicleDef>(loadVehicleText(d.dump(), o.file() + " " + o.pointerOf("definition"), base_dir));
        } catch (const LoadError& e) {
            o.fail("definition", e.what());
        }
        c.inline_definition = true;
    } else {
        try {
            c.def = std::make_shared<const VehicleDef>(loadVehicle(c.vehicle, base_dir));
        } catch (const LoadError& e) {
            o.fail("vehicle", "cannot load vehicle " + jsonio::quote(c.vehicle) + ": " + e.what());
        }
    }
    const int spawns = static_cast<int>(r.level_def->spawns.size());
    o.integer("spawn", c.spawn, -1000000, 1000000);
    if (c.spawn < 0 || c.spawn >= spawns)
        o.fail("spawn", "spawn " + std::to_string(c.spawn) + " is out of range: the level has " +
                            std::to_string(spawns) + " spawns (0.." + std::to_string(spawns - 1) + ")");
    if (o.has("start")) {
        JsonObject st = o.object("start");
        const jsonio::XY p = jsonio::checkedXY(st.raw("position"), o.file(), st.pointerOf("position"));
        if (std::fabs(p.x) > limits::kWorldExtent || std::fabs(p.y) > limits::kWorldExtent)
            st.fail("position", "must lie within ±" + jsonio::formatNumber(limits::kWorldExtent) + " m");
        ReplayStart start;
        start.position = {p.x, p.y};
        start.heading_deg = st.requireNumber("heading_deg", Range::closed(-3600.0, 3600.0));
        needsVersion2(st, "heading_rad", version);
        if (st.has("heading_rad")) start.heading_rad = st.requireNumber("heading_rad", Range::closed(-1e4, 1e4));
        st.finish();
        c.start = start;
    }
    if (o.has("inputs")) {
        const json& inputs = o.array("inputs");
        const std::string at = o.pointerOf("inputs");
        const bool manual = !c.def->transmission.automatic;
        for (std::size_t i = 0; i < inputs.size(); ++i) {
            const std::string p = at + "/" + std::to_string(i);
            TapeEntry e = readInput(JsonObject(inputs[i], o.file(), p), r.ticks, manual);
            if (!c.inputs.empty() && e.tick <= c.inputs.back().tick)
                throw LoadError(o.file(), p + "/tick",
                                "ticks must strictly increase: " + std::to_string(e.tick) +
                                    " follows " + std::to_string(c.inputs.back().tick));
            c.inputs.push_back(e);
        }
    }
    o.finish();
    return c;
}

std::uint64_t parseHash(JsonObject& o, const std::string& key) {
    std::string s;
    o.string(key, s);
    const bool ok = s.size() == 16 && s.find_first_not_of("0123456789abcdef") == std::string::npos;
    if (!ok) o.fail(key, "expected 16 lower-case hex digits, got " + jsonio::quote(s));
    return std::stoull(s, nullptr, 16);
}


// A car put where it does not fit is refused by name (the World pushes it out
// of what it overlaps in the first steps, and out through a wall): what it
// overlaps as the level and the replay number it, cars from 1. Empty when
// nothing is in the way.
std::string carFitError(const ReplayDef& r, const std::vector<VehicleId>& ids, std::size_t i,
                        const std::vector<BodyRef>& in_the_way) {
    if (in_the_way.empty()) return {};
    const BodyRef& b = in_the_way.front();
    const LevelDef& level = *r.level_def;
    std::string what;
    switch (b.kind) {
        case BodyKind::Vehicle:
            for (std::size_t k = 0; k < ids.size(); ++k)
                if (ids[k] == b.id) what = "car " + std::to_string(k + 1) + " (/cars/" + std::to_string(k) + ")";
            break;
        case BodyKind::Wall:
            what = b.id < level.walls.size() ? "the level's wall /walls/" + std::to_string(b.id)
                                             : "wall " + std::to_string(b.id - level.walls.size() + 1) + " added by an event";
            break;
        case BodyKind::Obstacle:
            what = b.id < level.obstacles.size() ? "the level's obstacle /obstacles/" + std::to_string(b.id)
                                                 : "obstacle " + std::to_string(b.id - level.obstacles.size() + 1) + " added by an event";
            break;
        case BodyKind::Prop: {
            std::uint32_t prop = 0;
            for (std::size_t k = 0; k < level.obstacles.size(); ++k)
                if (level.obstacles[k].mass_kg > 0.0 && prop++ == b.id) what = "the level's prop /obstacles/" + std::to_string(k);
            break;
        }
    }
    const ReplayCar& car = r.cars[i];
    const std::string where = car.start ? "its start (" + jsonio::formatNumber(car.start->position.x) + ", " +
                                              jsonio::formatNumber(car.start->position.y) + ")"
                                        : "spawn " + std::to_string(car.spawn);
    return "car " + std::to_string(i + 1) + " (" + car.def->name + ", " + jsonio::formatNumber(car.def->body.length_m) +
           " x " + jsonio::formatNumber(car.def->body.width_m) + " m) does not fit at " + where + ": it overlaps " + what +
           (in_the_way.size() > 1 ? " and " + std::to_string(in_the_way.size() - 1) + " more" : "") +
           "; each car must start clear of the walls, the obstacles and the other cars";
}

}  // namespace

std::string hashToHex(std::uint64_t hash) {
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016" PRIx64, hash);
    return buf;
}

int replayFormatVersion(const ReplayDef& r) {
    bool v2 = !r.events.empty() || r.neutral_saves || r.velocity_iterations || r.position_iterations;
    for (const ReplayCar& c : r.cars) v2 = v2 || c.inline_definition || (c.start && c.start->heading_rad);
    return v2 ? 2 : 1;
}

WorldConfig replayWorldConfig(const ReplayDef& r, WorldConfig base) {
    base.tick_hz = r.tick_hz;
    // (A replay made with neutral saves is played with them; a caller may
    // ask for them on any replay: traction run --neutral.)
    if (r.neutral_saves && *r.neutral_saves) base.neutral_saves = true;
    if (r.velocity_iterations) base.velocity_iterations = *r.velocity_iterations;
    if (r.position_iterations) base.position_iterations = *r.position_iterations;
    return base;
}

std::vector<std::vector<DriverInput>> inputsByTick(const ReplayDef& r) {
    std::vector<std::vector<DriverInput>> inputs(r.ticks);
    for (const ReplayCar& c : r.cars) {
        TapePlayer player(c.inputs);
        for (std::uint64_t t = 0; t < r.ticks; ++t) inputs[t].push_back(player.inputAt(t));
    }
    return inputs;
}

namespace {
ReplayDef readReplay(const std::string& text, const std::string& file_label, const std::string& base_dir,
                     const ReplayLimits& limits) {
    const json doc = jsonio::parse(text, file_label);
    JsonObject o(doc, file_label, "");
    const int version = jsonio::requireFormat(o, kFormat, kReplayFormatVersion);
    ReplayDef r;
    r.file = file_label;
    std::string name;
    o.string("name", name);  // optional label, kept for people
    r.level = o.requireString("level");
    try {
        r.level_def = std::make_shared<const LevelDef>(
            isPathReference(r.level) ? loadLevelFile(resolveRelative(base_dir, r.level)) : loadLevel(r.level));
    } catch (const LoadError& e) {
        o.fail("level", "cannot load level " + jsonio::quote(r.level) + ": " + e.what());
    }
    o.number("tick_hz", r.tick_hz, Range::closed(kMinTickHz, kMaxTickHz));
    {
        // Read as a double: a huge count is reported as written, not wrapped.
        const double n = o.requireNumber("ticks", Range::positive());
        if (std::floor(n) != n) o.fail("ticks", "expected a whole number of ticks, got " + jsonio::formatNumber(n));
        if (n < 1.0) o.fail("ticks", "needs at least 1 tick, got " + jsonio::formatNumber(n));
        // Simulated time costs CPU time: an hour by default, a typo past it.
        const double max_ticks = std::floor(limits.max_seconds * r.tick_hz);
        if (n > max_ticks)
            o.fail("ticks", jsonio::formatNumber(n) + " ticks at " + jsonio::formatNumber(r.tick_hz) + " Hz is " +
                                jsonio::formatNumber(n / r.tick_hz) + " s; a replay may run at most " +
                                jsonio::formatNumber(limits.max_seconds) + " s (" + jsonio::formatNumber(max_ticks) +
                                " ticks; traction run --max-seconds raises it)");
        r.ticks = static_cast<std::uint64_t>(n);
    }
    const json& cars = o.array("cars");
    if (cars.empty()) o.fail("cars", "needs at least one car");
    if (cars.size() > limits.max_cars)
        o.fail("cars", "has " + std::to_string(cars.size()) + " cars; a replay may have at most " +
                           std::to_string(limits.max_cars) + " (traction run --max-cars raises it)");
    for (std::size_t i = 0; i < cars.size(); ++i)
        r.cars.push_back(readCar(JsonObject(cars[i], file_label, "/cars/" + std::to_string(i)), r, base_dir, version));
    needsVersion2(o, "world", version);
    if (o.has("world")) {
        JsonObject w = o.object("world");
        if (w.has("neutral_saves")) {
            bool b = false;
            w.boolean("neutral_saves", b);
            r.neutral_saves = b;
        }
        auto iterations = [&w](const char* key, std::optional<int>& out) {
            if (!w.has(key)) return;
            int n = 0;
            w.integer(key, n, 1, kMaxSolverIterations);
            out = n;
        };
        iterations("velocity_iterations", r.velocity_iterations);
        iterations("position_iterations", r.position_iterations);
        w.finish();
    }
    needsVersion2(o, "events", version);
    if (o.has("events")) {
        const json& events = o.array("events");
        for (std::size_t i = 0; i < events.size(); ++i) {
            const std::string at = "/events/" + std::to_string(i);
            ReplayEvent e = detail::readReplayEvent(JsonObject(events[i], file_label, at), r, base_dir);
            if (!r.events.empty() && e.command.tick < r.events.back().command.tick)
                throw LoadError(file_label, at + "/tick",
                                "ticks must not decrease: " + std::to_string(e.command.tick) + " follows " +
                                    std::to_string(r.events.back().command.tick));
            r.events.push_back(std::move(e));
        }
    }
    {
        // The cars as the run puts them down, in a World of the level that
        // is never stepped: each must fit where it starts (Box2D pushes a car
        // out of what it overlaps, and out through a wall: 57 of 256 cars on
        // one spawn ended outside the city). Then what the World would refuse
        // of the events (a car not in the race, a wall too short, a surface
        // the level has not, a pose out of the world), found now with its
        // path rather than mid-run: the events applied in order.
        World scratch(r.level_def, replayWorldConfig(r));
        const std::vector<bool> joins = detail::joiningCars(r);
        std::vector<VehicleId> ids(r.cars.size(), 0);
        for (std::size_t i = 0; i < r.cars.size(); ++i)
            if (!joins[i]) {
                const Pose pose = detail::replayCarPose(scratch, r.cars[i]);
                const std::string misfit = carFitError(r, ids, i, scratch.overlapsAt(*r.cars[i].def, pose));
                if (!misfit.empty())
                    throw LoadError(file_label, "/cars/" + std::to_string(i) + (r.cars[i].start ? "/start" : "/spawn"),
                                    misfit);
                ids[i] = scratch.addVehicle(r.cars[i].def, pose);
            }
        for (std::size_t i = 0; i < r.events.size(); ++i) {
            try {
                // A car that joins: clear of the statics and props where it
                // comes in (the other cars have moved on in the run, not in
                // this World: the run refuses one that meets a car there).
                const ReplayEvent& e = r.events[i];
                if (e.command.kind == WorldCommand::Kind::AddVehicle && e.car >= 0 &&
                    static_cast<std::size_t>(e.car) < r.cars.size()) {
                    const ReplayCar& car = r.cars[static_cast<std::size_t>(e.car)];
                    std::vector<BodyRef> in_the_way = scratch.overlapsAt(*car.def, detail::replayCarPose(scratch, car));
                    in_the_way.erase(std::remove_if(in_the_way.begin(), in_the_way.end(),
                                                    [](const BodyRef& b) { return b.kind == BodyKind::Vehicle; }),
                                     in_the_way.end());
                    const std::string misfit = carFitError(r, ids, static_cast<std::size_t>(e.car), in_the_way);
                    if (!misfit.empty()) throw std::invalid_argument(misfit);
                }
                detail::applyReplayEvent(scratch, r, ids, e, World::Placement::Overlap);
            } catch (const std::exception& e) {
                throw LoadError(file_label, "/events/" + std::to_string(i), e.what());
            }
        }
    }
    if (o.has("expect")) {
        JsonObject e = o.object("expect");
        ReplayExpect ex;
        if (e.has("state_hash")) ex.state_hash = parseHash(e, "state_hash");
        if (e.has("cars")) {
            const json& ec = e.array("cars");
            if (ec.size() > r.cars.size())
                e.fail("cars", "expects " + std::to_string(ec.size()) + " cars, the replay has " +
                                   std::to_string(r.cars.size()));
            for (std::size_t i = 0; i < ec.size(); ++i)
                ex.cars.push_back(readCarExpect(
                    JsonObject(ec[i], file_label, e.pointerOf("cars") + "/" + std::to_string(i)),
                    *r.level_def));
        }
        e.finish();
        r.expect = ex;
    }
    o.finish();
    return r;
}

}  // namespace

ReplayDef loadReplayText(const std::string& text, const std::string& file_label, const std::string& base_dir,
                         const ReplayLimits& limits) {
    return jsonio::guarded(file_label, [&] { return readReplay(text, file_label, base_dir, limits); });
}

ReplayDef loadReplayFile(const std::string& path, const ReplayLimits& limits) {
    return loadReplayText(jsonio::readFile(path), path, fs::path(path).parent_path().string(), limits);
}

ReplayDef loadReplay(const std::string& name_or_path, const ReplayLimits& limits) {
    const std::string bundled = bundledNameFor(name_or_path, "replays");
    return loadReplayFile(bundled.empty() ? name_or_path : bundledPath("replays/" + bundled + ".json", "replay"),
                          limits);
}

std::vector<std::string> bundledReplayNames() { return {"city_lap", "offroad_lap", "snow_lap"}; }

std::string saveReplay(const ReplayDef& r) {
    using ojson = nlohmann::ordered_json;  // keep the keys in the order written
    // Written by hand around nlohmann's dump so that a tape reads one input
    // change per line (a long replay stays readable and diffs well).
    std::string cars_text = "[";
    for (std::size_t ci = 0; ci < r.cars.size(); ++ci) {
        const ReplayCar& c = r.cars[ci];
        cars_text += ci ? ",\n  " : "\n  ";
        cars_text += "{\"vehicle\": " + ojson(c.vehicle).dump() + ", \"spawn\": " + std::to_string(c.spawn);
        if (c.inline_definition) cars_text += ", \"definition\": " + ojson::parse(saveVehicle(*c.def)).dump();
        if (c.start) {
            ojson st = {{"position", {c.start->position.x, c.start->position.y}}, {"heading_deg", c.start->heading_deg}};
            if (c.start->heading_rad) st["heading_rad"] = *c.start->heading_rad;
            cars_text += ", \"start\": " + st.dump();
        }
        cars_text += ", \"inputs\": [";
        for (std::size_t k = 0; k < c.inputs.size(); ++k) {
            const TapeEntry& e = c.inputs[k];
            ojson in = {{"tick", e.tick}};
            if (e.throttle) in["throttle"] = *e.throttle;
            if (e.brake) in["brake"] = *e.brake;
            if (e.steer) in["steer"] = *e.steer;
            if (e.handbrake) in["handbrake"] = *e.handbrake;
            if (e.reverse) in["reverse"] = *e.reverse;
            if (e.shift != 0) in["shift"] = e.shift;
            cars_text += (k ? ",\n    " : "\n    ") + in.dump();
        }
        cars_text += c.inputs.empty() ? "]}" : "\n  ]}";
    }
    cars_text += "\n]";
    ojson j = {{"format", kFormat}, {"version", replayFormatVersion(r)}, {"level", r.level},
              {"tick_hz", r.tick_hz}, {"ticks", r.ticks}};
    if (r.neutral_saves || r.velocity_iterations || r.position_iterations) {
        ojson w = ojson::object();
        if (r.neutral_saves) w["neutral_saves"] = *r.neutral_saves;
        if (r.velocity_iterations) w["velocity_iterations"] = *r.velocity_iterations;
        if (r.position_iterations) w["position_iterations"] = *r.position_iterations;
        j["world"] = w;
    }
    if (r.expect) {
        ojson e = ojson::object();
        if (r.expect->state_hash) e["state_hash"] = hashToHex(*r.expect->state_hash);
        ojson ec = ojson::array();
        for (const ReplayCarExpect& c : r.expect->cars) {
            ojson x = ojson::object();
            auto range = [](const ExpectRange& g) { return ojson::array({g.lo, g.hi}); };
            if (c.laps) x["laps"] = *c.laps;
            if (c.min_laps) x["min_laps"] = *c.min_laps;
            if (c.lap_time_s) x["lap_time_s"] = range(*c.lap_time_s);
            if (c.min_checkpoints) x["min_checkpoints"] = *c.min_checkpoints;
            if (c.max_speed_kmh) x["max_speed_kmh"] = range(*c.max_speed_kmh);
            if (c.final_speed_kmh) x["final_speed_kmh"] = range(*c.final_speed_kmh);
            if (c.distance_m) x["distance_m"] = range(*c.distance_m);
            if (c.max_body_slip_deg) x["max_body_slip_deg"] = range(*c.max_body_slip_deg);
            if (c.final_surface) x["final_surface"] = *c.final_surface;
            if (c.final_near)
                x["final_near"] = {{"center", {c.final_near->first.x, c.final_near->first.y}},
                                   {"radius", c.final_near->second}};
            ec.push_back(x);
        }
        if (!ec.empty()) e["cars"] = ec;
        j["expect"] = e;
    }
    // Splice the cars in last, after "expect", and the events after them,
    // one a line.
    std::string head = j.dump(1);
    head.pop_back();  // the closing brace
    while (!head.empty() && (head.back() == '\n' || head.back() == ' ')) head.pop_back();
    std::string events_text;
    if (!r.events.empty()) {
        events_text = ",\n \"events\": [";
        for (std::size_t i = 0; i < r.events.size(); ++i)
            events_text += (i ? ",\n  " : "\n  ") + detail::replayEventJson(r.events[i]);
        events_text += "\n ]";
    }
    return head + ",\n \"cars\": " + cars_text + events_text + "\n}\n";
}

}  // namespace traction
