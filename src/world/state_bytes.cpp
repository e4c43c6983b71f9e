// World::saveStateBytes and restoreStateBytes: the state of a World as a
// versioned little-endian byte string (docs/state-format.md). One list of
// fields per structure (the io() functions), read and written by the same
// code, so the writer and the reader cannot drift apart. Every count and
// value read is checked before the World is touched: bad bytes throw
// std::invalid_argument and leave the World as it was.
#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "traction/level_ground.hpp"
#include "traction/level_io.hpp"
#include "traction/vehicle_io.hpp"
#include "traction/world.hpp"
#include "body_tags.hpp"
#include "defs/byte_codec.hpp"
#include "vehicle_runtime.hpp"
#include "world_checks.hpp"
#include "world_impl.hpp"

namespace traction {

namespace {

constexpr char kMagic[8] = {'T', 'R', 'A', 'C', 'S', 'T', 'A', 'T'};
/// 2: the checksum over 64-bit words in four lanes (1: FNV-1a byte by byte,
/// which at ~4 cycles a byte was half the cost of saving 100 cars' bytes).
/// 3: an extension after the World's state, bytes of the layers above it
/// (the AI drivers) that the World carries under its checksum; issue 31's
/// filters, triggers and events.
/// 4: each car's flight off a ramp (issue 31's ramps), before the extension.
/// 5: each car's tyres' deflections and wheel torques at the end of its
/// extras (issue 34: the issue-20 tyre model's flags and slips in its
/// version 2 fields are written as none and ignored).
/// Version 2, 3 and 4 bytes are still read (version 2 as having none of
/// version 3's, 2 and 3 with every car on the ground, all three with the
/// tyres undeflected).
constexpr std::uint32_t kVersion = 5;
constexpr std::uint32_t kOldestVersion = 2;
/// magic, version, flags, payload size, checksum.
constexpr std::size_t kHeaderSize = 8 + 4 + 4 + 8 + 8;
constexpr const char* kRestore = "World::restoreStateBytes";

std::uint64_t fnv1a(const std::uint8_t* p, std::size_t n) {
    std::uint64_t h = 0xcbf29ce484222325ull;
    for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 0x100000001b3ull;
    return h;
}
std::uint64_t fnv1a(const std::string& s) { return fnv1a(reinterpret_cast<const std::uint8_t*>(s.data()), s.size()); }

using bytes::le64;
using bytes::Reader;
using bytes::Writer;

/// The payload's checksum (docs/state-format.md): the little-endian 64-bit
/// words go round four lanes, each h = (h ^ w) · P, h ^= h >> 29 (the shift
/// carries high bits down, which a multiply never does); the lanes and the
/// tail's bytes then go through FNV-1a. Four lanes so the multiplies
/// overlap: a byte-by-byte FNV-1a waits on one multiply a byte.
std::uint64_t payloadChecksum(const std::uint8_t* p, std::size_t n) {
    constexpr std::uint64_t kPrime = 0x100000001b3ull;
    std::uint64_t lane[4] = {0xcbf29ce484222325ull, 0x84222325cbf29ce4ull, 0xcbf29ce4ull, 0x84222325ull};
    std::size_t i = 0;
    for (; i + 32 <= n; i += 32)
        for (int k = 0; k < 4; ++k) {
            lane[k] = (lane[k] ^ le64(p + i + 8 * k)) * kPrime;
            lane[k] ^= lane[k] >> 29;
        }
    std::uint8_t lanes[32];
    for (int k = 0; k < 4; ++k)
        for (int b = 0; b < 8; ++b) lanes[8 * k + b] = static_cast<std::uint8_t>(lane[k] >> (8 * b));
    std::uint64_t h = fnv1a(lanes, 32);
    for (; i < n; ++i) h = (h ^ p[i]) * kPrime;  // the last n % 32 bytes
    return h;
}

[[noreturn]] void refuse(const std::string& what) { throw std::invalid_argument(std::string(kRestore) + ": " + what); }

// ---- the field lists ----
// Each field by the name traction diff lists it under (stateBytesFields),
// within the scopes the lists open (a car, a tyre, a position).

/// A scope of the field lists for as long as it lives.
template <class A>
struct Scope {
    A& a;
    Scope(A& visitor, const char* name, std::size_t index = kNoItem) : a(visitor) { a.enter(name, index); }
    ~Scope() { a.leave(); }
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;
    static constexpr std::size_t kNoItem = static_cast<std::size_t>(-1);
};

template <class A> void io(A& a, Vec2& v, const char* w) {
    Scope<A> s(a, w);
    a.f(v.x, "x"), a.f(v.y, "y");
}
template <class A> void io(A& a, b2Vec2& v, const char* w) {
    Scope<A> s(a, w);
    a.f(v.x, "x"), a.f(v.y, "y");
}
template <class A> void io(A& a, b2Transform& t, const char* w) {
    Scope<A> s(a, w);
    io(a, t.p, "position"), a.f(t.q.s, "sin"), a.f(t.q.c, "cos");
}
template <class A> void io(A& a, Pose& p, const char* w) {
    Scope<A> s(a, w);
    io(a, p.position, "position"), a.f(p.heading_rad, "heading_rad");
}
template <class A> void io(A& a, BodyRef& r, const char* w) {
    Scope<A> s(a, w);
    std::uint8_t k = static_cast<std::uint8_t>(r.kind);
    a.f(k, "kind");
    if (k > static_cast<std::uint8_t>(BodyKind::Prop)) refuse(std::string(w) + ": no body kind " + std::to_string(k));
    r.kind = static_cast<BodyKind>(k);
    a.f(r.id, "id");
}
template <class A> void io(A& a, DriverInput& in) {
    Scope<A> s(a, "input");
    a.f(in.throttle, "throttle"), a.f(in.brake, "brake"), a.f(in.steer, "steer"), a.f(in.handbrake, "handbrake");
    a.f(in.reverse, "reverse"), a.f(in.shift, "shift");
}
template <class A> void io(A& a, physics::DrivetrainState& d) {
    Scope<A> s(a, "drivetrain");
    a.f(d.gear, "gear"), a.f(d.rpm, "rpm"), a.f(d.lockout_s, "lockout_s"), a.f(d.clutch_slipping, "clutch_slipping");
    a.f(d.shifts, "shifts"), a.f(d.pending_shift, "pending_shift"), a.f(d.shifting_s, "shifting_s"), a.f(d.limited, "limited");
}
template <class A> void io(A& a, detail::BodyMotion& m, const char* w) {
    Scope<A> s(a, w);
    io(a, m.position, "position"), a.f(m.angle, "angle"), io(a, m.velocity, "velocity");
    a.f(m.angular_velocity, "angular_velocity"), a.f(m.awake, "awake"), a.f(m.enabled, "enabled");
}

/// The tyres' names, in TyreIndex order.
constexpr const char* kTyres[4] = {"tyre front_left", "tyre front_right", "tyre rear_left", "tyre rear_right"};

/// A pointer to one of the World's surfaces, as an index: 0 none, 1 + i
/// the level's surface i, 1 + n + i the values setSurface gave surface i.
struct SurfaceIndex {
    const std::vector<SurfaceDef>* base;
    const detail::TunedGround* tuned;
    std::uint32_t of(const SurfaceDef* s) const {
        if (!s) return 0;
        const auto n = static_cast<std::uint32_t>(base->size());
        for (std::uint32_t i = 0; i < n; ++i) {
            if (s == &(*base)[i]) return 1 + i;
            if (s == tuned->changedOf(&(*base)[i])) return 1 + n + i;
        }
        throw std::logic_error("World::saveStateBytes: a surface that is not the level's");
    }
    /// For the reader: the surface of an index (its changed values: those
    /// the bytes' setSurface entries make, looked up after they are made).
    const SurfaceDef* at(std::uint32_t k, const detail::TunedGround& t, const char* w) const {
        const auto n = static_cast<std::uint32_t>(base->size());
        if (k == 0) return nullptr;
        if (k <= n) return &(*base)[k - 1];
        if (k <= 2 * n)
            if (const SurfaceDef* c = t.changedOf(&(*base)[k - 1 - n])) return c;
        refuse(std::string(w) + ": no surface " + std::to_string(k));
    }
};

template <class A> void io(A& a, TyreState& t, std::uint32_t& surface) {
    a.f(surface, "surface"), a.f(t.region, "region"), io(a, t.position, "position"), a.f(t.angle_rad, "angle_rad");
    a.f(t.steer_rad, "steer_rad"), a.f(t.load_n, "load_n"), a.f(t.slip_angle_rad, "slip_angle_rad");
    a.f(t.slip_ratio, "slip_ratio"), a.f(t.spin_rad_s, "spin_rad_s"), io(a, t.force_n, "force_n");
    a.f(t.budget_n, "budget_n"), a.f(t.saturated, "saturated"), a.f(t.sliding, "sliding");
    a.f(t.slip_speed_mps, "slip_speed_mps");
}
template <class A> void io(A& a, VehicleState& s, std::array<std::uint32_t, 4>& surfaces) {
    Scope<A> sc(a, "state");
    io(a, s.position, "position"), a.f(s.heading_rad, "heading_rad"), io(a, s.velocity, "velocity");
    io(a, s.local_velocity, "local_velocity"), a.f(s.yaw_rate, "yaw_rate"), a.f(s.speed_mps, "speed_mps");
    io(a, s.local_accel, "local_accel"), a.f(s.engine_rpm, "engine_rpm"), a.f(s.gear, "gear"), a.f(s.shifts, "shifts");
    a.f(s.clutch_slipping, "clutch_slipping"), a.f(s.steer_rad, "steer_rad");
    for (std::size_t k = 0; k < 4; ++k) {
        Scope<A> t(a, kTyres[k]);
        io(a, s.tyres[k], surfaces[k]);
    }
}

/// A car as the bytes hold it: its snapshot, its definition's index in the
/// table of definitions and its tyres' surface indices.
struct CarBytes {
    detail::VehicleSnapshot v;
    std::uint32_t def = 0;
    std::array<std::uint32_t, 4> surfaces{};
};
template <class A> void io(A& a, CarBytes& c) {
    a.f(c.v.id, "id"), a.f(c.def, "definition index");
    io(a, c.v.input), io(a, c.v.state, c.surfaces), io(a, c.v.drivetrain);
    a.f(c.v.held, "held"), a.f(c.v.forces_finite, "forces_finite"), io(a, c.v.game_load.force_n, "game force_n");
    a.f(c.v.game_load.torque_nm, "game torque_nm"), io(a, c.v.last_velocity, "last_velocity");
    // Version 2's per-tyre flags and slips of the issue-20 tyre model, which
    // issue 34's deflections (version 5's car extras) replaced: written as
    // none, read and dropped.
    for (std::size_t k = 0; k < 4; ++k) {
        Scope<A> t(a, kTyres[k]);
        bool none = false;
        a.f(none, "sliding (issue 20, unused)");
    }
    for (std::size_t k = 0; k < 4; ++k) {
        Scope<A> t(a, kTyres[k]);
        double none = 0.0;
        a.f(none, "rolling_slip (issue 20, unused)");
    }
    io(a, c.v.chassis, "chassis body");
    for (std::size_t k = 0; k < 4; ++k) io(a, c.v.tyres[k], kTyres[k]);
    for (std::size_t k = 0; k < 4; ++k) {
        Scope<A> t(a, kTyres[k]);
        Scope<A> j(a, "joint");
        io(a, c.v.anchor_chassis[k], "anchor_chassis"), io(a, c.v.anchor_tyre[k], "anchor_tyre");
        a.f(c.v.reference_angle[k], "reference_angle"), a.f(c.v.lower[k], "lower"), a.f(c.v.upper[k], "upper");
    }
}

struct RaceBytes {
    int next_checkpoint = 0, laps = 0;
    RaceProgress progress;
    Vec2 last_position;
    Pose previous;
};
template <class A> void io(A& a, RaceBytes& r) {
    a.f(r.next_checkpoint, "tracker next_checkpoint"), a.f(r.laps, "tracker laps");
    a.f(r.progress.next_checkpoint, "next_checkpoint"), a.f(r.progress.laps, "laps");
    a.f(r.progress.lap_start_tick, "lap_start_tick");
    io(a, r.last_position, "last_position"), io(a, r.previous, "previous pose");
}

struct PropBytes {
    detail::BodyMotion motion;
    bool held = false;
    b2Transform good, previous;
};
template <class A> void io(A& a, PropBytes& p) {
    io(a, p.motion, "body"), a.f(p.held, "held"), io(a, p.good, "last finite"), io(a, p.previous, "previous");
}

template <class A> void io(A& a, detail::StaticAddition& s) {
    std::uint8_t k = static_cast<std::uint8_t>(s.kind);
    a.f(k, "kind");
    if (k > 2) refuse("static addition: no kind " + std::to_string(k));
    s.kind = static_cast<detail::StaticAddition::Kind>(k);
    std::size_t n = a.count(s.points.size(), 16, "wall points");
    if (A::reading) s.points.resize(n);
    for (std::size_t i = 0; i < s.points.size(); ++i) {
        Scope<A> sc(a, "wall points", i);
        io(a, s.points[i], "point");
    }
    a.f(s.loop, "loop"), io(a, s.center, "center"), io(a, s.size, "size"), a.f(s.angle_rad, "angle_rad");
    a.f(s.radius, "radius");
}

struct SurfaceBytes {
    bool on = false;
    std::uint32_t base = 0;  ///< the level's surface index
    SurfaceDef values;
};
template <class A> void io(A& a, SurfaceBytes& s) {
    a.f(s.on, "on"), a.f(s.base, "level surface"), a.f(s.values.name, "name"), a.f(s.values.adhesion, "adhesion");
    a.f(s.values.rolling_resistance, "rolling_resistance"), a.f(s.values.sink_drag_per_mps, "sink_drag_per_mps");
    a.f(s.values.color.r, "color r"), a.f(s.values.color.g, "color g"), a.f(s.values.color.b, "color b");
    a.f(s.values.sliding_adhesion, "sliding_adhesion");
}

template <class A> void io(A& a, WorldEvent& e) {
    std::uint8_t k = static_cast<std::uint8_t>(e.kind);
    a.f(k, "kind");
    if (k > static_cast<std::uint8_t>(WorldEvent::Kind::PropHeld)) refuse("event: no kind " + std::to_string(k));
    e.kind = static_cast<WorldEvent::Kind>(k);
    a.f(e.tick, "tick"), a.f(e.vehicle, "vehicle"), a.f(e.checkpoint, "checkpoint"), a.f(e.laps, "laps");
    a.f(e.prop, "prop");
}
template <class A> void io(A& a, ContactEvent& e) {
    a.f(e.tick, "tick"), io(a, e.a, "a"), io(a, e.b, "b"), io(a, e.point, "point"), io(a, e.normal, "normal");
    a.f(e.approach_speed_mps, "approach_speed_mps"), a.f(e.impulse_ns, "impulse_ns");
}
struct SurfaceEventBytes {
    SurfaceEvent e;
    std::uint32_t from = 0, to = 0;
};
template <class A> void io(A& a, SurfaceEventBytes& s) {
    a.f(s.e.tick, "tick"), a.f(s.e.vehicle, "vehicle"), a.f(s.e.tyre, "tyre"), a.f(s.from, "from"), a.f(s.to, "to");
    a.f(s.e.region_from, "region_from"), a.f(s.e.region_to, "region_to");
}

/// A collision filter as one u32: the category, then the mask above it.
template <class A> void io(A& a, CollisionFilter& f, const char* w) {
    Scope<A> s(a, w);
    std::uint32_t v = f.category | static_cast<std::uint32_t>(f.mask) << 16;
    a.f(v, "category | mask << 16");
    f.category = static_cast<std::uint16_t>(v & 0xFFFF);
    f.mask = static_cast<std::uint16_t>(v >> 16);
}

/// Version 3: what a car carries beside its version 2 fields (version 5: and its tyres).
struct CarExtraBytes {
    CollisionFilter filter;
    std::uint64_t user_data = 0;
    std::vector<std::uint64_t> inside;  ///< the triggers it is in, a bit each (inside_words words)
    /// Version 5: issue 34's tyre state: each patch's deflection (what its force comes
    /// from next tick) and the torques on its wheel this tick.
    struct Tyre {
        Vec2 deflection_m;
        double drive_torque_nm = 0.0, brake_torque_nm = 0.0;
    };
    std::array<Tyre, 4> tyres{};
};
template <class A> void io(A& a, CarExtraBytes& c, std::size_t words, std::uint32_t version) {
    io(a, c.filter, "filter"), a.f(c.user_data, "user data");
    if (A::reading) c.inside.resize(words);
    for (std::uint64_t& w : c.inside) a.f(w, "in triggers (bits)");
    if (version < 5) return;  // versions 3 and 4: the tyres undeflected
    for (std::size_t k = 0; k < 4; ++k) {
        Scope<A> t(a, kTyres[k]);
        io(a, c.tyres[k].deflection_m, "deflection_m");
        a.f(c.tyres[k].drive_torque_nm, "drive_torque_nm"), a.f(c.tyres[k].brake_torque_nm, "brake_torque_nm");
    }
}

/// Version 4: a car's flight off a ramp (VehicleState's and its
/// detail::Flight; docs/physics.md, "Jumps"), one a car.
struct FlightBytes {
    bool airborne = false;
    double height_m = 0.0, vertical_speed_mps = 0.0;
    detail::Flight flight;
};
template <class A> void io(A& a, FlightBytes& c) {
    a.f(c.airborne, "airborne"), a.f(c.height_m, "height_m"), a.f(c.vertical_speed_mps, "vertical_speed_mps");
    a.f(c.flight.ramp_region, "ramp_region"), a.f(c.flight.landing_load_n, "landing_load_n");
    a.f(c.flight.landing_left_s, "landing_left_s");
}

/// A trigger added in code.
template <class A> void io(A& a, LevelTrigger& t) {
    a.f(t.name, "name");
    std::uint8_t k = static_cast<std::uint8_t>(t.shape.kind);
    a.f(k, "shape kind");
    if (k > static_cast<std::uint8_t>(ShapeKind::Rect)) refuse("trigger: no shape kind " + std::to_string(k));
    t.shape.kind = static_cast<ShapeKind>(k);
    std::size_t n = a.count(t.shape.points.size(), 16, "trigger points");
    if (A::reading) t.shape.points.resize(n);
    for (std::size_t i = 0; i < t.shape.points.size(); ++i) {
        Scope<A> sc(a, "trigger points", i);
        io(a, t.shape.points[i], "point");
    }
    io(a, t.shape.center, "center"), a.f(t.shape.radius, "radius"), io(a, t.shape.size, "size");
    a.f(t.shape.angle_deg, "angle_deg");
}

template <class A> void io(A& a, ContactEndEvent& e) { a.f(e.tick, "tick"), io(a, e.a, "a"), io(a, e.b, "b"); }
template <class A> void io(A& a, TriggerEvent& e) {
    std::uint8_t k = static_cast<std::uint8_t>(e.kind);
    a.f(k, "kind");
    if (k > static_cast<std::uint8_t>(TriggerEvent::Kind::Leave)) refuse("trigger event: no kind " + std::to_string(k));
    e.kind = static_cast<TriggerEvent::Kind>(k);
    a.f(e.tick, "tick"), a.f(e.trigger, "trigger"), a.f(e.vehicle, "vehicle");
}

/// Everything after the header, in its order.
struct Payload {
    std::uint64_t level_hash = 0;
    double tick_hz = 0.0;
    int velocity_iterations = 0, position_iterations = 0;
    bool neutral_saves = false;
    std::vector<std::string> definitions;  ///< saveVehicle's JSON, each once
    std::uint64_t tick = 0;
    std::uint32_t next_id = 1;
    bool recording = false;
    std::vector<CarBytes> cars;
    std::vector<RaceBytes> races;
    std::vector<PropBytes> props;
    std::vector<detail::StaticAddition> additions;
    std::uint32_t walls_added = 0, obstacles_added = 0;
    std::vector<SurfaceBytes> surfaces;
    std::vector<detail::TouchingPair> touching;
    std::vector<WorldEvent> events;
    std::vector<ContactEvent> contacts;
    std::vector<SurfaceEventBytes> surface_changes;
    // Version 3: the events and queries of issue 31 (defaults for version 2 bytes).
    std::uint64_t inside_words = 0;               ///< words of trigger bits a car
    std::vector<CarExtraBytes> car_extras;        ///< one a car
    std::vector<CollisionFilter> addition_filters;  ///< one a static addition
    std::vector<LevelTrigger> added_triggers;     ///< after the level's
    std::vector<ContactEndEvent> contact_ends;
    std::vector<ContactEvent> hits;
    std::vector<TriggerEvent> trigger_events;
    // Version 4: ramps (defaults, on the ground, for older bytes).
    std::vector<FlightBytes> flights;  ///< one a car
    std::string extension;  ///< version 3: the layers above's bytes, opaque here
};

template <class A> void io(A& a, CollisionFilter& f) { io(a, f, "filter"); }

template <class A> void io(A& a, std::string& s) { a.f(s, "json"); }
template <class A> void io(A& a, detail::TouchingPair& p) { io(a, p.first, "a"), io(a, p.second, "b"); }

/// A list: its count named `what`, its items in scopes named `items`
/// (a list of version 3 whose items belong to another list's).
template <class A, class T>
void list(A& a, std::vector<T>& v, std::size_t min_item, const char* what, const char* items) {
    const std::size_t n = a.count(v.size(), min_item, what);
    if (A::reading) v.resize(n);
    for (std::size_t i = 0; i < v.size(); ++i) {
        Scope<A> s(a, items, i);
        io(a, v[i]);
    }
}
template <class A, class T>
void list(A& a, std::vector<T>& v, std::size_t min_item, const char* what) {
    list(a, v, min_item, what, what);
}


template <class A> void io(A& a, Payload& p, std::uint32_t version) {
    a.f(p.level_hash, "level hash"), a.f(p.tick_hz, "tick rate");
    a.f(p.velocity_iterations, "velocity iterations"), a.f(p.position_iterations, "position iterations"), a.f(p.neutral_saves, "mode");
    list(a, p.definitions, 8, "car definitions");
    a.f(p.tick, "tick"), a.f(p.next_id, "next id"), a.f(p.recording, "recording");
    list(a, p.cars, 64, "cars");
    list(a, p.races, 16, "races");
    list(a, p.props, 16, "props");
    list(a, p.additions, 16, "static additions");
    a.f(p.walls_added, "walls added"), a.f(p.obstacles_added, "obstacles added");
    list(a, p.surfaces, 16, "changed surfaces");
    list(a, p.touching, 10, "touching pairs");
    list(a, p.events, 16, "events");
    list(a, p.contacts, 16, "contacts");
    list(a, p.surface_changes, 16, "surface changes");
    if (version < 3) return;
    a.f(p.inside_words, "trigger words");
    if (p.inside_words > (limits::kMaxTriggers + 63) / 64) refuse("trigger words " + std::to_string(p.inside_words));
    const std::size_t extras = a.count(p.car_extras.size(), 12, "cars' filters");
    if (A::reading) p.car_extras.resize(extras);
    for (std::size_t i = 0; i < p.car_extras.size(); ++i) {
        Scope<A> s(a, "cars", i);
        io(a, p.car_extras[i], static_cast<std::size_t>(p.inside_words), version);
    }
    list(a, p.addition_filters, 4, "static additions' filters", "static additions");
    list(a, p.added_triggers, 16, "added triggers");
    list(a, p.contact_ends, 18, "contact ends");
    list(a, p.hits, 16, "hits");
    list(a, p.trigger_events, 17, "trigger events");
    if (version >= 4) list(a, p.flights, 37, "flights", "cars");
    a.f(p.extension, "extension");
}

/// A reader that names every field it reads, with its value
/// (World::stateBytesFields): the field lists' scopes make the names.
class Lister : public bytes::Reader {
public:
    using Reader::Reader;
    std::vector<World::StateBytesField> fields;
    template <class T>
    void f(T& v, const char* what) {
        Reader::f(v, what);
        record(what, text(v));
    }
    std::size_t count(std::size_t n, std::size_t min_item, const char* what) {
        const std::size_t c = Reader::count(n, min_item, what);
        record(std::string(what) + " (count)", std::to_string(c));
        return c;
    }
    void enter(const char* name, std::size_t index = Scope<Lister>::kNoItem) {
        scopes_.push_back(index == Scope<Lister>::kNoItem ? std::string(name) : item(name, index));
    }
    void leave() { scopes_.pop_back(); }
    /// A field that is not read from the payload (the header's version).
    void note(const char* what, std::string value) { record(what, std::move(value)); }
    static constexpr bool reading = true;

private:
    std::vector<std::string> scopes_;
    void record(const std::string& what, std::string value) {
        std::string name;
        for (const std::string& s : scopes_) name += s + ".";
        fields.push_back({name + what, std::move(value)});
    }
    /// A list's item as a user counts it: "cars", 0 → "car 1".
    static std::string item(const char* list, std::size_t index) {
        std::string one = list;
        if (!one.empty() && one.back() == 's') one.pop_back();
        return one + " " + std::to_string(index + 1);
    }
    static std::string text(double v) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.17g", v);
        return buf;
    }
    static std::string text(float v) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(v));
        return buf;
    }
    static std::string text(bool v) { return v ? "true" : "false"; }
    static std::string text(std::uint8_t v) { return std::to_string(v); }
    static std::string text(std::uint32_t v) { return std::to_string(v); }
    static std::string text(std::uint64_t v) { return std::to_string(v); }
    static std::string text(int v) { return std::to_string(v); }
    static std::string text(const std::string& v) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%zu bytes, FNV-1a %016llx", v.size(), static_cast<unsigned long long>(fnv1a(v)));
        return buf;
    }
};

bool finite(b2Vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }
bool finite(Vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }

/// Every number a car carries into its next tick is finite: the first
/// stage steers with them before the NaN guard looks (a NaN speed made a
/// NaN steering angle, and Box2D asserts on NaN joint limits).
bool finiteCar(const detail::VehicleSnapshot& v) {
    const VehicleState& s = v.state;
    bool ok = finite(s.position) && std::isfinite(s.heading_rad) && finite(s.velocity) && finite(s.local_velocity) &&
              std::isfinite(s.yaw_rate) && std::isfinite(s.speed_mps) && finite(s.local_accel) &&
              std::isfinite(s.engine_rpm) && std::isfinite(s.steer_rad) && finite(v.last_velocity);
    for (const TyreState& t : s.tyres)
        ok = ok && finite(t.position) && std::isfinite(t.angle_rad) && std::isfinite(t.steer_rad) &&
             std::isfinite(t.load_n) && std::isfinite(t.slip_angle_rad) && std::isfinite(t.slip_ratio) &&
             std::isfinite(t.spin_rad_s) && finite(t.force_n) && std::isfinite(t.budget_n) &&
             std::isfinite(t.slip_speed_mps) && finite(t.deflection_m) &&
             std::isfinite(t.drive_torque_nm) && std::isfinite(t.brake_torque_nm);
    return ok;
}

/// A body motion a Box2D world can take: finite, within the world's extent.
/// `name()` says which, called only to word a refusal (a restore of 100
/// cars checks 500 motions and words none).
template <class Name>
void checkMotion(const detail::BodyMotion& m, Name name) {
    if (!finite(m.position) || !finite(m.velocity) || !std::isfinite(m.angle) || !std::isfinite(m.angular_velocity))
        refuse(name() + ": not finite");
    const Vec2 at{m.position.x, m.position.y};
    if (!detail::pointOk(at)) detail::checkPoint(kRestore, name() + " position", at);
    if (!detail::angleOk(m.angle)) detail::checkAngle(kRestore, name() + " angle", m.angle);
}

}  // namespace

/// saveVehicle's text of a car's definition, written once per definition.
std::string World::Impl::definitionText(const std::shared_ptr<const VehicleDef>& def) const {
    std::lock_guard<std::mutex> lock(definitions_mutex);
    for (const auto& [d, text] : definition_text)
        if (d == def) return text;
    if (definition_text.size() >= kDefinitionCache) definition_text.clear();
    definition_text.emplace_back(def, saveVehicle(*def));
    return definition_text.back().second;
}

/// The definition a text reads back as (loaded and checked as addVehicle
/// checks), read once per text.
std::shared_ptr<const VehicleDef> World::Impl::definitionRead(const std::string& text, std::size_t i) const {
    std::lock_guard<std::mutex> lock(definitions_mutex);
    for (const auto& [t, d] : definition_read)
        if (t == text) return d;
    const std::string label = "state bytes: car definition " + std::to_string(i);
    auto def = std::make_shared<const VehicleDef>(loadVehicleText(text, label));
    validateVehicle(*def, label);
    if (definition_read.size() >= kDefinitionCache) definition_read.clear();
    definition_read.emplace_back(text, def);
    return def;
}

std::vector<std::uint8_t> World::saveStateBytes() const { return saveStateBytes(nullptr, 0); }

std::vector<std::uint8_t> World::saveStateBytes(const std::vector<std::uint8_t>& extension) const {
    return saveStateBytes(extension.data(), extension.size());
}

std::vector<std::uint8_t> World::saveStateBytes(const std::uint8_t* extension, std::size_t extension_size) const {
    const Impl& w = *impl_;
    if (!extension && extension_size > 0)
        throw std::invalid_argument("World::saveStateBytes: an extension of " + std::to_string(extension_size) +
                                    " bytes at a null pointer");
    const auto* lg = dynamic_cast<const LevelGround*>(w.ground.get());
    if (!w.level || !lg)
        throw std::logic_error("World::saveStateBytes: the World has no level (a Ground's surfaces have no names)");
    std::uint64_t level_hash = w.level_hash.load();
    if (level_hash == 0) {
        level_hash = fnv1a(saveLevelText(*w.level)) | 1;  // never 0: 0 is "not yet"
        w.level_hash.store(level_hash);
    }
    const SurfaceIndex surfaces{&lg->surfaces(), &w.tuned};
    const auto data = w.snapshot();
    Payload p;
    p.level_hash = level_hash;
    p.tick_hz = w.config.tick_hz;
    p.velocity_iterations = w.config.velocity_iterations;
    p.position_iterations = w.config.position_iterations;
    p.neutral_saves = w.config.neutral_saves;
    p.tick = data->tick;
    p.next_id = data->next_id;
    p.recording = data->recording;
    std::map<const VehicleDef*, std::uint32_t> def_index;  // cars sharing a definition share its text
    for (const detail::VehicleSnapshot& v : data->vehicles) {
        CarBytes c;
        c.v = v;
        auto it = def_index.find(v.def.get());
        if (it == def_index.end()) {
            it = def_index.emplace(v.def.get(), static_cast<std::uint32_t>(p.definitions.size())).first;
            p.definitions.push_back(w.definitionText(v.def));
        }
        c.def = it->second;
        for (std::size_t k = 0; k < 4; ++k) c.surfaces[k] = surfaces.of(v.state.tyres[k].surface);
        p.cars.push_back(std::move(c));
    }
    for (const detail::RaceRuntime& r : data->races)
        p.races.push_back({r.tracker.nextCheckpoint(), r.tracker.lapsCompleted(), r.progress, r.last_position, r.previous});
    for (std::size_t i = 0; i < data->props.size(); ++i)
        p.props.push_back({data->props[i], data->props_held[i].first, data->props_held[i].second, data->props_previous[i]});
    p.additions = w.static_additions;
    p.walls_added = data->walls_added;
    p.obstacles_added = data->obstacles_added;
    const std::vector<const SurfaceDef*> froms = w.tuned.froms();
    for (std::size_t i = 0; i < data->surfaces.size(); ++i) {
        SurfaceBytes s;
        s.on = data->surfaces[i].has_value();
        s.base = surfaces.of(froms[i]) - 1;
        if (s.on) s.values = *data->surfaces[i];
        p.surfaces.push_back(s);
    }
    p.touching = data->touching;
    p.events = data->events;
    p.contacts = data->contacts;
    for (const SurfaceEvent& e : data->surface_changes)
        p.surface_changes.push_back({e, surfaces.of(e.from), surfaces.of(e.to)});
    p.inside_words = data->inside_words;
    for (std::size_t i = 0; i < data->vehicles.size(); ++i) {
        const auto words = static_cast<std::ptrdiff_t>(data->inside_words);
        const auto at = data->inside.begin() + static_cast<std::ptrdiff_t>(i) * words;
        const detail::VehicleSnapshot& v = data->vehicles[i];
        CarExtraBytes extra{v.filter, v.user_data, std::vector<std::uint64_t>(at, at + words), {}};
        for (std::size_t k = 0; k < 4; ++k) {
            const TyreState& t = p.cars[i].v.state.tyres[k];
            extra.tyres[k] = {t.deflection_m, t.drive_torque_nm, t.brake_torque_nm};
        }
        p.car_extras.push_back(std::move(extra));
        p.flights.push_back({v.state.airborne, v.state.height_m, v.state.vertical_speed_mps, v.flight});
    }
    for (const detail::StaticAddition& a : w.static_additions) p.addition_filters.push_back(a.filter);
    const std::size_t level_triggers = w.level->triggers.size();
    if (data->triggers)
        p.added_triggers.assign(data->triggers->list.begin() + static_cast<std::ptrdiff_t>(level_triggers),
                                data->triggers->list.end());
    p.contact_ends = data->contact_ends;
    p.hits = data->hits;
    p.trigger_events = data->trigger_events;
    if (extension_size > 0) p.extension.assign(reinterpret_cast<const char*>(extension), extension_size);

    // The header with room for the size and checksum, filled in after the payload.
    // Written into the World's buffer of the last save (a fresh one of
    // 100 KB, zeroed, then freed by the caller, was page-faulted in anew at
    // every save: glibc gives a freed top of the heap back to the system).
    Writer out;
    {
        std::lock_guard<std::mutex> lock(w.definitions_mutex);
        out.bytes.swap(w.bytes_scratch);
    }
    std::size_t estimate = kHeaderSize + 4096 + 1100 * p.cars.size() + extension_size;
    for (const std::string& d : p.definitions) estimate += d.size() + 16;
    if (out.bytes.size() < estimate) out.bytes.resize(estimate);
    out.put(kMagic, 8);
    out.u32(kVersion);
    out.u32(0);  // flags: none yet
    out.u64(0);
    out.u64(0);
    io(out, p, kVersion);
    const std::size_t length = out.used() - kHeaderSize;
    Writer tail;
    tail.u64(length);
    tail.u64(payloadChecksum(out.bytes.data() + kHeaderSize, length));
    std::memcpy(out.bytes.data() + 16, tail.bytes.data(), 16);
    std::vector<std::uint8_t> result(out.bytes.begin(), out.bytes.begin() + static_cast<std::ptrdiff_t>(out.used()));
    std::lock_guard<std::mutex> lock(w.definitions_mutex);
    w.bytes_scratch = std::move(out.bytes);  // kept for the next save
    return result;
}

namespace {

/// The header checked and the payload's checksum matched: where the payload
/// is, how long, and which version wrote it.
struct CheckedBytes {
    const std::uint8_t* body = nullptr;
    std::uint64_t length = 0;
    std::uint32_t version = 0;
};

CheckedBytes checkHeader(const std::uint8_t* data, std::size_t size) {
    if (!data && size > 0) refuse("no data");
    if (size < kHeaderSize)
        refuse("truncated: " + std::to_string(size) + " bytes, the header alone is " + std::to_string(kHeaderSize));
    if (std::memcmp(data, kMagic, 8) != 0) refuse("not traction state bytes (the magic \"TRACSTAT\" is missing)");
    Reader head(data + 8, kHeaderSize - 8, kRestore);
    const std::uint32_t version = head.u32("version");
    if (version < kOldestVersion || version > kVersion)
        refuse("version " + std::to_string(version) + ", this build reads versions " + std::to_string(kOldestVersion) +
               " to " + std::to_string(kVersion));
    const std::uint32_t flags = head.u32("flags");
    if (flags != 0) refuse("unknown flags " + std::to_string(flags) + " (corrupted)");
    const std::uint64_t length = head.u64("payload size");
    const std::uint64_t checksum = head.u64("checksum");
    if (length > size - kHeaderSize)
        refuse("truncated: the header says " + std::to_string(length) + " bytes follow it, " +
               std::to_string(size - kHeaderSize) + " do");
    if (length < size - kHeaderSize)
        refuse(std::to_string(size - kHeaderSize - length) + " bytes after the end (the header says " +
               std::to_string(length) + " follow it)");
    const std::uint8_t* body = data + kHeaderSize;
    if (payloadChecksum(body, static_cast<std::size_t>(length)) != checksum) refuse("checksum mismatch: the bytes are corrupted");
    return {body, length, version};
}

}  // namespace

std::vector<std::uint8_t> World::stateBytesExtension(const std::uint8_t* data, std::size_t size) {
    const CheckedBytes c = checkHeader(data, size);
    if (c.version < 3) return {};
    Payload p;
    Reader all(c.body, static_cast<std::size_t>(c.length), kRestore);
    io(all, p, c.version);
    if (all.left() != 0) refuse(std::to_string(all.left()) + " bytes after the state (corrupted)");
    return std::vector<std::uint8_t>(p.extension.begin(), p.extension.end());
}

std::vector<World::StateBytesField> World::stateBytesFields(const std::uint8_t* data, std::size_t size) {
    const CheckedBytes c = checkHeader(data, size);
    Lister all(c.body, static_cast<std::size_t>(c.length), kRestore);
    all.note("version", std::to_string(c.version));  // the header's, not the payload's
    Payload p;
    io(all, p, c.version);
    if (all.left() != 0) refuse(std::to_string(all.left()) + " bytes after the state (corrupted)");
    return std::move(all.fields);
}

std::vector<World::StateBytesCar> World::stateBytesCars(const std::uint8_t* data, std::size_t size) const {
    const CheckedBytes c = checkHeader(data, size);
    Payload p;
    Reader all(c.body, static_cast<std::size_t>(c.length), kRestore);
    io(all, p, c.version);
    if (all.left() != 0) refuse(std::to_string(all.left()) + " bytes after the state (corrupted)");
    std::vector<std::shared_ptr<const VehicleDef>> defs;
    for (std::size_t i = 0; i < p.definitions.size(); ++i) defs.push_back(impl_->definitionRead(p.definitions[i], i));
    std::vector<StateBytesCar> out;
    for (const CarBytes& car : p.cars) {
        if (car.def >= defs.size()) refuse("car id " + std::to_string(car.v.id) + ": no definition " + std::to_string(car.def));
        out.push_back({car.v.id, defs[car.def]});
    }
    return out;
}

void World::restoreStateBytes(const std::uint8_t* data, std::size_t size) {
    impl_->notInHook(kRestore);
    Impl& w = *impl_;
    const CheckedBytes checked = checkHeader(data, size);
    const std::uint8_t* body = checked.body;
    const std::uint64_t length = checked.length;

    Payload p;
    Reader r(body, static_cast<std::size_t>(length), kRestore);
    // The level and the config first: bytes of another level are named as such.
    r.f(p.level_hash, "level hash");
    const auto* lg = dynamic_cast<const LevelGround*>(w.ground.get());
    if (!w.level || !lg) refuse("the World has no level (state bytes are a level's)");
    std::uint64_t mine = w.level_hash.load();
    if (mine == 0) {
        mine = fnv1a(saveLevelText(*w.level)) | 1;
        w.level_hash.store(mine);
    }
    if (p.level_hash != mine) refuse("the bytes are of another level (its content hash differs from this World's)");
    Reader all(body, static_cast<std::size_t>(length), kRestore);
    io(all, p, checked.version);
    if (all.left() != 0) refuse(std::to_string(all.left()) + " bytes after the state (corrupted)");
    // Version 5's tyre state into the cars (older bytes' tyres start undeflected).
    for (std::size_t i = 0; i < std::min(p.cars.size(), p.car_extras.size()); ++i)
        for (std::size_t k = 0; k < 4; ++k) {
            TyreState& t = p.cars[i].v.state.tyres[k];
            const CarExtraBytes::Tyre& x = p.car_extras[i].tyres[k];
            t.deflection_m = x.deflection_m, t.drive_torque_nm = x.drive_torque_nm, t.brake_torque_nm = x.brake_torque_nm;
        }
    if (p.tick_hz != w.config.tick_hz || p.velocity_iterations != w.config.velocity_iterations ||
        p.position_iterations != w.config.position_iterations || p.neutral_saves != w.config.neutral_saves)
        refuse("the bytes are of a World with another WorldConfig (tick rate, solver iterations or neutral_saves)");

    // The definitions, each read back and checked as addVehicle does.
    std::vector<std::shared_ptr<const VehicleDef>> defs;
    for (std::size_t i = 0; i < p.definitions.size(); ++i) defs.push_back(w.definitionRead(p.definitions[i], i));
    // Statics: the level's and the added ones (checked as the adding calls
    // do, on a scratch world), their tags from their order as the World gives them.
    const LevelDef& level = *w.level;
    std::uint32_t walls = 0, obstacles = 0;
    if (!p.additions.empty()) {
        auto scratch = std::make_unique<b2World>(b2Vec2(0.0f, 0.0f));  // ~100 KB: not on the stack
        b2BodyDef bd;
        b2Body* statics = scratch->CreateBody(&bd);
        for (detail::StaticAddition& a : p.additions) {
            if (a.kind == detail::StaticAddition::Kind::Wall) {
                if (a.points.size() > limits::kMaxWallPoints) refuse("a static wall of " + std::to_string(a.points.size()) + " points");
                a.body = {BodyKind::Wall, static_cast<std::uint32_t>(level.walls.size()) + walls++};
            } else {
                detail::checkPoint(kRestore, "static obstacle centre", a.center);
                if (a.kind == detail::StaticAddition::Kind::Box) {
                    detail::checkSize(kRestore, "static box size.x", a.size.x);
                    detail::checkSize(kRestore, "static box size.y", a.size.y);
                    detail::checkAngle(kRestore, "static box angle", a.angle_rad);
                } else {
                    detail::checkSize(kRestore, "static circle radius", a.radius);
                }
                a.body = {BodyKind::Obstacle, static_cast<std::uint32_t>(level.obstacles.size()) + obstacles++};
            }
            detail::addStatic(statics, a);  // a wall's own checks (std::invalid_argument)
        }
    }
    if (walls != p.walls_added || obstacles != p.obstacles_added) refuse("static additions do not add up (corrupted)");
    // Surfaces setSurface changed: on the level's surfaces, values it would take.
    const std::vector<SurfaceDef>& base = lg->surfaces();
    for (const SurfaceBytes& s : p.surfaces) {
        if (s.base >= base.size()) refuse("a changed surface of no level surface (" + std::to_string(s.base) + ")");
        if (!s.on) continue;
        LevelDef probe;
        probe.surfaces = level.surfaces;
        for (SurfaceDef& q : probe.surfaces)
            if (q.name == base[s.base].name) q = s.values, q.name = base[s.base].name;
        probe.default_surface = level.default_surface;
        probe.spawns.push_back({});
        const std::vector<LoadError> problems = levelProblems(probe, kRestore);
        if (!problems.empty()) refuse(std::string("a changed surface: ") + problems.front().what());
    }
    // Cars: ids rising and below the next one, definitions in the table,
    // bodies a Box2D world can take, gears the gearbox has.
    if (p.races.size() != p.cars.size()) refuse("cars and races differ in number (corrupted)");
    if (p.props.size() != w.props.size())
        refuse(std::to_string(p.props.size()) + " props, the level has " + std::to_string(w.props.size()));
    const std::size_t checkpoints = level.checkpoints.size();
    VehicleId last = 0;
    for (std::size_t i = 0; i < p.cars.size(); ++i) {
        CarBytes& c = p.cars[i];
        const std::string what = "car " + std::to_string(i);  // short: no allocation
        if (c.v.id <= last || c.v.id >= p.next_id) refuse(what + ": id " + std::to_string(c.v.id) + " out of order");
        last = c.v.id;
        if (c.def >= defs.size()) refuse(what + ": no definition " + std::to_string(c.def));
        c.v.def = defs[c.def];
        checkMotion(c.v.chassis, [&] { return what + " chassis"; });
        for (std::size_t k = 0; k < 4; ++k) {
            checkMotion(c.v.tyres[k], [&] { return what + " tyre " + std::to_string(k); });
            if (!finite(c.v.anchor_chassis[k]) || !finite(c.v.anchor_tyre[k]) || !std::isfinite(c.v.reference_angle[k]) ||
                !std::isfinite(c.v.lower[k]) || !std::isfinite(c.v.upper[k]) || !(c.v.lower[k] <= c.v.upper[k]))
                refuse(what + ": joint " + std::to_string(k) + " not finite or its limits crossed");
            if (std::fabs(c.v.anchor_chassis[k].x) > 100.0f || std::fabs(c.v.anchor_chassis[k].y) > 100.0f ||
                std::fabs(c.v.anchor_tyre[k].x) > 100.0f || std::fabs(c.v.anchor_tyre[k].y) > 100.0f)
                refuse(what + ": joint " + std::to_string(k) + " anchor beyond 100 m");
        }
        // Inputs as setInput leaves them; the drivetrain's carried values finite.
        const DriverInput& in = c.v.input;
        const auto within = [](double v, double lo, double hi) { return v >= lo && v <= hi; };  // false for NaN
        if (!within(in.throttle, 0, 1) || !within(in.brake, 0, 1) || !within(in.handbrake, 0, 1) ||
            !within(in.steer, -1, 1) || in.shift < -1 || in.shift > 1)
            refuse(what + ": an input out of its range");
        const physics::DrivetrainState& dt = c.v.drivetrain;
        if (!within(dt.rpm, -1e6, 1e6) || !within(dt.lockout_s, -1e6, 1e6) || !within(dt.shifting_s, -1e6, 1e6) ||
            dt.pending_shift < -1 || dt.pending_shift > 1)
            refuse(what + ": drivetrain state not finite or out of range");
        if (!finiteCar(c.v)) refuse(what + ": its state (speed, steering, tyres) not finite");
        const int gears = static_cast<int>(c.v.def->transmission.gears.size());
        if (c.v.drivetrain.gear < -1 || c.v.drivetrain.gear > gears || c.v.state.gear < -1 || c.v.state.gear > gears)
            refuse(what + ": gear " + std::to_string(c.v.drivetrain.gear) + " of " + std::to_string(gears));
        for (std::size_t k = 0; k < 4; ++k)
            if (c.v.state.tyres[k].region < -1 || c.v.state.tyres[k].region >= static_cast<int>(1u << 24))
                refuse(what + ": tyre region " + std::to_string(c.v.state.tyres[k].region));
        const RaceBytes& race = p.races[i];
        if (race.next_checkpoint < 0 || race.next_checkpoint >= static_cast<int>(std::max<std::size_t>(checkpoints, 1)) ||
            race.laps < 0)
            refuse(what + ": next checkpoint " + std::to_string(race.next_checkpoint) + " of " + std::to_string(checkpoints));
    }
    for (std::size_t i = 0; i < p.props.size(); ++i) {
        const PropBytes& q = p.props[i];
        checkMotion(q.motion, [&] { return "prop " + std::to_string(i); });
        if (!finite(q.good.p) || !std::isfinite(q.good.q.s) || !std::isfinite(q.good.q.c)) refuse("prop " + std::to_string(i) + ": not finite");
    }
    // Surface indices: the level's surfaces, or the changed values of one
    // the bytes list (every entry they list is made, on or off).
    const auto n_base = static_cast<std::uint32_t>(base.size());
    auto checkSurface = [&](std::uint32_t k, const char* what) {
        if (k <= n_base) return;
        if (k <= 2 * n_base)
            for (const SurfaceBytes& s : p.surfaces)
                if (s.base == k - 1 - n_base) return;
        refuse(std::string(what) + ": no surface " + std::to_string(k));
    };
    for (const CarBytes& c : p.cars)
        for (std::uint32_t k : c.surfaces) checkSurface(k, "tyre surface");
    for (const SurfaceEventBytes& e : p.surface_changes) {
        if (e.e.tyre < 0 || e.e.tyre > 3) refuse("a surface change of tyre " + std::to_string(e.e.tyre));
        checkSurface(e.from, "surface change");
        checkSurface(e.to, "surface change");
    }
    // Version 3's: filters, the triggers added (checked as addTrigger
    // checks them), which each car is in, the events of issue 31.
    const bool v3 = checked.version >= 3;
    const std::size_t level_triggers = level.triggers.size();
    const std::size_t triggers = level_triggers + p.added_triggers.size();
    const std::size_t words = (triggers + 63) / 64;
    if (v3) {
        if (p.car_extras.size() != p.cars.size()) refuse("cars and their filters differ in number (corrupted)");
        if (p.addition_filters.size() != p.additions.size())
            refuse("static additions and their filters differ in number (corrupted)");
        if (triggers > limits::kMaxTriggers) refuse(std::to_string(triggers) + " triggers");
        if (p.inside_words != words)
            refuse(std::to_string(p.inside_words) + " words of trigger bits a car for " + std::to_string(triggers) +
                   " triggers (corrupted)");
        for (std::size_t i = 0; i < p.car_extras.size(); ++i) {
            const CarExtraBytes& c = p.car_extras[i];
            if (c.filter.category == 0) refuse("car " + std::to_string(i) + ": a collision category of 0");
            for (std::size_t k = 0; k < words; ++k) {
                const std::size_t bits = std::min<std::size_t>(64, triggers - 64 * k);
                if (bits < 64 && (c.inside[k] >> bits) != 0)
                    refuse("car " + std::to_string(i) + ": in a trigger there is none of");
            }
        }
        for (const CollisionFilter& f : p.addition_filters)
            if (f.category == 0) refuse("a static addition of collision category 0");
        for (std::size_t i = 0; i < p.added_triggers.size(); ++i) {
            const LevelTrigger& t = p.added_triggers[i];
            for (std::size_t k = 0; k < level_triggers + i; ++k) {
                const LevelTrigger& other = k < level_triggers ? level.triggers[k] : p.added_triggers[k - level_triggers];
                if (other.name == t.name) refuse("two triggers named " + jsonio::quote(t.name));
            }
            LevelDef probe;
            probe.surfaces = builtinSurfaces();
            probe.spawns.push_back({});
            probe.triggers.push_back(t);
            const std::vector<LoadError> problems = levelProblems(probe, kRestore);
            if (!problems.empty()) refuse(std::string("a trigger added: ") + problems.front().what());
        }
        for (const TriggerEvent& e : p.trigger_events)
            if (e.trigger < 0 || static_cast<std::size_t>(e.trigger) >= triggers)
                refuse("a trigger event of trigger " + std::to_string(e.trigger));
    }
    // Version 4's: each car's flight, within what a flight can be (a ramp
    // under it of the level's ramps; no height on the ground; a landing's
    // spike no longer than limits allow a vehicle's landing_s).
    const bool v4 = checked.version >= 4;
    if (v4) {
        if (p.flights.size() != p.cars.size()) refuse("cars and their flights differ in number (corrupted)");
        for (std::size_t i = 0; i < p.flights.size(); ++i) {
            const FlightBytes& c = p.flights[i];
            const detail::Flight& f = c.flight;
            const bool ramp = f.ramp_region == -1 ||
                              (f.ramp_region >= 0 && static_cast<std::size_t>(f.ramp_region) < level.regions.size() &&
                               level.regions[static_cast<std::size_t>(f.ramp_region)].has_ramp);
            if (!ramp) refuse("car " + std::to_string(i) + ": on a ramp of region " + std::to_string(f.ramp_region) + ", which is none");
            if (!(c.height_m >= 0.0 && c.height_m <= 1e4) || !(std::fabs(c.vertical_speed_mps) <= 1e4) ||
                !(f.landing_load_n >= 0.0 && f.landing_load_n < 1e12) ||
                !(f.landing_left_s >= 0.0 && f.landing_left_s <= 2.0) || (!c.airborne && c.height_m != 0.0))
                refuse("car " + std::to_string(i) + ": its flight is out of range (corrupted)");
        }
    }

    // Everything checked: the World changes from here on. Its surfaces as
    // the bytes have them (entries the bytes lack are turned off), then the
    // snapshot restoreState would restore.
    for (const SurfaceDef& s : base) w.tuned.reset(&s);
    for (const SurfaceBytes& s : p.surfaces) {
        // An entry off in the bytes is made too (tyres of the last tick may
        // still point at it), with the level's values, and turned off.
        SurfaceDef v = s.on ? s.values : base[s.base];
        v.name = base[s.base].name;
        w.tuned.set(&base[s.base], v);
        if (!s.on) w.tuned.reset(&base[s.base]);
    }
    const SurfaceIndex index{&base, &w.tuned};
    WorldSnapshot::Data d;
    d.world_serial = w.serial;
    d.tick = p.tick;
    d.next_id = p.next_id;
    d.vehicles.reserve(p.cars.size());
    d.races.reserve(p.cars.size());
    for (std::size_t i = 0; i < p.cars.size(); ++i) {
        CarBytes& c = p.cars[i];
        for (std::size_t k = 0; k < 4; ++k) c.v.state.tyres[k].surface = index.at(c.surfaces[k], w.tuned, "tyre surface");
        d.vehicles.push_back(std::move(c.v));
        const RaceBytes& rb = p.races[i];
        // (Where it was added is not in the bytes: a restored World's cars
        // start where the bytes put them, as its tapes start empty.)
        detail::RaceRuntime race{CheckpointTracker(w.checkpoints), rb.progress, rb.last_position, TapeRecorder{},
                                 rb.previous, rb.previous};
        race.tracker.restore(rb.next_checkpoint, rb.laps);
        d.races.push_back(std::move(race));
    }
    for (const PropBytes& q : p.props) {
        d.props.push_back(q.motion);
        d.props_held.emplace_back(q.held, q.good);
        d.props_previous.push_back(q.previous);
    }
    d.static_additions = p.additions.size();
    d.walls_added = p.walls_added;
    d.obstacles_added = p.obstacles_added;
    d.surfaces = w.tuned.save();
    d.touching = p.touching;
    d.events = p.events;
    d.contacts = p.contacts;
    for (const SurfaceEventBytes& e : p.surface_changes) {
        SurfaceEvent s = e.e;
        s.from = index.at(e.from, w.tuned, "surface change");
        s.to = index.at(e.to, w.tuned, "surface change");
        d.surface_changes.push_back(s);
    }
    d.recording = p.recording;
    // The level's triggers and those the bytes added; which each car is in
    // (version 2 bytes: none until its first step).
    if (p.added_triggers.empty() && w.triggers->list.size() == level_triggers) {
        d.triggers = w.triggers;
    } else {
        auto set = std::make_shared<detail::TriggerSet>();
        set->list = level.triggers;
        set->list.insert(set->list.end(), p.added_triggers.begin(), p.added_triggers.end());
        for (const LevelTrigger& t : set->list) set->bounds.push_back(shapeBounds(t.shape));
        d.triggers = std::move(set);
    }
    d.inside_words = words;
    d.inside.assign(p.cars.size() * words, 0);
    if (v3) {
        for (std::size_t i = 0; i < p.cars.size(); ++i) {
            d.vehicles[i].filter = p.car_extras[i].filter;
            d.vehicles[i].user_data = p.car_extras[i].user_data;
            std::copy(p.car_extras[i].inside.begin(), p.car_extras[i].inside.end(), d.inside.begin() + static_cast<std::ptrdiff_t>(i * words));
        }
        for (std::size_t i = 0; i < p.additions.size(); ++i) p.additions[i].filter = p.addition_filters[i];
        d.contact_ends = std::move(p.contact_ends);
        d.hits = std::move(p.hits);
        d.trigger_events = std::move(p.trigger_events);
    }
    for (std::size_t i = 0; v4 && i < p.cars.size(); ++i) {
        VehicleState& st = d.vehicles[i].state;
        st.airborne = p.flights[i].airborne;
        st.height_m = p.flights[i].height_m;
        st.vertical_speed_mps = p.flights[i].vertical_speed_mps;
        d.vehicles[i].flight = p.flights[i].flight;
    }
    w.setStaticAdditions(std::move(p.additions));
    w.rebuild(d, false);
    w.just_rebuilt = true;
}

}  // namespace traction
