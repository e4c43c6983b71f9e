// The C API (include/traction/traction.h) on the C++ core: each call is a
// guarded() lambda, so that no exception crosses into C — each is caught,
// turned into a traction_status, and its message kept in the thread's
// last error. A traction_world is a World with its AI drivers (a DriverSet
// and the level's CourseCache) and its race standings.
#include "traction/traction.h"

#include <dlfcn.h>

#include <cmath>
#include <cstring>
#include <exception>
#include <filesystem>
#include <memory>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

#include "traction/data_paths.hpp"
#include "traction/driver_set.hpp"
#include "traction/level_io.hpp"
#include "traction/load_error.hpp"
#include "traction/race/standings.hpp"
#include "traction/vehicle_io.hpp"
#include "traction/world.hpp"

struct traction_driver {
    traction_world* world = nullptr;
    traction::VehicleId car = 0;
};

struct traction_world {
    std::shared_ptr<const traction::LevelDef> level;
    std::unique_ptr<traction::World> world;
    std::shared_ptr<traction::CourseCache> courses;
    traction::DriverSet drivers;
    std::unique_ptr<traction::race::Standings> standings;
    std::vector<std::unique_ptr<traction_driver>> handles;  ///< the drivers' handles, one a car
    std::vector<traction_event> events;                    ///< traction_world_events' list of the last tick
    std::vector<std::uint8_t> bytes;                       ///< traction_world_save's, kept between saves
    explicit traction_world(std::shared_ptr<traction::CourseCache> c) : courses(c), drivers(std::move(c)) {}
};

namespace {

thread_local std::string last_error;

/// A failure with a status of its own (a missing level, a car not there).
struct Failure : std::runtime_error {
    traction_status status;
    Failure(traction_status s, const std::string& what) : std::runtime_error(what), status(s) {}
};

traction_status fail(traction_status s, const std::string& what) {
    last_error = what;
    return s;
}

/// Runs `body` (which returns nothing, or throws): every exception a status.
template <class Body>
traction_status guarded(const char* call, Body body) noexcept {
    try {
        body();
        return TRACTION_OK;
    } catch (const Failure& e) {
        return fail(e.status, std::string(call) + ": " + e.what());
    } catch (const traction::LoadError& e) {
        return fail(TRACTION_LOAD_ERROR, std::string(call) + ": " + e.what());
    } catch (const std::out_of_range& e) {
        return fail(TRACTION_NOT_FOUND, std::string(call) + ": " + e.what());
    } catch (const std::invalid_argument& e) {
        return fail(TRACTION_INVALID_ARGUMENT, std::string(call) + ": " + e.what());
    } catch (const std::bad_alloc&) {
        return fail(TRACTION_OUT_OF_MEMORY, std::string(call) + ": out of memory");
    } catch (const std::exception& e) {
        return fail(TRACTION_ERROR, std::string(call) + ": " + e.what());
    } catch (...) {
        return fail(TRACTION_ERROR, std::string(call) + ": an unknown error");
    }
}

template <class T>
T& need(T* p, const char* what) {
    if (!p) throw Failure(TRACTION_INVALID_ARGUMENT, std::string(what) + " is NULL");
    return *p;
}

/// A string argument, not NULL.
std::string text(const char* p, const char* what) {
    if (!p) throw Failure(TRACTION_INVALID_ARGUMENT, std::string(what) + " is NULL");
    return p;
}

/// The library's own data folder, <libdir>/../share/traction (found from
/// where this library is, so a moved prefix still has it), registered once.
void registerOwnDataDir() {
    static const bool done = [] {
        Dl_info info;
        if (dladdr(reinterpret_cast<void*>(&traction_last_error), &info) && info.dli_fname) {
            const std::filesystem::path lib = std::filesystem::path(info.dli_fname).parent_path();
            traction::detail::addPackageDataDir((lib / TRACTION_C_DATA_FROM_LIB).lexically_normal().string().c_str());
        }
        return true;
    }();
    (void)done;
}

/// A level or vehicle by name or path: a name no data folder has, or a
/// path that is not there, is TRACTION_NOT_FOUND (naming it and where it was sought).
std::string found(const std::string& name_or_path, const char* folder, const char* what) {
    registerOwnDataDir();
    if (traction::isPathReference(name_or_path)) {
        if (!std::filesystem::exists(name_or_path))
            throw Failure(TRACTION_NOT_FOUND, std::string("no ") + what + " file " + name_or_path);
        return name_or_path;
    }
    try {
        return traction::bundledPath(std::string(folder) + name_or_path + ".json", what);
    } catch (const traction::LoadError& e) {
        throw Failure(TRACTION_NOT_FOUND, e.what());
    }
}

std::shared_ptr<const traction::VehicleDef> vehicleOf(const char* vehicle) {
    const std::string path = found(text(vehicle, "vehicle"), "vehicles/", "vehicle");
    return std::make_shared<const traction::VehicleDef>(traction::loadVehicle(path));
}

traction::VehicleId carOf(const traction_world& w, int car) {
    if (car <= 0 || !w.world->hasVehicle(static_cast<traction::VehicleId>(car)))
        throw Failure(TRACTION_NOT_FOUND, "no car " + std::to_string(car));
    return static_cast<traction::VehicleId>(car);
}

/// Writes `items` to a caller's buffer as the API's lists go: the count
/// always, the items when the buffer holds them.
template <class T>
void give(const std::vector<T>& items, T* out, std::size_t capacity, std::size_t* count) {
    need(count, "count") = items.size();
    if (!out) return;
    if (capacity < items.size())
        throw Failure(TRACTION_BUFFER_TOO_SMALL, std::to_string(items.size()) + " items, the buffer holds " +
                                                     std::to_string(capacity));
    std::copy(items.begin(), items.end(), out);
}

void giveBytes(const std::vector<std::uint8_t>& bytes, void* out, std::size_t capacity, std::size_t* size) {
    need(size, "size") = bytes.size();
    if (!out) return;
    if (capacity < bytes.size())
        throw Failure(TRACTION_BUFFER_TOO_SMALL, std::to_string(bytes.size()) + " bytes, the buffer holds " +
                                                     std::to_string(capacity));
    std::memcpy(out, bytes.data(), bytes.size());
}

traction_event bodies(traction_event e, const traction::BodyRef& a, const traction::BodyRef& b) {
    e.a_kind = static_cast<int>(a.kind);
    e.a_id = a.id;
    e.b_kind = static_cast<int>(b.kind);
    e.b_id = b.id;
    if (a.kind == traction::BodyKind::Vehicle) e.car = static_cast<int>(a.id);
    return e;
}

/// The last tick's events as the C list has them.
void collectEvents(traction_world& w) {
    const traction::World& world = *w.world;
    w.events.clear();
    for (const traction::WorldEvent& x : world.events()) {
        traction_event e{};
        e.kind = static_cast<int>(x.kind);  // checkpoint, lap, held, prop held: the same order
        e.tick = x.tick;
        e.car = static_cast<int>(x.vehicle);
        e.checkpoint = x.checkpoint;
        e.laps = x.laps;
        e.trigger = -1;
        w.events.push_back(e);
    }
    auto contact = [&](int kind, const traction::ContactEvent& c) {
        traction_event e{};
        e.kind = kind;
        e.tick = c.tick;
        e.trigger = -1;
        e.checkpoint = -1;
        e.x = c.point.x, e.y = c.point.y, e.nx = c.normal.x, e.ny = c.normal.y;
        e.approach_speed_mps = c.approach_speed_mps;
        e.impulse_ns = c.impulse_ns;
        w.events.push_back(bodies(e, c.a, c.b));
    };
    for (const traction::ContactEvent& c : world.contactBegins()) contact(TRACTION_EVENT_CONTACT_BEGIN, c);
    for (const traction::ContactEndEvent& c : world.contactEnds()) {
        traction_event e{};
        e.kind = TRACTION_EVENT_CONTACT_END;
        e.tick = c.tick;
        e.trigger = -1;
        e.checkpoint = -1;
        w.events.push_back(bodies(e, c.a, c.b));
    }
    for (const traction::ContactEvent& c : world.contactHits()) contact(TRACTION_EVENT_CONTACT_HIT, c);
    for (const traction::TriggerEvent& t : world.triggerEvents()) {
        traction_event e{};
        e.kind = t.kind == traction::TriggerEvent::Kind::Enter ? TRACTION_EVENT_TRIGGER_ENTER : TRACTION_EVENT_TRIGGER_LEAVE;
        e.tick = t.tick;
        e.car = static_cast<int>(t.vehicle);
        e.trigger = t.trigger;
        e.checkpoint = -1;
        w.events.push_back(e);
    }
}

traction_driver* handleOf(traction_world& w, traction::VehicleId car) {
    for (auto& h : w.handles)
        if (h->car == car) return h.get();
    w.handles.push_back(std::make_unique<traction_driver>(traction_driver{&w, car}));
    return w.handles.back().get();
}

traction::RaceDriver& driverOf(const traction_driver& d) {
    traction::RaceDriver* r = d.world->drivers.find(d.car);
    if (!r) throw Failure(TRACTION_NOT_FOUND, "car " + std::to_string(d.car) + " has no driver");
    return *r;
}

}  // namespace

extern "C" {

const char* traction_last_error(void) { return last_error.c_str(); }

const char* traction_version(void) { return TRACTION_C_VERSION; }

traction_status traction_add_data_dir(const char* dir) {
    return guarded("traction_add_data_dir", [&] {
        registerOwnDataDir();  // the library's own stays after
        traction::detail::addPackageDataDir(text(dir, "dir").c_str());
    });
}

traction_status traction_world_create(const char* level, double tick_hz, traction_world** out) {
    traction_world_config c{};
    c.tick_hz = tick_hz;
    return traction_world_create_with(level, &c, out);
}

traction_status traction_world_create_with(const char* level, const traction_world_config* config,
                                           traction_world** out) {
    return guarded("traction_world_create", [&] {
        need(out, "out") = nullptr;
        const traction_world_config& c = need(config, "config");
        const std::string path = found(text(level, "level"), "", "level");
        auto def = std::make_shared<const traction::LevelDef>(traction::loadLevelFile(path));
        traction::WorldConfig wc;
        wc.tick_hz = c.tick_hz == 0.0 ? 60.0 : c.tick_hz;
        wc.neutral_saves = c.neutral_saves != 0;
        if (c.race_laps < 0) throw Failure(TRACTION_INVALID_ARGUMENT, "race_laps must be >= 0");
        auto w = std::make_unique<traction_world>(std::make_shared<traction::CourseCache>(def));
        w->level = def;
        w->world = std::make_unique<traction::World>(def, wc);
        w->standings = std::make_unique<traction::race::Standings>(def, traction::race::StandingsConfig{c.race_laps});
        w->standings->update(*w->world);
        *out = w.release();
    });
}

traction_status traction_world_destroy(traction_world* world) {
    return guarded("traction_world_destroy", [&] { delete world; });
}

traction_status traction_world_add_car_at(traction_world* world, const char* vehicle, double x, double y,
                                          double heading_rad, int* car) {
    return guarded("traction_world_add_car", [&] {
        traction_world& w = need(world, "world");
        need(car, "car") = 0;
        const traction::VehicleId id = w.world->addVehicle(vehicleOf(vehicle), traction::Pose{{x, y}, heading_rad});
        w.drivers.setRivals(w.world->vehicles());
        w.standings->update(*w.world);
        *car = static_cast<int>(id);
    });
}

traction_status traction_world_add_car(traction_world* world, const char* vehicle, int spawn, int* car) {
    traction::Pose p;
    const traction_status s = guarded("traction_world_add_car", [&] {
        p = need(world, "world").world->spawnPose(spawn);  // std::out_of_range: NOT_FOUND
    });
    if (s != TRACTION_OK) return s;
    return traction_world_add_car_at(world, vehicle, p.position.x, p.position.y, p.heading_rad, car);
}

traction_status traction_world_remove_car(traction_world* world, int car) {
    return guarded("traction_world_remove_car", [&] {
        traction_world& w = need(world, "world");
        const traction::VehicleId id = carOf(w, car);
        w.drivers.remove(id);
        w.world->removeVehicle(id);
        w.drivers.setRivals(w.world->vehicles());
        w.standings->update(*w.world);
    });
}

traction_status traction_world_cars(const traction_world* world, int* cars, size_t capacity, size_t* count) {
    return guarded("traction_world_cars", [&] {
        std::vector<int> ids;
        for (traction::VehicleId id : need(world, "world").world->vehicles()) ids.push_back(static_cast<int>(id));
        give(ids, cars, capacity, count);
    });
}

traction_status traction_world_set_input(traction_world* world, int car, const traction_input* input) {
    return guarded("traction_world_set_input", [&] {
        traction_world& w = need(world, "world");
        const traction_input& in = need(input, "input");
        traction::DriverInput d;
        d.throttle = in.throttle;
        d.brake = in.brake;
        d.steer = in.steer;
        d.handbrake = in.handbrake;
        d.reverse = in.reverse != 0;
        d.shift = in.shift;
        w.world->setInput(carOf(w, car), d);
    });
}

traction_status traction_world_step(traction_world* world, int ticks) {
    return guarded("traction_world_step", [&] {
        traction_world& w = need(world, "world");
        if (ticks < 0) throw Failure(TRACTION_INVALID_ARGUMENT, "ticks must be >= 0, got " + std::to_string(ticks));
        for (int i = 0; i < ticks; ++i) {
            w.world->step();
            w.standings->update(*w.world);
        }
        collectEvents(w);
    });
}

traction_status traction_world_tick(const traction_world* world, uint64_t* tick) {
    return guarded("traction_world_tick", [&] { need(tick, "tick") = need(world, "world").world->tick(); });
}

traction_status traction_world_car_state(const traction_world* world, int car, traction_car_state* out) {
    return guarded("traction_world_car_state", [&] {
        const traction_world& w = need(world, "world");
        traction_car_state& o = need(out, "out");
        const traction::VehicleId id = carOf(w, car);
        const traction::VehicleState& s = w.world->state(id);
        const traction::RaceProgress& p = w.world->progress(id);
        o = traction_car_state{};
        o.x = s.position.x, o.y = s.position.y, o.heading_rad = s.heading_rad;
        o.vx = s.velocity.x, o.vy = s.velocity.y, o.speed_mps = s.speed_mps, o.yaw_rate = s.yaw_rate;
        o.steer_rad = s.steer_rad, o.engine_rpm = s.engine_rpm, o.gear = s.gear;
        o.laps = p.laps, o.next_checkpoint = p.next_checkpoint;
        o.held = w.world->held(id) ? 1 : 0;
        if (const traction::race::CarStanding* c = w.standings->car(id)) {
            o.position = c->position;
            o.progress_m = c->progress_m;
            o.gap_to_leader_s = c->gap_to_leader_s;
            o.finished = c->finished ? 1 : 0;
            o.wrong_way = c->wrong_way ? 1 : 0;
            o.off_track = c->off_track ? 1 : 0;
        }
    });
}

traction_status traction_world_apply_impulse(traction_world* world, int car, double ix, double iy) {
    return guarded("traction_world_apply_impulse", [&] {
        traction_world& w = need(world, "world");
        w.world->applyImpulse(carOf(w, car), {ix, iy});
    });
}

traction_status traction_world_respawn(traction_world* world, int car, double x, double y, double heading_rad) {
    return guarded("traction_world_respawn", [&] {
        traction_world& w = need(world, "world");
        w.world->respawnVehicle(carOf(w, car), traction::Pose{{x, y}, heading_rad});
    });
}

traction_status traction_world_set_collision_filter(traction_world* world, int car, uint16_t category, uint16_t mask) {
    return guarded("traction_world_set_collision_filter", [&] {
        traction_world& w = need(world, "world");
        w.world->setCollisionFilter(carOf(w, car), {category, mask});
    });
}

traction_status traction_world_state_hash(const traction_world* world, uint64_t* hash) {
    return guarded("traction_world_state_hash", [&] { need(hash, "hash") = need(world, "world").world->stateHash(); });
}

traction_status traction_world_save(traction_world* world, void* buffer, size_t capacity, size_t* size) {
    return guarded("traction_world_save", [&] {
        traction_world& w = need(world, "world");
        // The state at a default-mode save rebuilds Box2D's world, so that
        // this world goes on as one restored from the bytes does (a neutral
        // one needs nothing: docs/embedding.md, "Neutral saves").
        if (!w.world->config().neutral_saves) w.world->saveState();
        w.bytes = w.drivers.saveStateBytes(*w.world);
        giveBytes(w.bytes, buffer, capacity, size);
    });
}

traction_status traction_world_restore(traction_world* world, const void* bytes, size_t size) {
    return guarded("traction_world_restore", [&] {
        traction_world& w = need(world, "world");
        if (!bytes && size > 0) throw Failure(TRACTION_INVALID_ARGUMENT, "bytes is NULL");
        w.drivers.restoreStateBytes(*w.world, static_cast<const std::uint8_t*>(bytes), size);
        w.drivers.setRivals(w.world->vehicles());
        w.standings->update(*w.world);
        collectEvents(w);
    });
}

traction_status traction_world_events(const traction_world* world, traction_event* events, size_t capacity,
                                      size_t* count) {
    return guarded("traction_world_events", [&] { give(need(world, "world").events, events, capacity, count); });
}

traction_status traction_world_standings(const traction_world* world, traction_standing* standings, size_t capacity,
                                         size_t* count) {
    return guarded("traction_world_standings", [&] {
        const traction::race::Standings& s = *need(world, "world").standings;
        std::vector<traction_standing> out;
        for (std::size_t k : s.order()) {
            const traction::race::CarStanding& c = s.cars()[k];
            traction_standing t{};
            t.car = static_cast<int>(c.vehicle);
            t.position = c.position;
            t.laps = c.laps;
            t.next_checkpoint = c.next_checkpoint;
            t.finished = c.finished ? 1 : 0;
            t.progress_m = c.progress_m;
            t.gap_to_leader_s = c.gap_to_leader_s;
            t.gap_to_ahead_s = c.gap_to_ahead_s;
            t.wrong_way = c.wrong_way ? 1 : 0;
            t.off_track = c.off_track ? 1 : 0;
            out.push_back(t);
        }
        give(out, standings, capacity, count);
    });
}

traction_status traction_world_nearest_on_track(const traction_world* world, double x, double y, double* track_x,
                                                double* track_y, double* heading_rad) {
    return guarded("traction_world_nearest_on_track", [&] {
        const auto p = need(world, "world").standings->nearestOnTrack({x, y});
        if (!p) throw Failure(TRACTION_NOT_FOUND, "the level has no track (no driving line and fewer than 2 checkpoints)");
        need(track_x, "track_x") = p->position.x;
        need(track_y, "track_y") = p->position.y;
        need(heading_rad, "heading_rad") = p->heading_rad;
    });
}

traction_status traction_driver_create(traction_world* world, int car, double skill, traction_driver** out) {
    return guarded("traction_driver_create", [&] {
        traction_world& w = need(world, "world");
        need(out, "out") = nullptr;
        if (!(skill >= 0.0 && skill <= 1.0))
            throw Failure(TRACTION_INVALID_ARGUMENT, "skill must be within [0, 1]");
        const traction::VehicleId id = carOf(w, car);
        traction::RaceDriverConfig c;
        c.skill = skill;
        c.seed = id;
        w.drivers.add(*w.world, id, c);
        w.drivers.setRivals(w.world->vehicles());
        *out = handleOf(w, id);
    });
}

traction_status traction_driver_drive(traction_driver* driver) {
    return guarded("traction_driver_drive", [&] {
        traction_driver& d = need(driver, "driver");
        traction::World& world = *d.world->world;
        if (!world.hasVehicle(d.car)) throw Failure(TRACTION_NOT_FOUND, "no car " + std::to_string(d.car));
        world.setInput(d.car, driverOf(d).drive(world, d.car));
    });
}

traction_status traction_world_drive(traction_world* world) {
    return guarded("traction_world_drive", [&] {
        traction_world& w = need(world, "world");
        w.drivers.drive(*w.world);
    });
}

traction_status traction_driver_save(const traction_driver* driver, void* buffer, size_t capacity, size_t* size) {
    return guarded("traction_driver_save", [&] {
        giveBytes(driverOf(need(driver, "driver")).saveState(), buffer, capacity, size);
    });
}

traction_status traction_driver_restore(traction_world* world, int car, const void* state, size_t size,
                                        traction_driver** out) {
    return guarded("traction_driver_restore", [&] {
        traction_world& w = need(world, "world");
        need(out, "out") = nullptr;
        if (!state) throw Failure(TRACTION_INVALID_ARGUMENT, "state is NULL");
        const traction::VehicleId id = carOf(w, car);
        // A driver of the car's course, then its saved state (refused bytes:
        // the car keeps the driver it had, or none).
        traction::RaceDriver probe(w.courses->course(*w.world, id));
        probe.restoreState(static_cast<const std::uint8_t*>(state), size);
        traction::RaceDriver& d = w.drivers.add(*w.world, id);
        d.restoreState(static_cast<const std::uint8_t*>(state), size);
        w.drivers.setRivals(w.world->vehicles());
        *out = handleOf(w, id);
    });
}

traction_status traction_world_driver(traction_world* world, int car, traction_driver** out) {
    return guarded("traction_world_driver", [&] {
        traction_world& w = need(world, "world");
        need(out, "out") = nullptr;
        const traction::VehicleId id = carOf(w, car);
        if (!w.drivers.find(id)) throw Failure(TRACTION_NOT_FOUND, "car " + std::to_string(car) + " has no driver");
        *out = handleOf(w, id);
    });
}

traction_status traction_driver_car(const traction_driver* driver, int* car) {
    return guarded("traction_driver_car", [&] { need(car, "car") = static_cast<int>(need(driver, "driver").car); });
}

traction_status traction_driver_destroy(traction_driver* driver) {
    return guarded("traction_driver_destroy", [&] {
        if (!driver) return;
        traction_world& w = *driver->world;
        w.drivers.remove(driver->car);
        for (auto it = w.handles.begin(); it != w.handles.end(); ++it)
            if (it->get() == driver) {
                w.handles.erase(it);
                break;
            }
    });
}

}  // extern "C"
