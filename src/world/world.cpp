#include "b2_convert.hpp"
#include "traction/world.hpp"

#include <box2d/box2d.h>

#include <algorithm>
#include <cfloat>
#include <cstdlib>
#include <new>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "traction/level_checkpoints.hpp"
#include "traction/level_ground.hpp"
#include "traction/physics/constants.hpp"
#include "traction/physics/flight.hpp"
#include "traction/physics/resistance.hpp"
#include "traction/vehicle_io.hpp"
#include "body_tags.hpp"
#include "level_bodies.hpp"
#include "static_pairing.hpp"
#include "traction/level_io.hpp"
#include "vehicle_runtime.hpp"
#include "world_checks.hpp"
#include "world_impl.hpp"

// Box2D 2.4 takes all its memory through b2Alloc_Default (malloc) and never
// looks at what it gets: out of memory (an address-space limit, a pile of
// shapes), it wrote through a null pointer and the process died of SIGSEGV
// (b2BroadPhase::QueryCallback, issue 37). Debian's libbox2d calls it
// through its procedure linkage table, so this definition, in every program
// and module the World is linked into, takes the library's place (as a
// program's malloc takes libc's): a failed allocation throws
// std::bad_alloc, which the tools report naming their input (exit 2) and
// Python as MemoryError. (libtraction_c.so exports only the C API, so there
// the library's own stays.) The World that threw is left half-changed by
// Box2D: an embedder drops it.
// Visible by default also where the rest is hidden (the Python module), so
// the dynamic linker binds libbox2d's calls here.
#define TRACTION_BOX2D_ALLOCATOR __attribute__((visibility("default")))
TRACTION_BOX2D_ALLOCATOR void* b2Alloc_Default(int32 size) {
    void* p = std::malloc(static_cast<std::size_t>(size));
    if (!p && size != 0) throw std::bad_alloc();
    return p;
}

TRACTION_BOX2D_ALLOCATOR void b2Free_Default(void* mem) { std::free(mem); }

namespace traction {

using detail::VehicleRuntime;
using detail::toB2;

namespace {

Vec2 fromB2v(b2Vec2 v) { return {v.x, v.y}; }

// Contacts the game hears of: a vehicle or a prop on one side. The vehicle
// (else the prop) is put first.
bool order(BodyRef& a, BodyRef& b) {
    auto rank = [](BodyKind k) { return k == BodyKind::Vehicle ? 0 : k == BodyKind::Prop ? 1 : 2; };
    if (rank(b.kind) < rank(a.kind)) std::swap(a, b);
    return rank(a.kind) < 2;
}

}  // namespace

namespace {
/// Our pair for a Box2D contact (vehicle, else prop, first), if we report it.
std::optional<detail::TouchingPair> pairOf(b2Contact* contact, bool* flipped = nullptr) {
    auto a = detail::untag(contact->GetFixtureA()->GetUserData().pointer);
    auto b = detail::untag(contact->GetFixtureB()->GetUserData().pointer);
    if (!a || !b) return std::nullopt;
    BodyRef ra = *a, rb = *b;
    if (!order(ra, rb)) return std::nullopt;
    if (flipped) *flipped = !(ra == *a && rb == *b);  // b came first in Box2D's pair
    return detail::TouchingPair{ra, rb};
}

template <class V, class K>
auto findPair(V& v, const K& key) {
    return std::find_if(v.begin(), v.end(), [&](const auto& e) { return e.first == key; });
}
}  // namespace

void World::Impl::BeginContact(b2Contact* contact) {
    bool flipped = false;
    const auto pair = pairOf(contact, &flipped);
    if (!pair) return;
    // A pair touches through one Box2D contact per fixture pair (a chain
    // has one fixture an edge): only the first makes it an impact; the
    // others add their impulse to this tick's event if there is one.
    auto t = findPair(touching, *pair);
    if (t != touching.end()) {
        ++t->second;
        for (std::size_t i = 0; i < contacts.size(); ++i)
            if (contacts[i].a == pair->first && contacts[i].b == pair->second) {
                contact_of.emplace_back(contact, i);
                break;
            }
        return;
    }
    touching.emplace_back(*pair, 1);
    // Touching when the Box2D world was rebuilt: not news.
    auto st = std::find(still_touching.begin(), still_touching.end(), *pair);
    if (st != still_touching.end()) {
        still_touching.erase(st);
        return;
    }
    b2WorldManifold wm;
    contact->GetWorldManifold(&wm);
    const int n = contact->GetManifold()->pointCount;
    b2Vec2 p = wm.points[0];
    if (n == 2) p = 0.5f * (wm.points[0] + wm.points[1]);
    // Box2D's normal points from fixture A to B; ours from a to b.
    const b2Vec2 normal = flipped ? -wm.normal : wm.normal;
    const b2Body* body_a = (flipped ? contact->GetFixtureB() : contact->GetFixtureA())->GetBody();
    const b2Body* body_b = (flipped ? contact->GetFixtureA() : contact->GetFixtureB())->GetBody();
    const b2Vec2 rel = body_b->GetLinearVelocityFromWorldPoint(p) - body_a->GetLinearVelocityFromWorldPoint(p);
    ContactEvent e;
    e.tick = tick + 1;
    e.a = pair->first;
    e.b = pair->second;
    e.point = fromB2v(p);
    e.normal = fromB2v(normal);
    e.approach_speed_mps = std::max(0.0, -static_cast<double>(b2Dot(rel, normal)));
    contacts.push_back(e);
    contact_of.emplace_back(contact, contacts.size() - 1);
}

void World::Impl::EndContact(b2Contact* contact) {
    const auto pair = pairOf(contact);
    if (!pair) return;
    auto t = findPair(touching, *pair);
    if (t == touching.end() || --t->second > 0) return;
    touching.erase(t);
    // The pair's last Box2D contact: it parted (in a step: a car removed
    // between steps is gone, and one rebuilt by setVehicleDefinition begins
    // again at once, as still_touching says).
    if (stepping && std::find(still_touching.begin(), still_touching.end(), *pair) == still_touching.end())
        contact_ends.push_back({tick + 1, pair->first, pair->second});
}

void World::Impl::PreSolve(b2Contact* contact, const b2Manifold*) {
    bool flipped = false;
    const auto pair = pairOf(contact, &flipped);
    if (!pair) return;
    // The fastest closing point of the contact before the solver acts (the
    // bodies' velocities as the last step left them).
    b2WorldManifold wm;
    contact->GetWorldManifold(&wm);
    const b2Body* body_a = (flipped ? contact->GetFixtureB() : contact->GetFixtureA())->GetBody();
    const b2Body* body_b = (flipped ? contact->GetFixtureA() : contact->GetFixtureB())->GetBody();
    const b2Vec2 normal = flipped ? -wm.normal : wm.normal;
    const int n = contact->GetManifold()->pointCount;
    double best = -1.0;
    b2Vec2 at(0.0f, 0.0f);
    for (int k = 0; k < n; ++k) {
        const b2Vec2 rel = body_b->GetLinearVelocityFromWorldPoint(wm.points[k]) -
                           body_a->GetLinearVelocityFromWorldPoint(wm.points[k]);
        const double approach = -static_cast<double>(b2Dot(rel, normal));
        if (approach > best) best = approach, at = wm.points[k];
    }
    if (!(best >= config.hit_speed_mps) || best <= 0.0) return;
    // One hit a pair a tick (a wall's chain touches through an edge each;
    // a continuous-collision sub-step asks again): its fastest point.
    std::size_t i = 0;
    while (i < hits.size() && !(hits[i].a == pair->first && hits[i].b == pair->second)) ++i;
    if (i == hits.size()) {
        ContactEvent e;
        e.tick = tick + 1;
        e.a = pair->first;
        e.b = pair->second;
        hits.push_back(e);
    }
    ContactEvent& e = hits[i];
    if (best > e.approach_speed_mps) {
        e.approach_speed_mps = best;
        e.point = fromB2v(at);
        e.normal = fromB2v(normal);
    }
    for (const auto& h : hit_of)
        if (h.first == contact) return;
    hit_of.emplace_back(contact, i);
}

void World::Impl::PostSolve(b2Contact* contact, const b2ContactImpulse* impulse) {
    // Only the contacts that began in this step, and those of its hits (a
    // few): short searches. Every solve of the tick adds (a
    // continuous-collision sub-step too).
    double sum = -1.0;
    auto impulseSum = [&] {
        if (sum < 0.0) {
            sum = 0.0;
            for (int k = 0; k < impulse->count; ++k) sum += impulse->normalImpulses[k];
        }
        return sum;
    };
    for (const auto& [c, i] : contact_of)
        if (c == contact) {
            contacts[i].impulse_ns += impulseSum();
            break;
        }
    for (const auto& [c, i] : hit_of)
        if (c == contact) {
            hits[i].impulse_ns += impulseSum();
            break;
        }
}

double World::Impl::heightOf(const BodyRef& r) const {
    if (!level) return 0.0;
    switch (r.kind) {
        case BodyKind::Wall: return r.id < level->walls.size() ? level->walls[r.id].height_m : 0.0;
        case BodyKind::Obstacle: return r.id < level->obstacles.size() ? level->obstacles[r.id].height_m : 0.0;
        case BodyKind::Prop: return r.id < prop_obstacle.size() ? level->obstacles[prop_obstacle[r.id]].height_m : 0.0;
        case BodyKind::Vehicle: break;
    }
    return 0.0;
}

namespace {
/// The least rising speed off a ramp that is a flight, m/s: a car rolling
/// off slower would rise under 1.3 cm (vz²/2g).
constexpr double kMinLaunchSpeed = 0.5;
}  // namespace

bool World::Impl::HeightFilter::ShouldCollide(b2Fixture* a, b2Fixture* b) {
    if (!b2ContactFilter::ShouldCollide(a, b)) return false;
    const auto ra = detail::untag(a->GetUserData().pointer), rb = detail::untag(b->GetUserData().pointer);
    if (!ra || !rb) return true;
    // A body's span of heights: a car's from its height in the air up by
    // its body's; a static's from the ground (0: no top).
    struct Span {
        double low = 0.0, high = 0.0;  // high 0: unbounded
    };
    auto span = [&](const BodyRef& r) {
        if (r.kind != BodyKind::Vehicle) return Span{0.0, world->heightOf(r)};
        const auto i = world->tryIndexOf(r.id);
        if (!i) return Span{};
        const VehicleRuntime& v = *world->vehicles[*i];
        return Span{v.state.height_m, v.state.height_m + v.def->body.height_m};
    };
    const Span x = span(*ra), y = span(*rb);
    if (x.low == 0.0 && y.low == 0.0) return true;  // both on the ground: as Box2D has it
    const bool x_below_y_top = y.high == 0.0 || x.low < y.high;
    const bool y_below_x_top = x.high == 0.0 || y.low < x.high;
    return x_below_y_top && y_below_x_top;
}

void World::Impl::stageFlight(VehicleRuntime& v) {
    detail::Flight& f = v.flight;
    VehicleState& s = v.state;
    if (f.landing_left_s > 0.0) {
        f.landing_left_s -= dt;
        if (f.landing_left_s <= 0.0) f.landing_left_s = 0.0, f.landing_load_n = 0.0;
    }
    if (s.airborne) {
        const physics::FlightStep next = physics::flightStep(s.height_m, s.vertical_speed_mps, dt);
        if (next.height_m > 0.0) {
            s.height_m = next.height_m;
            s.vertical_speed_mps = next.vertical_speed_mps;
        } else {
            // Down: the suspension takes the impact's momentum over its landing time.
            f.landing_load_n = physics::landingLoad(v.def->body.mass_kg, -next.vertical_speed_mps, v.def->body.landing_s);
            f.landing_left_s = v.def->body.landing_s;
            s.airborne = false;
            s.height_m = s.vertical_speed_mps = 0.0;
        }
        v.refilter();  // its height changed what it may touch
        return;
    }
    if (ramp_regions.empty()) return;
    // The ramp region its centre is on now (the topmost region there).
    const int region = sampling().sample(s.position).region;
    const int on = region >= 0 && static_cast<std::size_t>(region) < ramp_regions.size() &&
                           ramp_regions[static_cast<std::size_t>(region)]
                       ? region
                       : -1;
    if (f.ramp_region >= 0 && on != f.ramp_region) {
        // Off the ramp it was on: over its lip when moving its way up.
        const LevelRamp& ramp = level->regions[static_cast<std::size_t>(f.ramp_region)].ramp;
        const Vec2 up = directionFromDegrees(ramp.heading_deg);
        const double vz = physics::launchVerticalSpeed(s.velocity.x * up.x + s.velocity.y * up.y,
                                                       physics::degToRad(ramp.angle_deg));
        if (vz >= kMinLaunchSpeed) {
            s.airborne = true;
            s.height_m = 0.0;
            s.vertical_speed_mps = vz;
            for (TyreState& t : s.tyres) t.surface = nullptr, t.region = -1;  // no wheel on any ground now
            f.ramp_region = -1;
            v.refilter();
            return;
        }
    }
    f.ramp_region = on;
}

bool World::Impl::exists(const BodyRef& r) const {
    const std::size_t level_walls = level ? level->walls.size() : 0, level_obstacles = level ? level->obstacles.size() : 0;
    switch (r.kind) {
        case BodyKind::Vehicle: return tryIndexOf(r.id).has_value();
        case BodyKind::Wall: return r.id < level_walls + walls_added;
        case BodyKind::Obstacle: {
            if (r.id >= level_obstacles + obstacles_added) return false;
            // A level obstacle with mass is a prop, not an obstacle.
            return r.id >= level_obstacles || !(level->obstacles[r.id].mass_kg > 0.0);
        }
        case BodyKind::Prop: return r.id < props.size();
    }
    return false;
}

void World::Impl::endPartedPairs() {
    // Pairs from the last rebuild that Box2D has looked at in this step
    // (one of the bodies awake) were found again or have parted; a pair
    // asleep waits until it wakes. One whose car has gone ended with it.
    if (still_touching.empty()) return;
    std::size_t kept = 0;
    for (std::size_t i = 0; i < still_touching.size(); ++i) {
        const detail::TouchingPair& p = still_touching[i];
        if (mayTouch(p.first) && mayTouch(p.second)) {
            still_touching[kept++] = p;
            continue;
        }
        if (exists(p.first) && exists(p.second)) contact_ends.push_back({tick + 1, p.first, p.second});
    }
    still_touching.resize(kept);
}

void World::Impl::stepTriggers() {
    const detail::TriggerSet& set = *triggers;
    for (std::size_t i = 0; i < vehicles.size(); ++i) {
        const Vec2 p = vehicles[i]->state.position;
        for (std::size_t k = 0; k < set.list.size(); ++k) {
            const bool now = set.bounds[k].contains(p) && pointInShape(set.list[k].shape, p);
            if (now == insideBit(i, k)) continue;
            inside[i * inside_words + k / 64] ^= std::uint64_t{1} << (k % 64);
            TriggerEvent e;
            e.kind = now ? TriggerEvent::Kind::Enter : TriggerEvent::Kind::Leave;
            e.tick = tick;
            e.trigger = static_cast<int>(k);
            e.vehicle = vehicles[i]->id;
            trigger_events.push_back(e);
        }
    }
}

void World::Impl::widenInside(std::size_t count) {
    const std::size_t words = (count + 63) / 64;
    if (words <= inside_words) return;
    std::vector<std::uint64_t> wider(vehicles.size() * words, 0);
    for (std::size_t i = 0; i < vehicles.size(); ++i)
        for (std::size_t k = 0; k < inside_words; ++k) wider[i * words + k] = inside[i * inside_words + k];
    inside = std::move(wider);
    inside_words = words;
}

bool World::Impl::mayTouch(const BodyRef& r) const {
    // Whether Box2D could leave a contact of this body unexamined in a step:
    // only while it sleeps (a static body never moves into anything).
    if (r.kind == BodyKind::Vehicle) {
        const auto i = tryIndexOf(r.id);
        return i && vehicles[*i]->chassis->IsEnabled() && !vehicles[*i]->chassis->IsAwake();
    }
    if (r.kind == BodyKind::Prop)
        return r.id < props.size() && props[r.id].body->IsEnabled() && !props[r.id].body->IsAwake();
    return true;
}

void World::Impl::stepProps() {
    // Props slide on the ground: Coulomb friction μ·m·g against their
    // velocity, never more than stops them this tick (decision 1's rule), as
    // the impulse of the tick (Box2D may take the tick in several steps).
    for (const detail::PropBody& p : props) {
        b2Body* b = p.body;
        if (p.held || !b->IsAwake()) continue;
        const double m = b->GetMass();
        const b2Vec2 v = b->GetLinearVelocity();
        const double speed = std::sqrt(double(v.x) * v.x + double(v.y) * v.y);
        if (speed > 0.0) {
            const double f = std::min(p.ground_friction * m * physics::kGravity, m * speed / dt);
            b->ApplyLinearImpulseToCenter(toB2(Vec2{-v.x / speed * f * dt, -v.y / speed * f * dt}), false);
        }
        // Spin slows the same way, as if the friction acted at the radius of gyration.
        const double w = b->GetAngularVelocity();
        if (w != 0.0) {
            const double inertia = b->GetInertia();
            const double k = std::sqrt(inertia / m);
            const double t = std::min(p.ground_friction * m * physics::kGravity * k,
                                      inertia * std::fabs(w) / dt);
            b->ApplyAngularImpulse(static_cast<float>(-std::copysign(t, w) * dt), false);
        }
    }
}

void World::Impl::stepRaces() {
    if (!level) return;
    for (std::size_t i = 0; i < vehicles.size(); ++i) {
        Race& r = *races[i];
        const Vec2 now = vehicles[i]->state.position;
        if (auto e = r.tracker.update(r.last_position, now)) {
            WorldEvent ev;
            ev.kind = e->lap_completed ? WorldEvent::Kind::Lap : WorldEvent::Kind::Checkpoint;
            ev.tick = tick;
            ev.vehicle = vehicles[i]->id;
            ev.checkpoint = e->checkpoint;
            ev.laps = e->laps;
            events.push_back(ev);
            r.progress.laps = e->laps;
            if (e->lap_completed) r.progress.lap_start_tick = tick;
        }
        r.progress.next_checkpoint = r.tracker.nextCheckpoint();
        r.last_position = now;
    }
}

World::World(std::shared_ptr<const Ground> ground, WorldConfig config)
    : impl_(std::make_unique<Impl>(std::move(ground), config)) {}

World::World(std::shared_ptr<const LevelDef> level, WorldConfig config)
    : impl_(std::make_unique<Impl>(
          level ? std::make_shared<const LevelGround>(*level) : nullptr, config)) {
    impl_->level = std::move(level);
    const LevelDef& lv = *impl_->level;
    impl_->checkpoints = std::make_shared<const std::vector<LevelCheckpoint>>(lv.checkpoints);
    impl_->props = detail::addLevelBodies(*impl_->box2d, impl_->statics, lv, &impl_->copies);
    impl_->refreshPieces();
    for (std::uint32_t i = 0; i < lv.obstacles.size(); ++i)
        if (lv.obstacles[i].mass_kg > 0.0) impl_->prop_obstacle.push_back(i);
    bool ramps = false;
    for (const LevelRegion& r : lv.regions) ramps = ramps || r.has_ramp;
    if (ramps)
        for (const LevelRegion& r : lv.regions) impl_->ramp_regions.push_back(r.has_ramp);
    if (!lv.triggers.empty()) {
        auto set = std::make_shared<detail::TriggerSet>();
        set->list = lv.triggers;
        for (const LevelTrigger& t : lv.triggers) set->bounds.push_back(shapeBounds(t.shape));
        impl_->triggers = std::move(set);
        impl_->widenInside(lv.triggers.size());
    }
}

Pose World::spawnPose(int index) const {
    const LevelDef* lv = level();
    if (!lv || index < 0 || index >= static_cast<int>(lv->spawns.size()))
        throw std::out_of_range("World: no spawn " + std::to_string(index));
    const LevelSpawn& s = lv->spawns[static_cast<std::size_t>(index)];
    return Pose{s.position, physics::degToRad(s.heading_deg)};
}

const LevelDef* World::level() const { return impl_->level.get(); }

const std::vector<WorldEvent>& World::events() const { return impl_->events; }

const RaceProgress& World::progress(VehicleId id) const {
    return impl_->races[impl_->indexOf(id)]->progress;
}

std::vector<World::PropState> World::props() const {
    std::vector<PropState> out;
    out.reserve(impl_->props.size());
    for (const auto& p : impl_->props) {
        const b2Body* b = p.body;
        out.push_back({{b->GetPosition().x, b->GetPosition().y}, b->GetAngle(),
                       {b->GetLinearVelocity().x, b->GetLinearVelocity().y}, b->GetAngularVelocity(),
                       Pose{{p.previous.p.x, p.previous.p.y}, p.previous.q.GetAngle()}});
    }
    return out;
}

World::~World() {
    impl_->vehicles.clear();  // destroy their bodies before the b2World goes
}

namespace {
void checkPose(const std::string& call, Pose p) {
    detail::checkPoint(call, "position", p.position);
    detail::checkAngle(call, "heading_rad", p.heading_rad);
}
}  // namespace

namespace {
// "wall id 3 and 2 more": what is in a car's way, by the ids BodyRef has.
std::string describeBodies(const std::vector<BodyRef>& bodies) {
    const BodyRef& b = bodies.front();
    static const char* const kinds[] = {"vehicle", "wall", "obstacle", "prop"};
    return std::string(kinds[static_cast<int>(b.kind)]) + " id " + std::to_string(b.id) +
           (bodies.size() > 1 ? " and " + std::to_string(bodies.size() - 1) + " more" : "");
}
}  // namespace

VehicleId World::addVehicle(std::shared_ptr<const VehicleDef> def, Pose spawn, Placement placement) {
    impl_->notInHook("World::addVehicle");
    if (!def) throw std::invalid_argument("World::addVehicle: definition must not be null");
    validateVehicle(*def, "vehicle " + jsonio::quote(def->name));
    checkPose("World::addVehicle", spawn);
    if (placement != Placement::Overlap) {
        const std::vector<BodyRef> in_the_way = overlapsAt(*def, spawn);
        if (!in_the_way.empty()) {
            const std::optional<Pose> free = placement == Placement::Nearest ? nearestFreePose(*def, spawn) : std::nullopt;
            if (!free)
                throw std::invalid_argument(
                    "World::addVehicle: a " + jsonio::quote(def->name) + " (" + jsonio::formatNumber(def->body.length_m) +
                    " x " + jsonio::formatNumber(def->body.width_m) + " m) does not fit at (" +
                    jsonio::formatNumber(spawn.position.x) + ", " + jsonio::formatNumber(spawn.position.y) +
                    "): it overlaps " + describeBodies(in_the_way) +
                    (placement == Placement::Nearest ? ", and there is no free place within " +
                                                           jsonio::formatNumber(kPlacementSearch_m) + " m this side of the walls"
                                                     : ""));
            spawn = *free;
        }
    }
    // Ids only grow (a removed car's is never given again): the last one
    // would wrap to 0, "no car", and then to ids in use.
    if (impl_->next_id == std::numeric_limits<VehicleId>::max())
        throw std::length_error("World::addVehicle: every vehicle id (1 to 4294967294) has been given");
    const VehicleId id = impl_->next_id++;
    impl_->vehicles.push_back(
        std::make_unique<VehicleRuntime>(id, *impl_->box2d, std::move(def), spawn));
    VehicleRuntime& v = *impl_->vehicles.back();
    // The surfaces under the tyres are known before the first tick (a HUD's
    // first frame); each step samples them again first.
    v.stageSurfaces(impl_->sampling());
    impl_->races.push_back(std::make_unique<Impl::Race>(Impl::Race{
        CheckpointTracker(impl_->checkpoints),
        RaceProgress{}, v.state.position, TapeRecorder{}, Pose{v.state.position, v.state.heading_rad}, spawn}));
    impl_->inside.resize(impl_->inside.size() + impl_->inside_words, 0);  // in no trigger until its first step
    impl_->log(WorldCommand::Kind::AddVehicle, [&](WorldCommand& c) {
        c.car = id;
        c.def = v.def;
        c.pose = spawn;
    });
    return id;
}

bool World::removeVehicle(VehicleId id) {
    impl_->notInHook("World::removeVehicle");
    const auto i = impl_->tryIndexOf(id);
    if (!i) return false;
    impl_->log(WorldCommand::Kind::RemoveVehicle, [&](WorldCommand& c) {
        c.car = id;
        c.tape = impl_->races[*i]->recorder.tape();
        c.def = impl_->vehicles[*i]->def;        // what it was (a car added before recording began)
        c.pose = impl_->races[*i]->added_pose;  // and where it was added
    });
    impl_->races.erase(impl_->races.begin() + static_cast<std::ptrdiff_t>(*i));
    const auto words = static_cast<std::ptrdiff_t>(impl_->inside_words);
    impl_->inside.erase(impl_->inside.begin() + static_cast<std::ptrdiff_t>(*i) * words,
                        impl_->inside.begin() + static_cast<std::ptrdiff_t>(*i + 1) * words);
    impl_->vehicles.erase(impl_->vehicles.begin() + static_cast<std::ptrdiff_t>(*i));
    return true;
}

std::vector<VehicleId> World::vehicles() const {
    std::vector<VehicleId> ids;
    ids.reserve(impl_->vehicles.size());
    for (const auto& v : impl_->vehicles) ids.push_back(v->id);
    return ids;
}

const std::vector<AddedStatic>& World::addedStatics() const { return impl_->static_additions; }

bool operator==(const AddedStatic& a, const AddedStatic& b) {
    return a.kind == b.kind && a.points == b.points && a.loop == b.loop && a.center == b.center && a.size == b.size &&
           a.angle_rad == b.angle_rad && a.radius == b.radius && a.body == b.body;
}

namespace detail {
void addStatic(b2Body* statics, const StaticAddition& a, StaticCopies* copies) {
    const std::uintptr_t tag = tagOf(a.body.kind, a.body.id);
    // What addWallChains gives a wall added in code, and a box or circle below.
    constexpr double friction = 0.3, restitution = 0.0, height_m = 0.0;
    if (a.kind == StaticAddition::Kind::Wall) {
        if (copies && !copies->isNew(wallCopyKey(a.points, a.loop, a.filter, friction, restitution, height_m))) {
            checkWall("World::addWall", a.points, a.loop);  // a copy is checked as the first was
            return;
        }
        addWallChains(statics, a.points, a.loop, tag, a.filter, friction, restitution);
        return;
    }
    const bool round = a.kind != StaticAddition::Kind::Box;
    if (copies && !copies->isNew(shapeCopyKey(round, a.center, round ? Vec2{a.radius, 0.0} : a.size, round ? 0.0 : a.angle_rad,
                                              a.filter, friction, restitution, height_m)))
        return;
    b2PolygonShape box;
    b2CircleShape circle;
    b2FixtureDef fd;
    if (a.kind == StaticAddition::Kind::Box) {
        box.SetAsBox(static_cast<float>(0.5 * a.size.x), static_cast<float>(0.5 * a.size.y), toB2(a.center),
                     static_cast<float>(a.angle_rad));
        fd.shape = &box;
    } else {
        circle.m_p = toB2(a.center);
        circle.m_radius = static_cast<float>(a.radius);
        fd.shape = &circle;
    }
    fd.friction = static_cast<float>(friction);
    fd.filter = toB2(a.filter);
    fd.userData.pointer = tag;
    statics->CreateFixture(&fd);
}
}  // namespace detail

namespace {
std::uint32_t nextObstacle(const LevelDef* level, std::uint32_t& added) {
    return (level ? static_cast<std::uint32_t>(level->obstacles.size()) : 0u) + added++;
}
}  // namespace

namespace {
void checkFilter(const char* call, const CollisionFilter& f) {
    if (f.category == 0) throw std::invalid_argument(std::string(call) + ": a collision category needs at least one bit");
}
}  // namespace

void World::addWall(const std::vector<Vec2>& points, bool loop, CollisionFilter filter) {
    impl_->notInHook("World::addWall");
    checkFilter("World::addWall", filter);
    const std::uint32_t index = (impl_->level ? static_cast<std::uint32_t>(impl_->level->walls.size()) : 0u) + impl_->walls_added;
    detail::StaticAddition a;
    a.points = points;
    a.loop = loop;
    a.body = {BodyKind::Wall, index};
    a.filter = filter;
    impl_->keepStatic(std::move(a));  // throws for a bad wall, before anything is kept
    ++impl_->walls_added;
    impl_->log(WorldCommand::Kind::Wall, [&](WorldCommand& c) {
        c.points = points;
        c.loop = loop;
        c.filter = filter;
    });
}

void World::addStaticBox(Vec2 center, Vec2 size, double angle_rad, CollisionFilter filter) {
    impl_->notInHook("World::addStaticBox");
    const std::string call = "World::addStaticBox";
    checkFilter("World::addStaticBox", filter);
    detail::checkPoint(call, "center", center);
    detail::checkSize(call, "size.x", size.x);
    detail::checkSize(call, "size.y", size.y);
    detail::checkAngle(call, "angle_rad", angle_rad);
    detail::StaticAddition a;
    a.kind = detail::StaticAddition::Kind::Box;
    a.center = center;
    a.size = size;
    a.angle_rad = angle_rad;
    a.body = {BodyKind::Obstacle, nextObstacle(impl_->level.get(), impl_->obstacles_added)};
    a.filter = filter;
    impl_->keepStatic(std::move(a));
    impl_->log(WorldCommand::Kind::Box, [&](WorldCommand& c) {
        c.center = center;
        c.size = size;
        c.angle_rad = angle_rad;
        c.filter = filter;
    });
}

void World::addStaticCircle(Vec2 center, double radius, CollisionFilter filter) {
    impl_->notInHook("World::addStaticCircle");
    checkFilter("World::addStaticCircle", filter);
    detail::checkPoint("World::addStaticCircle", "center", center);
    detail::checkSize("World::addStaticCircle", "radius", radius);
    detail::StaticAddition a;
    a.kind = detail::StaticAddition::Kind::Circle;
    a.center = center;
    a.radius = radius;
    a.body = {BodyKind::Obstacle, nextObstacle(impl_->level.get(), impl_->obstacles_added)};
    a.filter = filter;
    impl_->keepStatic(std::move(a));
    impl_->log(WorldCommand::Kind::Circle, [&](WorldCommand& c) {
        c.center = center;
        c.radius = radius;
        c.filter = filter;
    });
}

void World::setCollisionFilter(VehicleId id, CollisionFilter filter) {
    impl_->notInHook("World::setCollisionFilter");
    checkFilter("World::setCollisionFilter", filter);
    VehicleRuntime& v = impl_->find(id);
    if (v.filter == filter) return;  // Box2D's refilter touches the broad phase: not for nothing
    v.setFilter(filter);
    impl_->log(WorldCommand::Kind::Filter, [&](WorldCommand& c) {
        c.car = id;
        c.filter = filter;
    });
}

namespace {
[[noreturn]] void noBody(const char* call, const BodyRef& r) {
    static const char* const kinds[] = {"vehicle", "wall", "obstacle", "prop"};
    throw std::out_of_range(std::string(call) + ": no " + kinds[static_cast<int>(r.kind) & 3] + " " + std::to_string(r.id));
}
}  // namespace

CollisionFilter World::collisionFilter(BodyRef body) const {
    const Impl& w = *impl_;
    if (!w.exists(body)) noBody("World::collisionFilter", body);
    switch (body.kind) {
        case BodyKind::Vehicle: return w.find(body.id).filter;
        case BodyKind::Prop: return detail::fromB2(w.props[body.id].body->GetFixtureList()->GetFilterData());
        case BodyKind::Wall:
            if (w.level && body.id < w.level->walls.size()) return w.level->walls[body.id].filter;
            break;
        case BodyKind::Obstacle:
            if (w.level && body.id < w.level->obstacles.size()) return obstacleFilter(w.level->obstacles[body.id]);
            break;
    }
    for (const AddedStatic& a : w.static_additions)
        if (a.body == body) return a.filter;
    noBody("World::collisionFilter", body);
}

void World::setUserData(BodyRef body, std::uint64_t value) {
    Impl& w = *impl_;
    if (!w.exists(body)) noBody("World::setUserData", body);
    if (body.kind == BodyKind::Vehicle) {
        w.find(body.id).user_data = value;
        return;
    }
    for (auto& [ref, v] : w.user_data)
        if (ref == body) {
            v = value;
            return;
        }
    w.user_data.emplace_back(body, value);
}

std::uint64_t World::userData(BodyRef body) const {
    const Impl& w = *impl_;
    if (!w.exists(body)) noBody("World::userData", body);
    if (body.kind == BodyKind::Vehicle) return w.find(body.id).user_data;
    for (const auto& [ref, v] : w.user_data)
        if (ref == body) return v;
    return 0;
}

int World::addTrigger(const LevelTrigger& trigger) {
    impl_->notInHook("World::addTrigger");
    const detail::TriggerSet& now = *impl_->triggers;
    if (now.list.size() >= limits::kMaxTriggers)
        throw std::invalid_argument("World::addTrigger: a World may have at most " + std::to_string(limits::kMaxTriggers) +
                                    " triggers");
    if (findTrigger(trigger.name) >= 0)
        throw std::invalid_argument("World::addTrigger: there is a trigger " + jsonio::quote(trigger.name) + " already");
    // The level's own checks on it: a level of just this trigger.
    LevelDef probe;
    probe.surfaces = builtinSurfaces();
    probe.spawns.push_back({});
    probe.triggers.push_back(trigger);
    const std::vector<LoadError> problems = levelProblems(probe, "World::addTrigger");
    if (!problems.empty()) throw std::invalid_argument(problems.front().what());
    auto next = std::make_shared<detail::TriggerSet>(now);
    next->list.push_back(trigger);
    next->bounds.push_back(shapeBounds(trigger.shape));
    impl_->triggers = std::move(next);
    impl_->widenInside(impl_->triggers->list.size());
    return static_cast<int>(impl_->triggers->list.size()) - 1;
}

const std::vector<LevelTrigger>& World::triggers() const { return impl_->triggers->list; }

int World::findTrigger(const std::string& name) const {
    const auto& list = impl_->triggers->list;
    for (std::size_t i = 0; i < list.size(); ++i)
        if (list[i].name == name) return static_cast<int>(i);
    return -1;
}

bool World::inTrigger(VehicleId id, int trigger) const {
    const std::size_t i = impl_->indexOf(id);
    return trigger >= 0 && static_cast<std::size_t>(trigger) < impl_->triggers->list.size() &&
           impl_->insideBit(i, static_cast<std::size_t>(trigger));
}

namespace {
double sane(double v, double lo, double hi) { return std::isnan(v) ? 0.0 : std::clamp(v, lo, hi); }
}  // namespace

void World::setInput(VehicleId id, const DriverInput& in) {
    DriverInput& d = impl_->find(id).input;
    d.throttle = sane(in.throttle, 0.0, 1.0);
    d.brake = sane(in.brake, 0.0, 1.0);
    d.steer = sane(in.steer, -1.0, 1.0);
    d.handbrake = sane(in.handbrake, 0.0, 1.0);
    d.reverse = in.reverse;
    // A shift request means something to a manual gearbox only; an automatic
    // ignores it (and so it never reaches a recorded tape).
    const bool manual = !impl_->find(id).def->transmission.automatic;
    d.shift = manual ? (in.shift > 0 ? 1 : (in.shift < 0 ? -1 : 0)) : 0;
}

const DriverInput& World::input(VehicleId id) const { return impl_->find(id).input; }
const VehicleState& World::state(VehicleId id) const { return impl_->find(id).state; }
const VehicleDef& World::definition(VehicleId id) const { return *impl_->find(id).def; }

void World::resetVehicle(VehicleId id, Pose pose) { resetVehicle(id, pose, Vec2{}, 0.0); }

void World::Impl::placeVehicle(std::size_t i, const char* call, WorldCommand::Kind kind, Pose pose, Vec2 velocity,
                               double yaw_rate) {
    checkPose(call, pose);
    detail::checkBounded(call, "velocity (m/s)", velocity, kMaxResetSpeed);
    detail::checkBounded(call, "yaw_rate (rad/s)", yaw_rate, kMaxResetYawRate);
    VehicleRuntime& v = *vehicles[i];
    v.reset(pose);
    if (velocity.x != 0.0 || velocity.y != 0.0 || yaw_rate != 0.0) v.setMotion(velocity, yaw_rate);
    v.stageSurfaces(sampling());
    Race& race = *races[i];
    race.last_position = v.state.position;  // the move itself crosses no checkpoint
    race.previous = Pose{v.state.position, v.state.heading_rad};
    log(kind, [&](WorldCommand& c) {
        c.car = v.id;
        c.pose = pose;
        c.vector = velocity;
        c.yaw_rate = yaw_rate;
    });
}

void World::resetVehicle(VehicleId id, Pose pose, Vec2 velocity, double yaw_rate) {
    impl_->notInHook("World::resetVehicle");
    const std::size_t i = impl_->indexOf(id);
    impl_->placeVehicle(i, "World::resetVehicle", WorldCommand::Kind::Reset, pose, velocity, yaw_rate);
    Impl::Race& race = *impl_->races[i];
    race.tracker.reset();
    race.progress = RaceProgress{race.tracker.nextCheckpoint(), 0, impl_->tick};
}

void World::respawnVehicle(VehicleId id, Pose pose, Vec2 velocity, double yaw_rate) {
    impl_->notInHook("World::respawnVehicle");
    // The race goes on: laps, the next checkpoint and the lap's start stay.
    impl_->placeVehicle(impl_->indexOf(id), "World::respawnVehicle", WorldCommand::Kind::Respawn, pose, velocity,
                        yaw_rate);
}

void World::Impl::holdVehicle(VehicleRuntime& v) {
    v.hold();
    WorldEvent ev;
    ev.kind = WorldEvent::Kind::Held;
    ev.tick = tick + 1;
    ev.vehicle = v.id;
    events.push_back(ev);
}

void World::Impl::checkProps() {
    for (std::size_t i = 0; i < props.size(); ++i) {
        detail::PropBody& p = props[i];
        if (p.held) continue;
        b2Body* b = p.body;
        const b2Transform& t = b->GetTransform();
        const b2Vec2 v = b->GetLinearVelocity();
        if (std::isfinite(t.p.x) && std::isfinite(t.p.y) && std::isfinite(t.q.s) && std::isfinite(t.q.c) &&
            std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(b->GetAngularVelocity())) {
            p.good = t;
            continue;
        }
        p.held = true;
        b->SetEnabled(false);
        b->SetTransform(p.good.p, p.good.q.GetAngle());
        b->SetLinearVelocity({0, 0});
        b->SetAngularVelocity(0);
        WorldEvent ev;
        ev.kind = WorldEvent::Kind::PropHeld;
        ev.tick = tick + 1;
        ev.prop = static_cast<int>(i);
        events.push_back(ev);
    }
}

void World::Impl::stageWake() {
    // Which car drives in whose wake, from the poses and velocities at the
    // tick's start (every car sees the same world, whatever the order).
    // The cars sorted by x (kept from tick to tick: insertion sort on a
    // nearly sorted list is one pass), each compared with those within the
    // longest wake along x: no per-tick work beyond the neighbours.
    const std::size_t n = vehicles.size();
    double reach = 0.0;
    for (const auto& v : vehicles) {
        v->drag_scale = 1.0;
        reach = std::max(reach, v->def->body.wake_length_m + v->def->body.length_m);
    }
    if (n < 2 || reach <= 0.0) return;
    if (wake_order.size() != n) {
        wake_order.resize(n);
        for (std::size_t i = 0; i < n; ++i) wake_order[i] = static_cast<std::uint32_t>(i);
    }
    auto x = [&](std::uint32_t i) { return vehicles[i]->state.position.x; };
    for (std::size_t i = 1; i < n; ++i) {
        const std::uint32_t k = wake_order[i];
        std::size_t j = i;
        for (; j > 0 && x(wake_order[j - 1]) > x(k); --j) wake_order[j] = wake_order[j - 1];
        wake_order[j] = k;
    }
    constexpr double kMinSpeed = 5.0;  // m/s: slower, no wake worth the name
    for (std::size_t a = 0; a < n; ++a) {
        VehicleRuntime& f = *vehicles[wake_order[a]];
        const VehicleState& fs = f.state;
        if (f.held || fs.speed_mps < kMinSpeed) continue;
        const Vec2 way = fs.velocity * (1.0 / fs.speed_mps);
        double best = 0.0;
        for (int dir : {-1, 1}) {
            for (std::size_t b = a;;) {
                if (dir < 0 ? b == 0 : b + 1 == n) break;
                b = dir < 0 ? b - 1 : b + 1;
                const VehicleRuntime& l = *vehicles[wake_order[b]];
                const Vec2 d = l.state.position - fs.position;
                if (std::fabs(d.x) > reach) break;
                if (l.held || l.state.speed_mps < kMinSpeed) continue;
                // The leader going the same way (within ~35°).
                if (dot(l.state.velocity, way) < 0.8 * l.state.speed_mps) continue;
                const BodyDef& lb = l.def->body;
                const double gap = dot(d, way) - 0.5 * (lb.length_m + f.def->body.length_m);
                const double lateral = d.x * way.y - d.y * way.x;
                best = std::max(best, physics::slipstreamReduction(gap, lateral, lb.wake_length_m, 0.5 * lb.width_m +
                                                                   0.5 * f.def->body.width_m, lb.wake_drag_reduction));
            }
        }
        f.drag_scale = 1.0 - best;
    }
}

void World::step() {
    const bool just_rebuilt = impl_->just_rebuilt;  // before notInHook clears it
    impl_->notInHook("World::step");
    Impl& w = *impl_;
    const double dt = w.dt;
    w.events.clear();
    w.contacts.clear();
    w.contact_of.clear();
    w.surface_changes.clear();
    w.contact_ends.clear();
    w.hits.clear();
    w.hit_of.clear();
    w.trigger_events.clear();
    // Neutral saves: the Box2D world this step runs in is always the one
    // restoreState would build from the state now, whether or not the game
    // saved or restored since the last step (the caches Box2D keeps between
    // steps never carry over, so no save can change them).
    if (w.config.neutral_saves && !just_rebuilt) w.canonicalise();
    const Ground& ground = w.sampling();
    w.stageWake();  // slipstream: each car's drag behind the others, from where all are now
    // The named stages of one tick. Before the Box2D step a vehicle reads
    // only its own bodies and the ground, so its stages run back to back
    // (one pass over memory) and every vehicle still sees the same world.
    if (w.recording)
        for (std::size_t i = 0; i < w.vehicles.size(); ++i)
            w.races[i]->recorder.record(w.tick, w.vehicles[i]->input);
    for (std::size_t i = 0; i < w.vehicles.size(); ++i) {
        VehicleRuntime* v = w.vehicles[i].get();
        w.races[i]->previous = Pose{v->state.position, v->state.heading_rad};
        if (v->held) continue;
        v->stageInputs(dt);           // inputs: steering ramp
        std::array<const SurfaceDef*, 4> was;  // for the surface-change events
        std::array<int, 4> was_region;
        for (std::size_t k = 0; k < 4; ++k) was[k] = v->state.tyres[k].surface, was_region[k] = v->state.tyres[k].region;
        v->stageSurfaces(ground);     // surfaces under the tyres
        if (v->state.airborne)        // (in the air: none touches any)
            for (TyreState& t : v->state.tyres) t.surface = nullptr, t.region = -1;
        for (std::size_t k = 0; k < 4; ++k)
            if (v->state.tyres[k].surface != was[k] && was[k] &&
                // setSurface changes what a surface grips, not where it is
                (!w.tuned.everChanged() || w.tuned.base(v->state.tyres[k].surface) != w.tuned.base(was[k]) ||
                 v->state.tyres[k].region != was_region[k]))
                w.surface_changes.push_back({w.tick + 1, v->id, static_cast<int>(k), was[k],
                                             v->state.tyres[k].surface, was_region[k], v->state.tyres[k].region});
        v->stageLoads();              // loads: weight transfer
        v->stageDrivetrain(dt);       // drivetrain: gear, clutch, engine
        if (w.stage_hook) {           // the game's hook (setStageHook)
            StageControl c;
            c.drive_torque_nm = v->wheelTorque();
            w.in_hook = true;
            struct ResetOnExit {  // even when the hook throws
                bool& flag;
                ~ResetOnExit() { flag = false; }
            } reset_on_exit{w.in_hook};
            w.stage_hook(v->id, v->state, v->input, c);
            if (!v->takeControl(c)) {
                w.holdVehicle(*v);
                continue;
            }
        }
        v->stageTyreForces(dt);       // tyre forces: applied to the bodies (when finite)
        // Non-finite forces were not applied: the car is held before Box2D
        // could spread them to anything it touches.
        if (!v->forcesFinite()) {
            w.holdVehicle(*v);
            continue;
        }
    }
    for (detail::PropBody& p : w.props) p.previous = p.body->GetTransform();  // for drawing between ticks
    w.stepProps();                    // props slide on the ground
    struct NotSteppingOnExit {  // even when Box2D's listener throws
        bool& flag;
        ~NotSteppingOnExit() { flag = false; }
    } not_stepping_on_exit{w.stepping};
    w.stepping = true;
    // Box2D step: in steps of at most 1/60 s, as Box2D moves a body at most
    // b2_maxTranslation (2 m) a step: a 30 Hz tick takes two, so no car is
    // held below 432 km/h (it was capped at 216 km/h at 30 Hz). Nothing is
    // applied as a force (the vehicles set their velocities, props and
    // impulses change theirs), so each step moves with the same.
    for (int k = 0; k < w.box2d_steps; ++k) {
        detail::boundStaticPairing(*w.box2d);  // a pile of new statics: no N² pairs among them
        w.box2d->Step(static_cast<float>(dt / w.box2d_steps), w.config.velocity_iterations, w.config.position_iterations);
    }
    for (auto& v : w.vehicles) {      // state
        if (v->held) continue;
        if (!v->bodiesFinite()) {
            w.holdVehicle(*v);
            continue;
        }
        v->stageAfterStep(dt);
        w.stageFlight(*v);            // flight: off a ramp, in the air, landing
    }
    w.checkProps();
    w.endPartedPairs();
    w.stepping = false;
    ++w.tick;
    w.stepRaces();     // events: checkpoints and laps, stamped with this tick
    w.stepTriggers();  // and cars into and out of triggers
}

bool World::held(VehicleId id) const { return impl_->find(id).held; }
bool World::hasVehicle(VehicleId id) const { return impl_->tryIndexOf(id).has_value(); }

std::uint64_t World::tick() const { return impl_->tick; }
double World::dt() const { return impl_->dt; }
const WorldConfig& World::config() const { return impl_->config; }
const Ground& World::ground() const { return *impl_->ground; }

void World::setRecording(bool on) { impl_->recording = on; }
bool World::recording() const { return impl_->recording; }
const std::vector<WorldCommand>& World::recordedCommands() const { return impl_->commands; }
Pose World::addedPose(VehicleId id) const { return impl_->races[impl_->indexOf(id)]->added_pose; }

const InputTape& World::recordedInputs(VehicleId id) const {
    return impl_->races[impl_->indexOf(id)]->recorder.tape();
}

const std::vector<ContactEvent>& World::contacts() const { return impl_->contacts; }
const std::vector<SurfaceEvent>& World::surfaceChanges() const { return impl_->surface_changes; }
const std::vector<ContactEndEvent>& World::contactEnds() const { return impl_->contact_ends; }
const std::vector<ContactEvent>& World::contactHits() const { return impl_->hits; }
const std::vector<TriggerEvent>& World::triggerEvents() const { return impl_->trigger_events; }

std::optional<RayHit> World::rayCast(Vec2 from, Vec2 to, const QueryFilter& filter) const {
    detail::checkPoint("World::rayCast", "from", from);
    detail::checkPoint("World::rayCast", "to", to);
    // Box2D asserts on a ray of no length as floats (and near the origin
    // its squared length can underflow): no ray, no hit.
    if (!((toB2(to) - toB2(from)).LengthSquared() > 0.0f)) return std::nullopt;
    struct Closest : b2RayCastCallback {
        explicit Closest(const QueryFilter& f) : filter(f) {}
        const QueryFilter& filter;
        std::optional<RayHit> hit;
        const b2Body* skip = nullptr;
        float ReportFixture(b2Fixture* f, const b2Vec2& p, const b2Vec2& n, float fraction) override {
            if (f->GetBody() == skip) return -1.0f;
            const auto ref = detail::untag(f->GetUserData().pointer);
            if (!ref) return -1.0f;  // not ours: go on as if it were not there
            if (!filter.reports(*ref, detail::fromB2(f->GetFilterData()))) return -1.0f;
            hit = RayHit{*ref, fromB2v(p), fromB2v(n), fraction};
            return fraction;  // only nearer ones from now on
        }
    } cb(filter);
    if (!impl_->config.neutral_saves) {
        impl_->box2d->RayCast(&cb, toB2(from), toB2(to));
        return cb.hit;
    }
    // Neutral saves: the Box2D world holds only the statics near the moving
    // bodies; the pieces hold all of them.
    cb.skip = impl_->statics;
    impl_->box2d->RayCast(&cb, toB2(from), toB2(to));
    const auto s = impl_->pieces.rayCast(toB2(from), toB2(to), detail::toB2(CollisionFilter{filter.category, filter.mask}));
    if (s && (!cb.hit || s->fraction < cb.hit->fraction))
        if (const auto ref = detail::untag(s->tag)) return RayHit{*ref, fromB2v(s->point), fromB2v(s->normal), s->fraction};
    return cb.hit;
}

std::vector<BodyRef> World::bodiesIn(const Aabb& box, const QueryFilter& filter) const {
    return impl_->bodiesWhere(filter, [&](Vec2 p) { return box.contains(p); });
}

std::vector<BodyRef> World::bodiesNear(Vec2 center, double radius_m, const QueryFilter& filter) const {
    return impl_->bodiesWhere(filter, [&](Vec2 p) { return (p - center).length() <= radius_m; });
}

namespace {
// What `shape` at `xf`, colliding as `filter` does, overlaps or touches now
// (Box2D's b2TestOverlap: the shapes' skins included), `self`'s own fixtures
// left out: the Box2D world's bodies, and in neutral mode the static pieces
// (its static body holds only those near a moving body between steps).
}  // namespace

std::vector<BodyRef> World::Impl::overlapsWith(const b2Shape& shape, const b2Transform& xf, const b2Filter& filter,
                                               const b2Body* self, bool count_touching) const {
    const Impl& w = *this;
    struct Overlaps : b2QueryCallback {
        const b2Shape* shape = nullptr;
        b2Transform xf;
        b2Filter filter;
        const b2Body* self = nullptr;
        const b2Body* skip = nullptr;  // the static body in neutral mode: its pieces are asked below
        bool touching = true;          // touching counts (else only a penetration beyond the slop)
        std::vector<BodyRef> out;
        bool ReportFixture(b2Fixture* other) override {
            if (other->GetBody() == self || other->GetBody() == skip || other->IsSensor()) return true;
            const b2Filter& b = other->GetFilterData();
            if ((filter.categoryBits & b.maskBits) == 0 || (b.categoryBits & filter.maskBits) == 0) return true;
            for (int32 k = 0; k < other->GetShape()->GetChildCount(); ++k)
                if (touching ? b2TestOverlap(shape, 0, other->GetShape(), k, xf, other->GetBody()->GetTransform())
                             : detail::sinksInto(*shape, xf, *other->GetShape(), k, other->GetBody()->GetTransform())) {
                    if (const auto ref = detail::untag(other->GetUserData().pointer)) out.push_back(*ref);
                    return true;
                }
            return true;
        }
    } overlaps;
    overlaps.shape = &shape;
    overlaps.xf = xf;
    overlaps.filter = filter;
    overlaps.self = self;
    overlaps.touching = count_touching;
    if (w.config.neutral_saves) overlaps.skip = w.statics;
    b2AABB box;
    shape.ComputeAABB(&box, xf, 0);
    w.box2d->QueryAABB(&overlaps, box);
    std::vector<BodyRef>& out = overlaps.out;
    if (w.config.neutral_saves)
        for (std::uintptr_t tag : w.pieces.overlapping(shape, xf, filter, count_touching))
            if (const auto ref = detail::untag(tag)) out.push_back(*ref);
    std::sort(out.begin(), out.end(), [](const BodyRef& a, const BodyRef& b) {
        return a.kind != b.kind ? a.kind < b.kind : a.id < b.id;
    });
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

namespace {
// A car's chassis box as VehicleRuntime makes it, in the car's frame.
b2PolygonShape chassisBox(const VehicleDef& def) {
    b2PolygonShape box;
    box.SetAsBox(static_cast<float>(0.5 * def.body.length_m), static_cast<float>(0.5 * def.body.width_m),
                 toB2(detail::chassisBoxCenter(def)), 0.0f);
    return box;
}

b2Transform transformOf(Pose pose) { return b2Transform(toB2(pose.position), b2Rot(static_cast<float>(pose.heading_rad))); }
}  // namespace

std::vector<BodyRef> World::overlapsOf(VehicleId id) const {
    const VehicleRuntime& v = impl_->find(id);
    std::vector<BodyRef> out;
    for (const b2Fixture* f = v.chassis->GetFixtureList(); f; f = f->GetNext())
        for (const BodyRef& r : impl_->overlapsWith(*f->GetShape(), v.chassis->GetTransform(), f->GetFilterData(), v.chassis, true))
            out.push_back(r);
    std::sort(out.begin(), out.end(), [](const BodyRef& a, const BodyRef& b) {
        return a.kind != b.kind ? a.kind < b.kind : a.id < b.id;
    });
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

std::vector<BodyRef> World::overlapsAt(const VehicleDef& def, Pose pose) const {
    checkPose("World::overlapsAt", pose);
    const b2PolygonShape box = chassisBox(def);
    return impl_->overlapsWith(box, transformOf(pose), detail::toB2(CollisionFilter{kCategoryVehicle, kMaskAll}), nullptr,
                                 false);
}

std::optional<Pose> World::nearestFreePose(const VehicleDef& def, Pose pose, double max_distance_m) const {
    checkPose("World::nearestFreePose", pose);
    if (!(max_distance_m >= 0.0 && max_distance_m <= 200.0))
        throw std::invalid_argument("World::nearestFreePose: max_distance_m must be in [0, 200], got " +
                                    jsonio::formatNumber(max_distance_m));
    const b2PolygonShape box = chassisBox(def);
    const b2Filter filter = detail::toB2(CollisionFilter{kCategoryVehicle, kMaskAll});
    b2Transform identity;
    identity.SetIdentity();
    const auto fits = [&](Vec2 at) {
        if (std::abs(at.x) > limits::kWorldExtent || std::abs(at.y) > limits::kWorldExtent) return false;
        if (!impl_->overlapsWith(box, transformOf({at, pose.heading_rad}), filter, nullptr, false).empty()) return false;
        if (at == pose.position) return true;
        // Never through a wall or a static obstacle: the straight way there
        // touches none (from either side of a wall, whichever way it runs).
        b2EdgeShape way;
        way.SetTwoSided(toB2(pose.position), toB2(at));
        for (const BodyRef& r : impl_->overlapsWith(way, identity, filter, nullptr, true))
            if (r.kind == BodyKind::Wall || r.kind == BodyKind::Obstacle) return false;
        return true;
    };
    if (fits(pose.position)) return pose;
    // Rings 0.25 m apart near the car (a car that sinks into a wall moves out
    // by a few centimetres more than it must), then a tenth of their radius
    // apart, and as far between centres on a ring: about 2,000 centres out to
    // 50 m, not 126,000 (256 cars searched out to 50 m at a spawn took 66 s).
    constexpr double kRing = 0.25, kSpread = 0.1;
    const double behind = pose.heading_rad + physics::kPi;
    for (double r = kRing; r <= max_distance_m + 1e-9; r += std::max(kRing, kSpread * r)) {
        const double spacing = std::max(kRing, kSpread * r);
        const int steps = static_cast<int>(std::ceil(physics::kPi * r / spacing));  // each way round
        for (int k = 0; k <= steps; ++k)
            for (double side : {1.0, -1.0}) {
                if (side < 0.0 && (k == 0 || k == steps)) continue;  // once straight behind and ahead
                const double a = behind + side * physics::kPi * k / steps;
                const Vec2 at = pose.position + Vec2{std::cos(a), std::sin(a)} * r;
                if (fits(at)) return Pose{at, pose.heading_rad};
            }
    }
    return std::nullopt;
}

GroundSample World::surfaceAt(Vec2 point) const { return impl_->sampling().sample(point); }

const SurfaceDef& World::surfaceNow(std::size_t index) const {
    const auto* lg = dynamic_cast<const LevelGround*>(impl_->ground.get());
    if (!lg) throw std::logic_error("World::surfaceNow: the World has no level");
    if (index >= lg->surfaces().size())
        throw std::out_of_range("World::surfaceNow: surface " + std::to_string(index) + " of " +
                                std::to_string(lg->surfaces().size()));
    return impl_->tuned.current(lg->surfaces()[index]);
}

void World::applyImpulse(VehicleId id, Vec2 impulse_ns, std::optional<Vec2> at) {
    detail::checkBounded("World::applyImpulse", "impulse (N·s)", impulse_ns, kMaxGameImpulse);
    if (at) detail::checkPoint("World::applyImpulse", "at", *at);
    VehicleRuntime& v = impl_->find(id);
    impl_->just_rebuilt = false;
    impl_->log(WorldCommand::Kind::Impulse, [&](WorldCommand& c) {
        c.car = id;
        c.vector = impulse_ns;
        c.at = at;
    });
    if (v.held) return;
    if (at) v.chassis->ApplyLinearImpulse(toB2(impulse_ns), toB2(*at), true);
    else v.chassis->ApplyLinearImpulseToCenter(toB2(impulse_ns), true);
}

void World::applyForce(VehicleId id, Vec2 force_n, std::optional<Vec2> at) {
    detail::checkBounded("World::applyForce", "force (N)", force_n, kMaxGameForce);
    if (at) detail::checkPoint("World::applyForce", "at", *at);
    VehicleRuntime& v = impl_->find(id);
    impl_->just_rebuilt = false;
    impl_->log(WorldCommand::Kind::Force, [&](WorldCommand& c) {
        c.car = id;
        c.vector = force_n;
        c.at = at;
    });
    if (v.held) return;
    // Kept with the car (a snapshot holds it) and applied in its next tick.
    v.game_load.force_n = v.game_load.force_n + force_n;
    if (at) {
        const b2Vec2 c = v.chassis->GetWorldCenter();
        const Vec2 r{at->x - c.x, at->y - c.y};
        v.game_load.torque_nm += r.x * force_n.y - r.y * force_n.x;
    }
}

namespace {
const SurfaceDef* levelSurface(const World& w, const std::string& name, const char* call) {
    const auto* lg = dynamic_cast<const LevelGround*>(&w.ground());
    if (!w.level() || !lg) throw std::invalid_argument(std::string(call) + ": the world has no level");
    for (const SurfaceDef& s : lg->surfaces())
        if (s.name == name) return &s;
    throw std::invalid_argument(std::string(call) + ": the level has no surface " + jsonio::quote(name));
}
}  // namespace

void World::setSurface(const std::string& name, const SurfaceDef& values) {
    impl_->notInHook("World::setSurface");
    const SurfaceDef* s = levelSurface(*this, name, "World::setSurface");
    SurfaceDef v = values;
    v.name = name;
    // The level's own checks on the values: a level of just its surfaces.
    LevelDef probe;
    probe.surfaces = impl_->level->surfaces;
    for (SurfaceDef& p : probe.surfaces)
        if (p.name == name) p = v;
    probe.default_surface = impl_->level->default_surface;
    probe.spawns.push_back({});
    const std::vector<LoadError> problems = levelProblems(probe, "World::setSurface");
    if (!problems.empty()) throw std::invalid_argument(problems.front().what());
    impl_->tuned.set(s, v);
    impl_->log(WorldCommand::Kind::SetSurface, [&](WorldCommand& c) {
        c.surface = name;
        c.values = v;
    });
}

void World::resetSurface(const std::string& name) {
    impl_->notInHook("World::resetSurface");
    impl_->tuned.reset(levelSurface(*this, name, "World::resetSurface"));
    impl_->log(WorldCommand::Kind::ResetSurface, [&](WorldCommand& c) {
        c.surface = name;
    });
}

Pose World::previousPose(VehicleId id) const { return impl_->races[impl_->indexOf(id)]->previous; }

Pose interpolate(const Pose& a, const Pose& b, double alpha) {
    const double t = std::clamp(std::isnan(alpha) ? 1.0 : alpha, 0.0, 1.0);
    const double turn = std::remainder(b.heading_rad - a.heading_rad, 2.0 * physics::kPi);
    return Pose{a.position + (b.position - a.position) * t, a.heading_rad + turn * t};
}

Pose World::interpolatedPose(VehicleId id, double alpha) const {
    const std::size_t i = impl_->indexOf(id);
    const VehicleState& s = impl_->vehicles[i]->state;
    return interpolate(impl_->races[i]->previous, Pose{s.position, s.heading_rad}, alpha);
}

void World::setStageHook(StageHook hook) {
    impl_->notInHook("World::setStageHook");
    impl_->stage_hook = std::move(hook);
}

std::uint64_t WorldSnapshot::tick() const { return data_ ? data_->tick : 0; }

void World::Impl::refreshPieces() {
    if (!config.neutral_saves) return;
    // The whole static body as the default mode has it, on a scratch world
    // (~100 KB, so not on the stack), taken apart into pieces.
    auto scratch = std::make_unique<b2World>(b2Vec2(0.0f, 0.0f));
    b2Body* body = scratch->CreateBody(&static_def);
    piece_copies = {};
    if (level) detail::addLevelBodies(*scratch, body, *level, &piece_copies);
    for (const detail::StaticAddition& a : static_additions) detail::addStatic(body, a, &piece_copies);
    pieces.assign(*body);
}

void World::Impl::keepStatic(detail::StaticAddition a) {
    detail::addStatic(statics, a, &copies);
    static_additions.push_back(std::move(a));
    if (!config.neutral_saves) return;
    // The new one's pieces after the others' (taking every piece apart again
    // at each addition cost the square of their number: 10,000 walls added
    // by a replay's events took minutes).
    auto scratch = std::make_unique<b2World>(b2Vec2(0.0f, 0.0f));
    b2Body* body = scratch->CreateBody(&static_def);
    detail::addStatic(body, static_additions.back(), &piece_copies);
    pieces.append(*body);
}

void World::Impl::setStaticAdditions(std::vector<detail::StaticAddition> a) {
    if (a == static_additions) return;  // a rollback's restore: the same, as a rule
    static_additions = std::move(a);
    refreshPieces();
}

std::vector<detail::TouchingPair> World::Impl::touchingPairs() const {
    std::vector<detail::TouchingPair> out = still_touching;
    for (const auto& t : touching)
        if (std::find(out.begin(), out.end(), t.first) == out.end()) out.push_back(t.first);
    return out;
}

void World::Impl::canonicalise() {
    // What rebuild(bodies_only) reads, and no more: the races (their
    // recorded tapes), events and settings stay where they are. The buffer
    // is kept between ticks.
    if (!canonical) canonical = std::make_shared<WorldSnapshot::Data>();
    WorldSnapshot::Data& s = *canonical;
    s.vehicles.clear();
    for (const auto& v : vehicles) s.vehicles.push_back(v->save());
    s.props.clear();
    s.props_held.clear();
    s.props_previous.clear();
    for (const auto& p : props) {
        s.props.push_back(detail::motionOf(p.body));
        s.props_held.emplace_back(p.held, p.good);
        s.props_previous.push_back(p.previous);
    }
    s.static_additions = static_additions.size();
    s.touching = touchingPairs();
    rebuild(s, true);
}

std::shared_ptr<WorldSnapshot::Data> World::Impl::snapshot() const {
    auto s = std::make_shared<WorldSnapshot::Data>();
    s->world_serial = serial;
    s->tick = tick;
    s->next_id = next_id;
    s->vehicles.reserve(vehicles.size());
    for (const auto& v : vehicles) s->vehicles.push_back(v->save());
    s->races.reserve(races.size());
    for (const auto& r : races) s->races.push_back(*r);
    s->props.reserve(props.size());
    for (const auto& p : props) {
        s->props.push_back(detail::motionOf(p.body));
        s->props_held.emplace_back(p.held, p.good);
        s->props_previous.push_back(p.previous);
    }
    s->static_additions = static_additions.size();
    s->additions = static_additions;
    s->walls_added = walls_added;
    s->obstacles_added = obstacles_added;
    s->surfaces = tuned.save();
    s->touching = touchingPairs();
    s->events = events;
    s->contacts = contacts;
    s->surface_changes = surface_changes;
    s->contact_ends = contact_ends;
    s->hits = hits;
    s->trigger_events = trigger_events;
    s->triggers = triggers;
    s->inside = inside;
    s->inside_words = inside_words;
    s->recording = recording;
    s->commands = commands.size();
    return s;
}

void World::Impl::rebuild(const WorldSnapshot::Data& s, bool bodies_only) {
    // A fresh Box2D world, filled in one fixed order: the static body with
    // the level's walls and obstacles and the added ones, the props, then
    // the cars. Its contacts are found anew in the next step, its solver
    // starts cold: the same for every world rebuilt from `s`.
    // Neutral saves (a rebuild every step): the static body gets, last,
    // only the pieces of it that a moving body could reach in the step
    // (StaticPieces::addNear), not the whole level.
    if (static_additions.size() > s.static_additions) {
        static_additions.resize(s.static_additions);
        refreshPieces();
    }
    const bool near_statics = config.neutral_saves;
    std::unique_ptr<b2World, InPlace> fresh(newBox2D());
    fresh->SetContactListener(this);
    fresh->SetContactFilter(&height_filter);
    b2Body* fresh_statics = fresh->CreateBody(&static_def);
    std::vector<detail::PropBody> fresh_props;
    detail::StaticCopies fresh_copies;
    if (level) fresh_props = detail::addLevelBodies(*fresh, near_statics ? nullptr : fresh_statics, *level, &fresh_copies);
    if (!near_statics)
        for (const detail::StaticAddition& a : static_additions) detail::addStatic(fresh_statics, a, &fresh_copies);
    for (std::size_t i = 0; i < fresh_props.size() && i < s.props.size(); ++i) {
        detail::PropBody& p = fresh_props[i];
        const detail::BodyMotion& m = s.props[i];
        p.body->SetTransform(m.position, m.angle);
        detail::applyMotion(p.body, m);
        p.held = s.props_held[i].first;
        p.good = s.props_held[i].second;
        p.previous = s.props_previous[i];
    }
    std::vector<std::unique_ptr<VehicleRuntime>> fresh_vehicles;
    std::vector<std::unique_ptr<Race>> fresh_races;
    if (bodies_only) {
        // Saving: the same cars, new bodies; the objects (and references to
        // their state) stay. Their old bodies go with the old world.
        for (std::size_t i = 0; i < vehicles.size(); ++i) vehicles[i]->rebuildBodies(*fresh, s.vehicles[i], false);
    } else {
        fresh_vehicles.reserve(s.vehicles.size());
        for (std::size_t i = 0; i < s.vehicles.size(); ++i) {
            // The model is the definition's alone: taken from the car before
            // or the one here now when they share it (as a pack does).
            const detail::VehicleSnapshot& v = s.vehicles[i];
            const detail::VehicleModel* model = nullptr;
            if (!fresh_vehicles.empty() && fresh_vehicles.back()->def == v.def) model = &fresh_vehicles.back()->model;
            else if (i < vehicles.size() && vehicles[i]->def == v.def) model = &vehicles[i]->model;
            fresh_vehicles.push_back(std::make_unique<VehicleRuntime>(*fresh, v, model));
        }
        fresh_races.reserve(s.races.size());
        for (const Race& r : s.races) fresh_races.push_back(std::make_unique<Race>(r));
        for (auto& v : vehicles) v->detach();  // their bodies go with the old world, not one by one
        vehicles = std::move(fresh_vehicles);
        races = std::move(fresh_races);
    }
    if (near_statics) pieces.addNear(*fresh, fresh_statics, pieces_scratch);
    props = std::move(fresh_props);
    statics = fresh_statics;
    copies = std::move(fresh_copies);
    box2d = std::move(fresh);
    place = 1 - place;
    touching.clear();  // the old world went without EndContact calls
    still_touching = s.touching;
    if (bodies_only) return;  // the rest is as the snapshot has it already

    tick = s.tick;
    next_id = s.next_id;
    walls_added = s.walls_added;
    obstacles_added = s.obstacles_added;
    tuned.restore(s.surfaces);
    events = s.events;
    contacts = s.contacts;
    contact_of.clear();
    surface_changes = s.surface_changes;
    contact_ends = s.contact_ends;
    hits = s.hits;
    hit_of.clear();
    trigger_events = s.trigger_events;
    if (s.triggers) triggers = s.triggers;
    inside = s.inside;
    inside_words = s.inside_words;
    // The game's numbers on walls and obstacles the restore took back go with them.
    user_data.erase(std::remove_if(user_data.begin(), user_data.end(), [&](const auto& e) { return !exists(e.first); }),
                    user_data.end());
    recording = s.recording;
    if (commands.size() > s.commands) commands.resize(s.commands);
}

WorldSnapshot World::saveState() {
    impl_->notInHook("World::saveState");
    WorldSnapshot out;
    auto data = impl_->snapshot();
    // Neutral saves: the next step rebuilds anyway, and so must the run
    // that did not save; rebuilding here too would cost and change nothing.
    if (!impl_->config.neutral_saves) impl_->rebuild(*data, true);
    out.data_ = std::move(data);
    return out;
}

void World::restoreState(const WorldSnapshot& snapshot) {
    impl_->notInHook("World::restoreState");
    if (!snapshot.data_) throw std::invalid_argument("World::restoreState: the snapshot is empty");
    if (snapshot.data_->world_serial != impl_->serial)
        throw std::invalid_argument("World::restoreState: the snapshot is of another World");
    impl_->setStaticAdditions(snapshot.data_->additions);
    impl_->rebuild(*snapshot.data_, false);
    impl_->just_rebuilt = true;
}

void World::setVehicleDefinition(VehicleId id, std::shared_ptr<const VehicleDef> def) {
    impl_->notInHook("World::setVehicleDefinition");
    if (!def) throw std::invalid_argument("World::setVehicleDefinition: definition must not be null");
    validateVehicle(*def, "vehicle " + jsonio::quote(def->name));
    VehicleRuntime& v = impl_->find(id);
    const detail::VehicleModel now(*v.def), next(*def);
    const bool same_bodies = now.chassis_mass_kg == next.chassis_mass_kg && now.chassis_center == next.chassis_center &&
                             now.chassis_inertia == next.chassis_inertia && now.tyre_offset == next.tyre_offset &&
                             now.tyre_yaw_inertia == next.tyre_yaw_inertia && now.box_center == next.box_center &&
                             v.def->tyres.mass_kg == def->tyres.mass_kg && v.def->body.length_m == def->body.length_m &&
                             v.def->body.width_m == def->body.width_m;
    detail::VehicleSnapshot s = v.save();  // the bodies' motion, before they change
    v.def = std::move(def);
    v.model = next;
    // A shorter gearbox: its top gear. An automatic takes no shift requests.
    const int top = static_cast<int>(v.def->transmission.gears.size());
    if (v.drivetrain.gear > top) v.drivetrain.gear = top;
    if (v.def->transmission.automatic) v.input.shift = 0;
    if (!same_bodies) {
        // New bodies: the tyres at their new places on the chassis, each
        // moving as that point of the rigid car does (about the chassis's
        // centre of mass, whose velocity Box2D keeps).
        const b2Rot q(s.chassis.angle);
        const b2Vec2 com = s.chassis.position + b2Mul(q, detail::toB2(now.chassis_center));
        for (std::size_t k = 0; k < 4; ++k) {
            const b2Vec2 at = s.chassis.position + b2Mul(q, detail::toB2(next.tyre_offset[k]));
            s.tyres[k].position = at;
            s.tyres[k].velocity = s.chassis.velocity + b2Cross(s.chassis.angular_velocity, at - com);
            s.anchor_chassis[k] = detail::toB2(next.tyre_offset[k]);
            s.anchor_tyre[k] = b2Vec2(0.0f, 0.0f);
        }
        // Its contacts end with its old bodies and begin again with the new:
        // not news.
        for (const detail::TouchingPair& p : impl_->touchingPairs())
            if ((p.first == BodyRef{BodyKind::Vehicle, id} || p.second == BodyRef{BodyKind::Vehicle, id}) &&
                std::find(impl_->still_touching.begin(), impl_->still_touching.end(), p) == impl_->still_touching.end())
                impl_->still_touching.push_back(p);
        v.rebuildBodies(*impl_->box2d, s, true);
    }
    v.refreshState();
    v.stageSurfaces(impl_->sampling());
    impl_->log(WorldCommand::Kind::Retune, [&](WorldCommand& c) {
        c.car = id;
        c.def = v.def;
    });
}

}  // namespace traction
