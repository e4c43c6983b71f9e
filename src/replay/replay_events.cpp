#include "replay_events.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "traction/physics/constants.hpp"
#include "traction/limits.hpp"
#include "traction/vehicle_io.hpp"

namespace traction::detail {

using jsonio::JsonObject;
using jsonio::Range;
using Kind = WorldCommand::Kind;
using nlohmann::json;
using ojson = nlohmann::ordered_json;

namespace {

// The file's name for each kind, in the enum's order.
const std::vector<std::string>& kindNames() {
    static const std::vector<std::string> names = {"add_car", "remove_car", "impulse",       "force",
                                                   "reset",   "respawn",    "retune",        "set_surface",
                                                   "reset_surface", "wall", "box",           "circle",
                                                   "filter"};
    return names;
}

bool namesCar(Kind k) {
    return k == Kind::AddVehicle || k == Kind::RemoveVehicle || k == Kind::Impulse || k == Kind::Force ||
           k == Kind::Reset || k == Kind::Respawn || k == Kind::Retune || k == Kind::Filter;
}

// A collision filter's "category" (1..65535) and "mask" (0..65535), each
// optional: `f` keeps what it has for one not given.
void readFilter(JsonObject& o, CollisionFilter& f) {
    int c = f.category, m = f.mask;
    o.integer("category", c, 1, 0xFFFF);
    o.integer("mask", m, 0, 0xFFFF);
    f.category = static_cast<std::uint16_t>(c);
    f.mask = static_cast<std::uint16_t>(m);
}

// The same, written when it differs from `usual`.
void writeFilter(ojson& j, const CollisionFilter& f, const CollisionFilter& usual) {
    if (f.category != usual.category) j["category"] = f.category;
    if (f.mask != usual.mask) j["mask"] = f.mask;
}

Vec2 readXY(JsonObject& o, const std::string& key) {
    const jsonio::XY p = jsonio::checkedXY(o.raw(key), o.file(), o.pointerOf(key));
    return {p.x, p.y};
}

ojson xy(Vec2 v) { return ojson::array({v.x, v.y}); }

SurfaceDef readSurfaceValues(JsonObject v, const std::string& name) {
    // Every value written out (not relative to a built-in or the level): the
    // surface as the game set it, whatever the level says.
    SurfaceDef s;
    s.name = name;
    s.adhesion = v.requireNumber("adhesion");
    s.sliding_adhesion = v.requireNumber("sliding_adhesion");
    s.rolling_resistance = v.requireNumber("rolling_resistance");
    s.sink_drag_per_mps = v.requireNumber("sink_drag_per_mps");
    const json& c = v.raw("color");
    if (!c.is_array() || c.size() != 3) v.fail("color", "expected a colour [r, g, b]");
    s.color = {static_cast<std::uint8_t>(jsonio::checkedInteger(c[0], 0, 255, v.file(), v.pointerOf("color") + "/0", "0..255")),
               static_cast<std::uint8_t>(jsonio::checkedInteger(c[1], 0, 255, v.file(), v.pointerOf("color") + "/1", "0..255")),
               static_cast<std::uint8_t>(jsonio::checkedInteger(c[2], 0, 255, v.file(), v.pointerOf("color") + "/2", "0..255"))};
    v.finish();
    return s;
}

}  // namespace

ReplayEvent readReplayEvent(JsonObject o, const ReplayDef& r, const std::string& base_dir) {
    ReplayEvent e;
    WorldCommand& c = e.command;
    const double tick = o.requireNumber("tick", Range::nonNegative());
    if (std::floor(tick) != tick) o.fail("tick", "expected a whole tick, got " + jsonio::formatNumber(tick));
    if (tick >= static_cast<double>(r.ticks))
        o.fail("tick", "tick " + jsonio::formatNumber(tick) + " is past the replay's end (ticks " +
                           std::to_string(r.ticks) + ")");
    c.tick = static_cast<std::uint64_t>(tick);
    const int kind = o.choice("kind", kindNames());
    if (kind < 0) o.fail("kind", "missing: one of add_car, remove_car, impulse, force, reset, respawn, retune, "
                                 "set_surface, reset_surface, wall, box, circle, filter");
    c.kind = static_cast<Kind>(kind);
    if (namesCar(c.kind)) {
        o.integer("car", e.car, -1, 1 << 30);
        if (!o.has("car")) o.fail("car", "missing: the index of the car in \"cars\"");
        if (e.car < 0 || e.car >= static_cast<int>(r.cars.size()))
            o.fail("car", "car " + std::to_string(e.car) + " is out of range: the replay has " +
                              std::to_string(r.cars.size()) + " cars");
    }
    switch (c.kind) {
        case Kind::AddVehicle:
        case Kind::RemoveVehicle: break;  // the car's entry in "cars" says the rest
        case Kind::Impulse:
        case Kind::Force: {
            const char* key = c.kind == Kind::Impulse ? "impulse" : "force";
            c.vector = readXY(o, key);
            if (o.has("at")) c.at = readXY(o, "at");
            break;
        }
        case Kind::Reset:
        case Kind::Respawn: {
            c.pose.position = readXY(o, "position");
            c.pose.heading_rad = o.requireNumber("heading_rad");
            if (o.has("velocity")) c.vector = readXY(o, "velocity");
            o.number("yaw_rate", c.yaw_rate);
            break;
        }
        case Kind::Retune: {
            const std::string at = o.pointerOf("definition");
            const json& d = o.raw("definition");
            if (!d.is_object()) o.fail("definition", "expected a vehicle definition (an object)");
            try {
                c.def = std::make_shared<const VehicleDef>(loadVehicleText(d.dump(), o.file() + " " + at, base_dir));
            } catch (const LoadError& err) {
                o.fail("definition", err.what());
            }
            break;
        }
        case Kind::SetSurface:
            c.surface = o.requireString("surface");
            c.values = readSurfaceValues(o.object("values"), c.surface);
            break;
        case Kind::ResetSurface: c.surface = o.requireString("surface"); break;
        case Kind::Wall: {
            const json& pts = o.array("points");
            if (pts.size() > limits::kMaxWallPoints)
                o.fail("points", "has " + std::to_string(pts.size()) + " points; a wall may have at most " +
                                     std::to_string(limits::kMaxWallPoints));
            for (std::size_t i = 0; i < pts.size(); ++i) {
                const jsonio::XY p = jsonio::checkedXY(pts[i], o.file(), o.pointerOf("points") + "/" + std::to_string(i));
                c.points.push_back({p.x, p.y});
            }
            o.boolean("loop", c.loop);
            readFilter(o, c.filter);
            break;
        }
        case Kind::Box:
            c.center = readXY(o, "center");
            c.size = readXY(o, "size");
            o.number("angle_rad", c.angle_rad);
            readFilter(o, c.filter);
            break;
        case Kind::Circle:
            c.center = readXY(o, "center");
            c.radius = o.requireNumber("radius", Range::positive());
            readFilter(o, c.filter);
            break;
        case Kind::Filter:
            c.filter = {kCategoryVehicle, kMaskAll};
            readFilter(o, c.filter);
            break;
    }
    o.finish();
    return e;
}

std::string replayEventJson(const ReplayEvent& e) {
    const WorldCommand& c = e.command;
    ojson j = {{"tick", c.tick}, {"kind", kindNames()[static_cast<std::size_t>(c.kind)]}};
    if (namesCar(c.kind)) j["car"] = e.car;
    switch (c.kind) {
        case Kind::AddVehicle:
        case Kind::RemoveVehicle: break;
        case Kind::Impulse:
        case Kind::Force:
            j[c.kind == Kind::Impulse ? "impulse" : "force"] = xy(c.vector);
            if (c.at) j["at"] = xy(*c.at);
            break;
        case Kind::Reset:
        case Kind::Respawn:
            j["position"] = xy(c.pose.position);
            j["heading_rad"] = c.pose.heading_rad;
            if (c.vector.x != 0.0 || c.vector.y != 0.0) j["velocity"] = xy(c.vector);
            if (c.yaw_rate != 0.0) j["yaw_rate"] = c.yaw_rate;
            break;
        case Kind::Retune: j["definition"] = ojson::parse(saveVehicle(*c.def)); break;
        case Kind::SetSurface:
            j["surface"] = c.surface;
            j["values"] = {{"adhesion", c.values.adhesion},
                           {"sliding_adhesion", c.values.sliding_adhesion},
                           {"rolling_resistance", c.values.rolling_resistance},
                           {"sink_drag_per_mps", c.values.sink_drag_per_mps},
                           {"color", {c.values.color.r, c.values.color.g, c.values.color.b}}};
            break;
        case Kind::ResetSurface: j["surface"] = c.surface; break;
        case Kind::Wall: {
            ojson pts = ojson::array();
            for (Vec2 p : c.points) pts.push_back(xy(p));
            j["points"] = pts;
            j["loop"] = c.loop;
            writeFilter(j, c.filter, {});
            break;
        }
        case Kind::Box:
            j["center"] = xy(c.center);
            j["size"] = xy(c.size);
            j["angle_rad"] = c.angle_rad;
            writeFilter(j, c.filter, {});
            break;
        case Kind::Circle:
            j["center"] = xy(c.center);
            j["radius"] = c.radius;
            writeFilter(j, c.filter, {});
            break;
        case Kind::Filter:
            // Both, always: a car's filter is whole as the call gave it.
            j["category"] = c.filter.category;
            j["mask"] = c.filter.mask;
            break;
    }
    return j.dump();
}

Pose replayCarPose(const World& world, const ReplayCar& car) {
    return car.start ? startPose(*car.start) : world.spawnPose(car.spawn);
}

void applyReplayEvent(World& world, const ReplayDef& r, std::vector<VehicleId>& ids, const ReplayEvent& e,
                      World::Placement joins) {
    const WorldCommand& c = e.command;
    const auto car = static_cast<std::size_t>(e.car);
    auto id = [&] {
        if (e.car < 0 || car >= ids.size() || ids[car] == 0)
            throw std::invalid_argument("car " + std::to_string(e.car) + " is not in the race at tick " +
                                        std::to_string(c.tick));
        return ids[car];
    };
    switch (c.kind) {
        case Kind::AddVehicle: {
            if (ids[car] != 0) throw std::invalid_argument("car " + std::to_string(e.car) + " is in the race already");
            const ReplayCar& rc = r.cars[car];
            ids[car] = world.addVehicle(rc.def, replayCarPose(world, rc), joins);
            break;
        }
        case Kind::RemoveVehicle:
            world.removeVehicle(id());
            ids[car] = 0;
            break;
        case Kind::Impulse: world.applyImpulse(id(), c.vector, c.at); break;
        case Kind::Force: world.applyForce(id(), c.vector, c.at); break;
        case Kind::Reset: world.resetVehicle(id(), c.pose, c.vector, c.yaw_rate); break;
        case Kind::Respawn: world.respawnVehicle(id(), c.pose, c.vector, c.yaw_rate); break;
        case Kind::Retune: world.setVehicleDefinition(id(), c.def); break;
        case Kind::SetSurface: world.setSurface(c.surface, c.values); break;
        case Kind::ResetSurface: world.resetSurface(c.surface); break;
        case Kind::Wall: world.addWall(c.points, c.loop, c.filter); break;
        case Kind::Box: world.addStaticBox(c.center, c.size, c.angle_rad, c.filter); break;
        case Kind::Circle: world.addStaticCircle(c.center, c.radius, c.filter); break;
        case Kind::Filter: world.setCollisionFilter(id(), c.filter); break;
    }
}

std::vector<bool> joiningCars(const ReplayDef& r) {
    std::vector<bool> joins(r.cars.size(), false);
    for (const ReplayEvent& e : r.events)
        if (e.command.kind == Kind::AddVehicle && e.car >= 0 && static_cast<std::size_t>(e.car) < joins.size())
            joins[static_cast<std::size_t>(e.car)] = true;
    return joins;
}

}  // namespace traction::detail

namespace traction {

using Kind = WorldCommand::Kind;

ReplayDef recordReplay(const World& world, std::shared_ptr<const LevelDef> level, const std::string& level_ref,
                       const std::function<std::string(VehicleId, const VehicleDef&)>& vehicle_ref) {
    if (!level) throw std::invalid_argument("recordReplay: the level must not be null");
    if (world.tick() == 0) throw std::invalid_argument("recordReplay: the World has not stepped yet");
    ReplayDef r;
    r.level = level_ref;
    r.level_def = std::move(level);
    r.tick_hz = world.config().tick_hz;
    r.ticks = world.tick();
    const WorldConfig defaults;
    if (world.config().neutral_saves) r.neutral_saves = true;
    if (world.config().velocity_iterations != defaults.velocity_iterations)
        r.velocity_iterations = world.config().velocity_iterations;
    if (world.config().position_iterations != defaults.position_iterations)
        r.position_iterations = world.config().position_iterations;

    const std::vector<WorldCommand>& log = world.recordedCommands();
    struct Car {
        VehicleId id;
        std::shared_ptr<const VehicleDef> def;
        Pose pose;
        InputTape tape;
        bool joins;
    };
    std::vector<Car> cars;
    auto logged = [&](VehicleId id, Kind k) -> const WorldCommand* {
        for (const WorldCommand& c : log)
            if (c.car == id && c.kind == k) return &c;
        return nullptr;
    };
    // Cars there before recording began (no logged add): they start the
    // replay, in id order, as they started the World's run.
    for (VehicleId id : world.vehicles())
        if (!logged(id, Kind::AddVehicle))
            cars.push_back({id, std::make_shared<const VehicleDef>(world.definition(id)), world.addedPose(id),
                            world.recordedInputs(id), false});
    for (const WorldCommand& c : log)
        if (c.kind == Kind::RemoveVehicle && !logged(c.car, Kind::AddVehicle))
            cars.push_back({c.car, c.def, c.pose, c.tape, false});
    std::sort(cars.begin(), cars.end(), [](const Car& a, const Car& b) { return a.id < b.id; });
    // Then those the game added, in the order it added them.
    for (const WorldCommand& c : log) {
        if (c.kind != Kind::AddVehicle) continue;
        const WorldCommand* removed = logged(c.car, Kind::RemoveVehicle);
        cars.push_back({c.car, c.def, c.pose, removed ? removed->tape : world.recordedInputs(c.car), true});
    }
    auto indexOf = [&](VehicleId id) {
        for (std::size_t i = 0; i < cars.size(); ++i)
            if (cars[i].id == id) return static_cast<int>(i);
        throw std::invalid_argument("recordReplay: car " + std::to_string(id) + " was neither there when recording began nor added since");
    };
    for (const Car& c : cars) {
        ReplayCar rc;
        rc.vehicle = vehicle_ref(c.id, *c.def);
        // A definition the name does not load to (built or changed in code)
        // goes into the file.
        bool same = false;
        try {
            same = saveVehicle(loadVehicle(rc.vehicle)) == saveVehicle(*c.def);
        } catch (const std::exception&) {
            same = false;
        }
        rc.def = c.def;
        rc.inline_definition = !same;
        rc.start = ReplayStart{c.pose.position, physics::radToDeg(c.pose.heading_rad), c.pose.heading_rad};
        rc.inputs = c.tape;
        r.cars.push_back(std::move(rc));
    }
    for (const WorldCommand& c : log) {
        if (c.tick >= r.ticks) continue;  // after the last step: not part of the run
        ReplayEvent e;
        e.command = c;
        e.command.tape.clear();  // the car's tape is in "cars"
        if (detail::namesCar(c.kind)) e.car = indexOf(c.car);
        r.events.push_back(std::move(e));
    }
    ReplayExpect expect;
    expect.state_hash = world.stateHash();
    r.expect = expect;
    return r;
}

}  // namespace traction
