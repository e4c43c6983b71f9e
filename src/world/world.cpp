#include "traction/world.hpp"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "vehicle_runtime.hpp"

namespace traction {

using detail::VehicleRuntime;

struct World::Impl {
    Impl(std::shared_ptr<const Ground> g, WorldConfig c)
        : ground(std::move(g)), config(c), world(b2Vec2(0.0f, 0.0f)) {
        if (!ground) throw std::invalid_argument("World: ground must not be null");
        if (!(config.tick_hz > 0.0) || !std::isfinite(config.tick_hz))
            throw std::invalid_argument("World: tick_hz must be > 0");
        if (config.velocity_iterations < 1 || config.position_iterations < 1)
            throw std::invalid_argument("World: solver iterations must be >= 1");
        dt = 1.0 / config.tick_hz;
        statics = world.CreateBody(&static_def);
    }

    VehicleRuntime& find(VehicleId id) {
        for (auto& v : vehicles)
            if (v->id == id) return *v;
        throw std::out_of_range("World: no vehicle with id " + std::to_string(id));
    }

    std::shared_ptr<const Ground> ground;
    WorldConfig config;
    double dt = 1.0 / 60.0;
    b2World world;
    b2BodyDef static_def;
    b2Body* statics = nullptr;  ///< one static body holds every wall and static obstacle
    std::vector<std::unique_ptr<VehicleRuntime>> vehicles;
    VehicleId next_id = 1;
    std::uint64_t tick = 0;
};

World::World(std::shared_ptr<const Ground> ground, WorldConfig config)
    : impl_(std::make_unique<Impl>(std::move(ground), config)) {}

World::~World() {
    impl_->vehicles.clear();  // destroy their bodies before the b2World goes
}

VehicleId World::addVehicle(std::shared_ptr<const VehicleDef> def, Pose spawn) {
    if (!def) throw std::invalid_argument("World::addVehicle: definition must not be null");
    const VehicleId id = impl_->next_id++;
    impl_->vehicles.push_back(
        std::make_unique<VehicleRuntime>(id, impl_->world, std::move(def), spawn));
    return id;
}

bool World::removeVehicle(VehicleId id) {
    auto& v = impl_->vehicles;
    auto it = std::find_if(v.begin(), v.end(), [&](const auto& p) { return p->id == id; });
    if (it == v.end()) return false;
    v.erase(it);
    return true;
}

std::vector<VehicleId> World::vehicles() const {
    std::vector<VehicleId> ids;
    ids.reserve(impl_->vehicles.size());
    for (const auto& v : impl_->vehicles) ids.push_back(v->id);
    return ids;
}

namespace {
b2Vec2 toB2(Vec2 v) { return {static_cast<float>(v.x), static_cast<float>(v.y)}; }
}  // namespace

void World::addWall(const std::vector<Vec2>& points, bool loop) {
    if (points.size() < (loop ? 3u : 2u))
        throw std::invalid_argument("World::addWall: too few points");
    std::vector<b2Vec2> pts;
    pts.reserve(points.size());
    for (Vec2 p : points) pts.push_back(toB2(p));
    // Box2D 2.4's chains collide on one side only (the right of their
    // direction). A wall is solid from both sides, so it is two chains, one
    // each way; each keeps the chain's smooth sliding across its vertices.
    for (int pass = 0; pass < 2; ++pass) {
        b2ChainShape chain;
        if (loop) {
            chain.CreateLoop(pts.data(), static_cast<int32>(pts.size()));
        } else {
            // Ghost vertices extend the end segments so a car sliding along
            // the wall does not catch on its ends.
            const b2Vec2 prev = pts.front() + (pts.front() - pts[1]);
            const b2Vec2 next = pts.back() + (pts.back() - pts[pts.size() - 2]);
            chain.CreateChain(pts.data(), static_cast<int32>(pts.size()), prev, next);
        }
        b2FixtureDef fd;
        fd.shape = &chain;
        fd.friction = 0.3f;
        impl_->statics->CreateFixture(&fd);
        std::reverse(pts.begin(), pts.end());
    }
}

void World::addStaticBox(Vec2 center, Vec2 size, double angle_rad) {
    b2PolygonShape box;
    box.SetAsBox(static_cast<float>(0.5 * size.x), static_cast<float>(0.5 * size.y), toB2(center),
                 static_cast<float>(angle_rad));
    b2FixtureDef fd;
    fd.shape = &box;
    fd.friction = 0.3f;
    impl_->statics->CreateFixture(&fd);
}

void World::addStaticCircle(Vec2 center, double radius) {
    b2CircleShape c;
    c.m_p = toB2(center);
    c.m_radius = static_cast<float>(radius);
    b2FixtureDef fd;
    fd.shape = &c;
    fd.friction = 0.3f;
    impl_->statics->CreateFixture(&fd);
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
    d.shift = in.shift > 0 ? 1 : (in.shift < 0 ? -1 : 0);
}

const DriverInput& World::input(VehicleId id) const { return impl_->find(id).input; }
const VehicleState& World::state(VehicleId id) const { return impl_->find(id).state; }
const VehicleDef& World::definition(VehicleId id) const { return *impl_->find(id).def; }

void World::resetVehicle(VehicleId id, Pose pose) { impl_->find(id).reset(pose); }

void World::step() {
    Impl& w = *impl_;
    const double dt = w.dt;
    // The named stages of one tick. Before the Box2D step a vehicle reads
    // only its own bodies and the ground, so its stages run back to back
    // (one pass over memory) and every vehicle still sees the same world.
    for (auto& v : w.vehicles) {
        v->stageInputs(dt);           // inputs: steering ramp
        v->stageSurfaces(*w.ground);  // surfaces under the tyres
        v->stageLoads();              // loads: weight transfer
        v->stageDrivetrain(dt);       // drivetrain: gear, clutch, engine
        v->stageTyreForces(dt);       // tyre forces: applied to the bodies
    }
    w.world.Step(static_cast<float>(dt), w.config.velocity_iterations,
                 w.config.position_iterations);  // Box2D step
    for (auto& v : w.vehicles) v->stageAfterStep(dt);  // state and events
    ++w.tick;
}

std::uint64_t World::tick() const { return impl_->tick; }
double World::dt() const { return impl_->dt; }
const WorldConfig& World::config() const { return impl_->config; }
const Ground& World::ground() const { return *impl_->ground; }

}  // namespace traction
