// World::stateHash: FNV-1a over the exact bits of every moving thing, in a
// fixed order. Floats and doubles are hashed as their bit patterns, so a
// difference in the last bit shows (that is the point: replays must match bit
// for bit). Kept apart from world.cpp because it must list every piece of
// state: a field added to the vehicle's state belongs here too.
#include <box2d/box2d.h>

#include <cstring>

#include "traction/world.hpp"
#include "vehicle_runtime.hpp"
#include "world_impl.hpp"

namespace traction {

namespace {

class Fnv1a {
public:
    void bytes(const void* p, std::size_t n) {
        const auto* b = static_cast<const unsigned char*>(p);
        for (std::size_t i = 0; i < n; ++i) h_ = (h_ ^ b[i]) * 0x100000001b3ull;
    }
    template <class T>
    void value(T v) {
        bytes(&v, sizeof v);
    }
    void body(const b2Body* b) {
        const b2Transform& t = b->GetTransform();
        value(t.p.x), value(t.p.y), value(t.q.s), value(t.q.c);
        value(b->GetLinearVelocity().x), value(b->GetLinearVelocity().y);
        value(b->GetAngularVelocity());
        value(b->IsAwake());
    }
    std::uint64_t get() const { return h_; }

private:
    std::uint64_t h_ = 0xcbf29ce484222325ull;
};

/// Whether the car flies, or is on a ramp, or lands: what a level without
/// ramps never has.
bool s_air(const detail::VehicleRuntime& v) {
    return v.state.airborne || !(v.flight == detail::Flight{});
}

}  // namespace

std::uint64_t World::stateHash() const {
    const Impl& w = *impl_;
    Fnv1a h;
    h.value(w.tick);
    h.value(static_cast<std::uint64_t>(w.vehicles.size()));
    for (std::size_t i = 0; i < w.vehicles.size(); ++i) {
        const detail::VehicleRuntime& v = *w.vehicles[i];
        h.value(v.id);
        h.body(v.chassis);
        for (const b2Body* t : v.tyres) h.body(t);
        const auto& d = v.drivetrain;
        h.value(d.gear), h.value(d.rpm), h.value(d.lockout_s), h.value(d.clutch_slipping),
            h.value(d.shifts), h.value(d.pending_shift), h.value(d.shifting_s), h.value(d.limited);
        const VehicleState& s = v.state;
        h.value(s.steer_rad), h.value(s.local_accel.x), h.value(s.local_accel.y);
        for (const TyreState& t : s.tyres) {
            h.value(t.spin_rad_s), h.value(t.deflection_m.x), h.value(t.deflection_m.y), h.value(t.load_n);
            h.value(t.force_n.x), h.value(t.force_n.y), h.value(t.region);
        }
        // A filter other than a car's own changes what it touches: hashed,
        // but only then, so that runs without filters keep their hashes.
        if (v.filter != CollisionFilter{kCategoryVehicle, kMaskAll}) h.value(v.filter.category), h.value(v.filter.mask);
        // A flight (or a ramp under it, or a landing's spike) likewise: only then.
        if (s_air(v)) {
            h.value(v.state.airborne), h.value(v.state.height_m), h.value(v.state.vertical_speed_mps);
            h.value(v.flight.ramp_region), h.value(v.flight.landing_load_n), h.value(v.flight.landing_left_s);
        }
        const RaceProgress& r = w.races[i]->progress;
        h.value(r.next_checkpoint), h.value(r.laps), h.value(r.lap_start_tick);
    }
    for (const auto& p : w.props) h.body(p.body);
    return h.get();
}

}  // namespace traction
