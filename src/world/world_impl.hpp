#pragma once
// World's private state (pimpl), shared by the files that implement World:
// world.cpp (stages, levels, events) and state_hash.cpp. Internal: Box2D types.
#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "traction/input_tape.hpp"
#include "traction/level_checkpoints.hpp"
#include "traction/world.hpp"
#include "level_bodies.hpp"
#include "vehicle_runtime.hpp"

namespace traction {

using detail::VehicleRuntime;

namespace detail {

/// The World's ground with the surfaces setSurface changed: a sample of a
/// changed surface points at its changed values. Empty, it is the ground.
class TunedGround final : public Ground {
public:
    explicit TunedGround(std::shared_ptr<const Ground> base) : base_(std::move(base)) {}
    GroundSample sample(Vec2 p) const override {
        GroundSample g = base_->sample(p);
        for (const auto& [from, to] : changed_)
            if (g.surface == from) {
                g.surface = to.get();
                break;
            }
        return g;
    }
    bool empty() const { return changed_.empty(); }
    void set(const SurfaceDef* from, const SurfaceDef& to) {
        for (auto& c : changed_)
            if (c.first == from) {
                *c.second = to;
                return;
            }
        changed_.emplace_back(from, std::make_unique<SurfaceDef>(to));
    }
    void reset(const SurfaceDef* from) {
        for (auto it = changed_.begin(); it != changed_.end(); ++it)
            if (it->first == from) {
                changed_.erase(it);
                return;
            }
    }

private:
    std::shared_ptr<const Ground> base_;
    // Few: a surface is changed now and then. The changed values stay where
    // they are (behind pointers) while a sample may still point at them.
    std::vector<std::pair<const SurfaceDef*, std::unique_ptr<SurfaceDef>>> changed_;
};

}  // namespace detail

struct World::Impl : b2ContactListener {
    Impl(std::shared_ptr<const Ground> g, WorldConfig c)
        : ground(std::move(g)), tuned(ground), config(c), world(b2Vec2(0.0f, 0.0f)) {
        if (!ground) throw std::invalid_argument("World: ground must not be null");
        if (!(config.tick_hz >= kMinTickHz && config.tick_hz <= kMaxTickHz))
            throw std::invalid_argument("World: tick_hz must be within [30, 2000]");
        // Box2D runs every iteration every step: a billion would be a hang.
        if (config.velocity_iterations < 1 || config.position_iterations < 1 ||
            config.velocity_iterations > kMaxSolverIterations || config.position_iterations > kMaxSolverIterations)
            throw std::invalid_argument("World: solver iterations must be within [1, " +
                                        std::to_string(kMaxSolverIterations) + "]");
        dt = 1.0 / config.tick_hz;
        statics = world.CreateBody(&static_def);
        world.SetContactListener(this);
    }
    Impl(const Impl&) = delete;
    Impl& operator=(const Impl&) = delete;

    // b2ContactListener: impacts as they begin, and the impulse the solver
    // gives them in the same step.
    void BeginContact(b2Contact* contact) override;
    void PostSolve(b2Contact* contact, const b2ContactImpulse* impulse) override;
    /// The ground the stages sample: tuned when setSurface changed something.
    const Ground& sampling() const { return tuned.empty() ? *ground : static_cast<const Ground&>(tuned); }

    /// Position of a vehicle in `vehicles` (and `races`). Ids only grow and
    /// removal keeps the order, so the list is sorted by id: a binary search
    /// keeps state(id) and setInput(id) cheap with a thousand cars.
    std::optional<std::size_t> tryIndexOf(VehicleId id) const {
        auto it = std::lower_bound(vehicles.begin(), vehicles.end(), id,
                                   [](const auto& v, VehicleId x) { return v->id < x; });
        if (it == vehicles.end() || (*it)->id != id) return std::nullopt;
        return static_cast<std::size_t>(it - vehicles.begin());
    }
    std::size_t indexOf(VehicleId id) const {
        if (auto i = tryIndexOf(id)) return *i;
        throw std::out_of_range("World: no vehicle with id " + std::to_string(id));
    }
    VehicleRuntime& find(VehicleId id) const { return *vehicles[indexOf(id)]; }

    std::shared_ptr<const Ground> ground;
    detail::TunedGround tuned;
    WorldConfig config;
    double dt = 1.0 / 60.0;
    b2World world;
    b2BodyDef static_def;
    b2Body* statics = nullptr;  ///< one static body holds every wall and static obstacle
    std::vector<std::unique_ptr<VehicleRuntime>> vehicles;
    VehicleId next_id = 1;
    std::uint64_t tick = 0;

    // Level: checkpoints per vehicle (same order as `vehicles`), events, props.
    std::shared_ptr<const LevelDef> level;
    struct Race {
        CheckpointTracker tracker;
        RaceProgress progress;
        Vec2 last_position;
        TapeRecorder recorder;
        Pose previous;  ///< the pose before the last step (interpolation)
    };
    /// By vehicle, like `vehicles`; behind pointers so that progress() and
    /// recordedInputs() references survive adding and removing vehicles.
    std::vector<std::unique_ptr<Race>> races;
    std::vector<WorldEvent> events;
    std::vector<ContactEvent> contacts;
    std::vector<b2Contact*> contact_of;  ///< parallel to contacts: for PostSolve to find them
    std::vector<SurfaceEvent> surface_changes;
    std::uint32_t walls_added = 0, obstacles_added = 0;  ///< code-added, numbered after the level's
    std::vector<detail::PropBody> props;
    bool recording = false;

    void stepProps();
    void stepRaces();
    /// Holds a vehicle gone non-finite and reports it (a Held event).
    void holdVehicle(VehicleRuntime& v);
    /// Holds every prop gone non-finite (PropHeld events); keeps the others'
    /// last finite transforms.
    void checkProps();
};

}  // namespace traction
