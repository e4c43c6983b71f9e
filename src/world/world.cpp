#include "b2_convert.hpp"
#include "traction/world.hpp"

#include <box2d/box2d.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "traction/level_checkpoints.hpp"
#include "traction/level_ground.hpp"
#include "traction/physics/constants.hpp"
#include "traction/vehicle_io.hpp"
#include "body_tags.hpp"
#include "level_bodies.hpp"
#include "traction/level_io.hpp"
#include "vehicle_runtime.hpp"
#include "world_checks.hpp"
#include "world_impl.hpp"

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
    if (t != touching.end() && --t->second <= 0) touching.erase(t);
}

void World::Impl::PostSolve(b2Contact* contact, const b2ContactImpulse* impulse) {
    // Only the contacts that began in this step (a few): a short search.
    // Every solve of the tick adds (a continuous-collision sub-step too).
    for (const auto& [c, i] : contact_of)
        if (c == contact) {
            double sum = 0.0;
            for (int k = 0; k < impulse->count; ++k) sum += impulse->normalImpulses[k];
            contacts[i].impulse_ns += sum;
            return;
        }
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
    impl_->props = detail::addLevelBodies(*impl_->box2d, impl_->statics, lv);
    impl_->refreshPieces();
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

VehicleId World::addVehicle(std::shared_ptr<const VehicleDef> def, Pose spawn) {
    impl_->notInHook("World::addVehicle");
    if (!def) throw std::invalid_argument("World::addVehicle: definition must not be null");
    validateVehicle(*def, "vehicle " + jsonio::quote(def->name));
    checkPose("World::addVehicle", spawn);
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
void addStatic(b2Body* statics, const StaticAddition& a) {
    const std::uintptr_t tag = tagOf(a.body.kind, a.body.id);
    if (a.kind == StaticAddition::Kind::Wall) {
        addWallChains(statics, a.points, a.loop, tag);
        return;
    }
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
    fd.friction = 0.3f;
    fd.userData.pointer = tag;
    statics->CreateFixture(&fd);
}
}  // namespace detail

namespace {
std::uint32_t nextObstacle(const LevelDef* level, std::uint32_t& added) {
    return (level ? static_cast<std::uint32_t>(level->obstacles.size()) : 0u) + added++;
}
}  // namespace

void World::addWall(const std::vector<Vec2>& points, bool loop) {
    impl_->notInHook("World::addWall");
    const std::uint32_t index = (impl_->level ? static_cast<std::uint32_t>(impl_->level->walls.size()) : 0u) + impl_->walls_added;
    detail::StaticAddition a;
    a.points = points;
    a.loop = loop;
    a.body = {BodyKind::Wall, index};
    impl_->keepStatic(std::move(a));  // throws for a bad wall, before anything is kept
    ++impl_->walls_added;
    impl_->log(WorldCommand::Kind::Wall, [&](WorldCommand& c) {
        c.points = points;
        c.loop = loop;
    });
}

void World::addStaticBox(Vec2 center, Vec2 size, double angle_rad) {
    impl_->notInHook("World::addStaticBox");
    const std::string call = "World::addStaticBox";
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
    impl_->keepStatic(std::move(a));
    impl_->log(WorldCommand::Kind::Box, [&](WorldCommand& c) {
        c.center = center;
        c.size = size;
        c.angle_rad = angle_rad;
    });
}

void World::addStaticCircle(Vec2 center, double radius) {
    impl_->notInHook("World::addStaticCircle");
    detail::checkPoint("World::addStaticCircle", "center", center);
    detail::checkSize("World::addStaticCircle", "radius", radius);
    detail::StaticAddition a;
    a.kind = detail::StaticAddition::Kind::Circle;
    a.center = center;
    a.radius = radius;
    a.body = {BodyKind::Obstacle, nextObstacle(impl_->level.get(), impl_->obstacles_added)};
    impl_->keepStatic(std::move(a));
    impl_->log(WorldCommand::Kind::Circle, [&](WorldCommand& c) {
        c.center = center;
        c.radius = radius;
    });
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

void World::step() {
    const bool just_rebuilt = impl_->just_rebuilt;  // before notInHook clears it
    impl_->notInHook("World::step");
    Impl& w = *impl_;
    const double dt = w.dt;
    w.events.clear();
    w.contacts.clear();
    w.contact_of.clear();
    w.surface_changes.clear();
    // Neutral saves: the Box2D world this step runs in is always the one
    // restoreState would build from the state now, whether or not the game
    // saved or restored since the last step (the caches Box2D keeps between
    // steps never carry over, so no save can change them).
    if (w.config.neutral_saves && !just_rebuilt) w.canonicalise();
    const Ground& ground = w.sampling();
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
    // Box2D step: in steps of at most 1/60 s, as Box2D moves a body at most
    // b2_maxTranslation (2 m) a step: a 30 Hz tick takes two, so no car is
    // held below 432 km/h (it was capped at 216 km/h at 30 Hz). Nothing is
    // applied as a force (the vehicles set their velocities, props and
    // impulses change theirs), so each step moves with the same.
    for (int k = 0; k < w.box2d_steps; ++k)
        w.box2d->Step(static_cast<float>(dt / w.box2d_steps), w.config.velocity_iterations, w.config.position_iterations);
    for (auto& v : w.vehicles) {      // state
        if (v->held) continue;
        if (!v->bodiesFinite()) {
            w.holdVehicle(*v);
            continue;
        }
        v->stageAfterStep(dt);
    }
    w.checkProps();
    // Pairs from the last rebuild that Box2D has looked at in this step
    // (one of the bodies awake) were found again or have parted; a pair
    // asleep waits until it wakes.
    if (!w.still_touching.empty())
        w.still_touching.erase(std::remove_if(w.still_touching.begin(), w.still_touching.end(),
                                              [&](const detail::TouchingPair& p) {
                                                  return !(w.mayTouch(p.first) && w.mayTouch(p.second));
                                              }),
                               w.still_touching.end());
    ++w.tick;
    w.stepRaces();  // events: checkpoints and laps, stamped with this tick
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

std::optional<RayHit> World::rayCast(Vec2 from, Vec2 to) const {
    detail::checkPoint("World::rayCast", "from", from);
    detail::checkPoint("World::rayCast", "to", to);
    // Box2D asserts on a ray of no length as floats (and near the origin
    // its squared length can underflow): no ray, no hit.
    if (!((toB2(to) - toB2(from)).LengthSquared() > 0.0f)) return std::nullopt;
    struct Closest : b2RayCastCallback {
        std::optional<RayHit> hit;
        const b2Body* skip = nullptr;
        float ReportFixture(b2Fixture* f, const b2Vec2& p, const b2Vec2& n, float fraction) override {
            if (f->GetBody() == skip) return -1.0f;
            const auto ref = detail::untag(f->GetUserData().pointer);
            if (!ref) return -1.0f;  // not ours: go on as if it were not there
            hit = RayHit{*ref, fromB2v(p), fromB2v(n), fraction};
            return fraction;  // only nearer ones from now on
        }
    } cb;
    if (!impl_->config.neutral_saves) {
        impl_->box2d->RayCast(&cb, toB2(from), toB2(to));
        return cb.hit;
    }
    // Neutral saves: the Box2D world holds only the statics near the moving
    // bodies; the pieces hold all of them.
    cb.skip = impl_->statics;
    impl_->box2d->RayCast(&cb, toB2(from), toB2(to));
    const auto s = impl_->pieces.rayCast(toB2(from), toB2(to));
    if (s && (!cb.hit || s->fraction < cb.hit->fraction))
        if (const auto ref = detail::untag(s->tag)) return RayHit{*ref, fromB2v(s->point), fromB2v(s->normal), s->fraction};
    return cb.hit;
}

std::vector<BodyRef> World::bodiesIn(const Aabb& box) const {
    std::vector<BodyRef> out;
    for (const auto& v : impl_->vehicles)
        if (box.contains(v->state.position)) out.push_back({BodyKind::Vehicle, v->id});
    for (std::size_t i = 0; i < impl_->props.size(); ++i)
        if (box.contains(fromB2v(impl_->props[i].body->GetPosition())))
            out.push_back({BodyKind::Prop, static_cast<std::uint32_t>(i)});
    return out;
}

std::vector<BodyRef> World::bodiesNear(Vec2 center, double radius_m) const {
    std::vector<BodyRef> out;
    for (const auto& v : impl_->vehicles)
        if ((v->state.position - center).length() <= radius_m) out.push_back({BodyKind::Vehicle, v->id});
    for (std::size_t i = 0; i < impl_->props.size(); ++i)
        if ((fromB2v(impl_->props[i].body->GetPosition()) - center).length() <= radius_m)
            out.push_back({BodyKind::Prop, static_cast<std::uint32_t>(i)});
    return out;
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
    if (level) detail::addLevelBodies(*scratch, body, *level);
    for (const detail::StaticAddition& a : static_additions) detail::addStatic(body, a);
    pieces.assign(*body);
}

void World::Impl::keepStatic(detail::StaticAddition a) {
    detail::addStatic(statics, a);
    static_additions.push_back(std::move(a));
    refreshPieces();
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
    b2Body* fresh_statics = fresh->CreateBody(&static_def);
    std::vector<detail::PropBody> fresh_props;
    if (level) fresh_props = detail::addLevelBodies(*fresh, near_statics ? nullptr : fresh_statics, *level);
    if (!near_statics)
        for (const detail::StaticAddition& a : static_additions) detail::addStatic(fresh_statics, a);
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
