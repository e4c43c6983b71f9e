#pragma once
// World's private state (pimpl), shared by the files that implement World:
// world.cpp (stages, levels, events) and state_hash.cpp. Internal: Box2D types.
#include <box2d/box2d.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <mutex>
#include <new>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "traction/input_tape.hpp"
#include "traction/level_checkpoints.hpp"
#include "traction/world.hpp"
#include "level_bodies.hpp"
#include "static_pieces.hpp"
#include "vehicle_runtime.hpp"

namespace traction {

using detail::VehicleRuntime;

/// Field by field (a restore's added statics against the World's).
bool operator==(const AddedStatic& a, const AddedStatic& b);

namespace detail {

/// The World's ground with the surfaces setSurface changed: a sample of a
/// changed surface points at its changed values. Empty, it is the ground.
/// An entry, once made, stays where it is for the World's life (reset only
/// turns it off): samples and snapshots may still point at it.
class TunedGround final : public Ground {
public:
    explicit TunedGround(std::shared_ptr<const Ground> base) : base_(std::move(base)) {}
    GroundSample sample(Vec2 p) const override {
        GroundSample g = base_->sample(p);
        if (active_ == 0) return g;
        for (const Entry& e : entries_)
            if (e.on && g.surface == e.from) {
                g.surface = e.to.get();
                break;
            }
        return g;
    }
    bool empty() const { return active_ == 0; }
    /// The ground's own surface behind a sample's (a changed one maps back).
    const SurfaceDef* base(const SurfaceDef* s) const {
        for (const Entry& e : entries_)
            if (e.to.get() == s) return e.from;
        return s;
    }
    bool everChanged() const { return !entries_.empty(); }
    /// The changed values that stand for `from` (on or off), or nullptr.
    const SurfaceDef* changedOf(const SurfaceDef* from) const {
        for (const Entry& e : entries_)
            if (e.from == from) return e.to.get();
        return nullptr;
    }
    /// Each entry's ground surface, in entry order (save()'s order).
    std::vector<const SurfaceDef*> froms() const {
        std::vector<const SurfaceDef*> out;
        for (const Entry& e : entries_) out.push_back(e.from);
        return out;
    }
    void set(const SurfaceDef* from, const SurfaceDef& to) {
        for (Entry& e : entries_)
            if (e.from == from) {
                *e.to = to;
                if (!e.on) ++active_;
                e.on = true;
                return;
            }
        entries_.push_back({from, std::make_unique<SurfaceDef>(to), true});
        ++active_;
    }
    void reset(const SurfaceDef* from) {
        for (Entry& e : entries_)
            if (e.from == from && e.on) {
                e.on = false;
                --active_;
            }
    }
    /// The values `from` grips with now: what set() gave it while on, else its own.
    const SurfaceDef& current(const SurfaceDef& from) const {
        for (const Entry& e : entries_)
            if (e.from == &from) return e.on ? *e.to : from;
        return from;
    }
    /// What a snapshot keeps: each entry's values, or none when off.
    std::vector<std::optional<SurfaceDef>> save() const {
        std::vector<std::optional<SurfaceDef>> out;
        for (const Entry& e : entries_) out.push_back(e.on ? std::optional<SurfaceDef>(*e.to) : std::nullopt);
        return out;
    }
    /// Back to a save: entries made since are turned off.
    void restore(const std::vector<std::optional<SurfaceDef>>& saved) {
        active_ = 0;
        for (std::size_t i = 0; i < entries_.size(); ++i) {
            Entry& e = entries_[i];
            e.on = i < saved.size() && saved[i].has_value();
            if (e.on) {
                *e.to = *saved[i];
                ++active_;
            }
        }
    }

private:
    struct Entry {
        const SurfaceDef* from;
        std::unique_ptr<SurfaceDef> to;
        bool on;
    };
    std::shared_ptr<const Ground> base_;
    std::vector<Entry> entries_;  // few: a surface is changed now and then
    int active_ = 0;
};

/// A wall or static obstacle added in code (World::addWall, addStaticBox,
/// addStaticCircle), kept so a rebuilt Box2D world has it again: the World's
/// list is what World::addedStatics() hands out.
using StaticAddition = AddedStatic;
/// Its fixtures on `statics`, tagged as its `body` (body_tags.hpp).
/// `copies`: the shapes on `statics` so far (a copy of one is not made again).
void addStatic(b2Body* statics, const StaticAddition& a, StaticCopies* copies = nullptr);

/// A vehicle's race and what the World keeps of it between ticks.
struct RaceRuntime {
    CheckpointTracker tracker;
    RaceProgress progress;
    Vec2 last_position;
    TapeRecorder recorder;
    Pose previous;  ///< the pose before the last step (interpolation)
    Pose added_pose;                ///< where addVehicle put it
};

/// The World's triggers (the level's, then those added in code) and their
/// bounding boxes. Shared, never changed: an addition makes a new set, so a
/// snapshot holds the set of its tick for nothing.
struct TriggerSet {
    std::vector<LevelTrigger> list;
    std::vector<Aabb> bounds;
};

/// Two bodies that touch, the vehicle (else the prop) first.
using TouchingPair = std::pair<BodyRef, BodyRef>;

}  // namespace detail

struct World::Impl : b2ContactListener {
    /// Box2D's filter (categories and masks), then heights: a car flying off
    /// a ramp touches a wall, obstacle or prop only below its height, another
    /// car only where their bodies' heights overlap (docs/physics.md, "Jumps").
    struct HeightFilter final : b2ContactFilter {
        const Impl* world = nullptr;
        bool ShouldCollide(b2Fixture* a, b2Fixture* b) override;
    };

    Impl(std::shared_ptr<const Ground> g, WorldConfig c)
        : ground(std::move(g)), tuned(ground), config(c), box2d(new (places[0]->bytes) b2World(b2Vec2(0.0f, 0.0f))) {
        if (!ground) throw std::invalid_argument("World: ground must not be null");
        if (!(config.tick_hz >= kMinTickHz && config.tick_hz <= kMaxTickHz))
            throw std::invalid_argument("World: tick_hz must be within [30, 2000]");
        // Box2D runs every iteration every step: a billion would be a hang.
        if (config.velocity_iterations < 1 || config.position_iterations < 1 ||
            config.velocity_iterations > kMaxSolverIterations || config.position_iterations > kMaxSolverIterations)
            throw std::invalid_argument("World: solver iterations must be within [1, " +
                                        std::to_string(kMaxSolverIterations) + "]");
        if (!(config.hit_speed_mps >= 0.0 && config.hit_speed_mps <= 1e6))
            throw std::invalid_argument("World: hit_speed_mps must be within [0, 1e6] m/s");
        dt = 1.0 / config.tick_hz;
        box2d_steps = std::max(1, static_cast<int>(std::ceil(config.tick_hz > 0.0 ? 60.0 / config.tick_hz - 1e-9 : 1.0)));
        statics = box2d->CreateBody(&static_def);
        box2d->SetContactListener(this);
        height_filter.world = this;
        box2d->SetContactFilter(&height_filter);
        static std::atomic<std::uint64_t> serials{0};
        serial = ++serials;
    }
    Impl(const Impl&) = delete;
    Impl& operator=(const Impl&) = delete;

    // b2ContactListener: impacts as they begin, and the impulse the solver
    // gives them in the same step.
    void BeginContact(b2Contact* contact) override;
    void EndContact(b2Contact* contact) override;
    /// Hits: every touching contact before it is solved, with its points' closing speed.
    void PreSolve(b2Contact* contact, const b2Manifold* old_manifold) override;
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
    /// The slipstream stage (before the cars' own stages): drag_scale of each.
    void stageWake();
    std::vector<std::uint32_t> wake_order;  ///< vehicles' indices by x, kept between ticks

    std::shared_ptr<const Ground> ground;
    detail::TunedGround tuned;
    WorldConfig config;
    double dt = 1.0 / 60.0;
    /// Box2D steps a tick takes: each at most 1/60 s (b2_maxTranslation).
    int box2d_steps = 1;
    /// Behind a pointer: saveState and restoreState build it anew, in the
    /// other of two places by turns (a b2World is ~100 KB: allocating one
    /// anew each time costs more than filling it).
    struct Box2DPlace {
        alignas(b2World) unsigned char bytes[sizeof(b2World)];
    };
    struct InPlace {
        void operator()(b2World* w) const { w->~b2World(); }
    };
    std::unique_ptr<Box2DPlace> places[2] = {std::make_unique<Box2DPlace>(), nullptr};
    int place = 0;  ///< where box2d is
    std::unique_ptr<b2World, InPlace> box2d;
    /// A new empty Box2D world in the place box2d is not in; whoever makes
    /// it box2d flips `place`.
    b2World* newBox2D() {
        const int next = 1 - place;
        if (!places[next]) places[next] = std::make_unique<Box2DPlace>();
        return new (places[next]->bytes) b2World(b2Vec2(0.0f, 0.0f));
    }
    std::uint64_t serial = 0;  ///< which World a snapshot belongs to
    b2BodyDef static_def;
    b2Body* statics = nullptr;  ///< one static body holds every wall and static obstacle
    std::vector<std::unique_ptr<VehicleRuntime>> vehicles;
    VehicleId next_id = 1;
    std::uint64_t tick = 0;

    // Level: checkpoints per vehicle (same order as `vehicles`), events, props.
    std::shared_ptr<const LevelDef> level;
    /// The level's checkpoints, which every car's tracker shares (null: none).
    std::shared_ptr<const std::vector<LevelCheckpoint>> checkpoints;
    using Race = detail::RaceRuntime;
    /// By vehicle, like `vehicles`; behind pointers so that progress() and
    /// recordedInputs() references survive adding and removing vehicles.
    std::vector<std::unique_ptr<Race>> races;
    std::vector<WorldEvent> events;
    std::vector<ContactEvent> contacts;
    /// The Box2D contacts that began in this step and the event each adds
    /// its impulse to (PostSolve).
    std::vector<std::pair<b2Contact*, std::size_t>> contact_of;
    /// Our pairs that touch now, with how many Box2D contacts they touch
    /// through (a wall's chain is a fixture an edge).
    std::vector<std::pair<detail::TouchingPair, int>> touching;
    std::vector<SurfaceEvent> surface_changes;
    std::vector<ContactEndEvent> contact_ends;
    std::vector<ContactEvent> hits;
    /// The Box2D contacts of this step's hits and the hit each adds its impulse to.
    std::vector<std::pair<b2Contact*, std::size_t>> hit_of;
    std::vector<TriggerEvent> trigger_events;
    /// Inside World::step (EndContact reports an end only then: a car
    /// removed between steps is gone, not parted).
    bool stepping = false;
    std::shared_ptr<const detail::TriggerSet> triggers = std::make_shared<const detail::TriggerSet>();
    /// Which triggers each car's centre was in after the last step: a bit a
    /// trigger, `inside_words` words a car, in `vehicles` order (one flat
    /// list, so a restore copies it into the space it had: no allocation in
    /// the steps after).
    std::vector<std::uint64_t> inside;
    std::size_t inside_words = 0;
    bool insideBit(std::size_t car, std::size_t trigger) const {
        return (inside[car * inside_words + trigger / 64] >> (trigger % 64)) & 1u;
    }
    /// Room for `triggers` bits a car (a trigger added), the bits kept.
    void widenInside(std::size_t triggers);
    /// The game's numbers on walls, obstacles and props (a car's is on the car).
    std::vector<std::pair<BodyRef, std::uint64_t>> user_data;
    /// What `shape` at `xf`, colliding as `filter` does, overlaps or
    /// touches now (`count_touching`; else sinks into deeper than
    /// detail::kFitTolerance: what Box2D pushes apart), `self`'s fixtures left out
    /// (World::overlapsOf, overlapsAt).
    std::vector<BodyRef> overlapsWith(const b2Shape& shape, const b2Transform& xf, const b2Filter& filter,
                                      const b2Body* self, bool count_touching) const;
    /// The cars and props whose centre `takes` takes, of those `filter`
    /// reports (World::bodiesIn, bodiesNear).
    template <class Takes>
    std::vector<BodyRef> bodiesWhere(const QueryFilter& filter, Takes takes) const {
        std::vector<BodyRef> out;
        for (const auto& v : vehicles) {
            const BodyRef r{BodyKind::Vehicle, v->id};
            if (takes(v->state.position) && filter.reports(r, v->filter)) out.push_back(r);
        }
        for (std::size_t i = 0; i < props.size(); ++i) {
            const BodyRef r{BodyKind::Prop, static_cast<std::uint32_t>(i)};
            const b2Body* b = props[i].body;
            const Vec2 at{b->GetPosition().x, b->GetPosition().y};
            if (takes(at) && filter.reports(r, detail::fromB2(b->GetFixtureList()->GetFilterData())))
                out.push_back(r);
        }
        return out;
    }
    /// Whether the body is in the World now (a car present, a wall or
    /// obstacle of the level or added, a prop of the level).
    bool exists(const BodyRef& r) const;
    std::uint32_t walls_added = 0, obstacles_added = 0;  ///< code-added, numbered after the level's
    HeightFilter height_filter;
    /// By the level's region: whether it is a ramp (empty: the level has none,
    /// and the flight stage samples nothing).
    std::vector<bool> ramp_regions;
    /// By prop (World::props() order): its obstacle in the level.
    std::vector<std::uint32_t> prop_obstacle;
    /// How tall a wall, obstacle or prop is, m (0: taller than anything flies).
    double heightOf(const BodyRef& r) const;
    /// A car's flight: off a ramp's lip, in the air, landing (after the Box2D step).
    void stageFlight(VehicleRuntime& v);
    std::vector<detail::PropBody> props;
    bool recording = false;
    /// The game-side calls logged while recording (World::recordedCommands).
    std::vector<WorldCommand> commands;
    /// Logs a call when recording: `fill` sets the command's fields, and is
    /// not called otherwise (a game's tow every tick builds nothing then).
    template <typename Fill>
    void log(WorldCommand::Kind kind, Fill fill) {
        if (!recording) return;
        WorldCommand c;
        c.kind = kind;
        c.tick = tick;
        fill(c);
        commands.push_back(std::move(c));
    }
    std::vector<detail::StaticAddition> static_additions;
    /// The shapes on the static body (`statics`), and on the pieces' scratch
    /// body (refreshPieces): copies are made once (level_bodies.hpp).
    detail::StaticCopies copies, piece_copies;
    /// Neutral saves: the static body's shapes (the level's and the added
    /// ones) that each rebuild picks the near ones from, and that ray casts
    /// ask; made again whenever the statics change (refreshPieces), not
    /// lazily, so that const queries stay free of writes.
    detail::StaticPieces pieces;
    std::vector<std::int32_t> pieces_scratch;  ///< addNear's buffer
    void refreshPieces();
    /// A wall or obstacle added in code: on the static body now (Box2D's
    /// checks throw before anything is kept), kept for every rebuild.
    void keepStatic(detail::StaticAddition a);
    /// Sets the added statics (a restore), the pieces again if they differ.
    void setStaticAdditions(std::vector<detail::StaticAddition> a);
    /// Pairs that touched when the Box2D world was last rebuilt: their
    /// contacts begin again in the next step, and are not news.
    std::vector<detail::TouchingPair> still_touching;
    World::StageHook stage_hook;
    /// True while the stage hook runs: the World must not change under the
    /// stage that called it (the car it is in could be freed).
    bool in_hook = false;
    /// Neutral saves: the Box2D world is as rebuild() left it, untouched
    /// since (a restore just made it): the next step need not rebuild it
    /// again. Anything that could change it clears this (notInHook, which
    /// every such call makes, and the game's impulses and forces).
    mutable bool just_rebuilt = false;
    void notInHook(const char* call) const {
        just_rebuilt = false;
        if (in_hook)
            throw std::logic_error(std::string(call) + ": called from the stage hook (it must not change the World)");
    }

    /// Whether a body's contacts could go unexamined by Box2D's step (it
    /// sleeps, or is static); false for a body that is gone or disabled.
    bool mayTouch(const BodyRef& r) const;
    /// The touching pairs now (with those still to be found again).
    std::vector<detail::TouchingPair> touchingPairs() const;
    std::shared_ptr<WorldSnapshot::Data> snapshot() const;
    /// A fresh Box2D world holding exactly the snapshot's bodies, in a fixed
    /// order, and (unless bodies_only: saveState's case, the rest being as
    /// the snapshot has it) the rest of the snapshot's state.
    void rebuild(const WorldSnapshot::Data& s, bool bodies_only);
    /// WorldConfig::neutral_saves: the Box2D world rebuilt from the state
    /// now, as saveState rebuilds it by default (the start of every step).
    void canonicalise();
    /// canonicalise's buffer, kept between ticks (a shared_ptr: Data is
    /// defined below).
    std::shared_ptr<WorldSnapshot::Data> canonical;
    /// FNV-1a of the level's saveLevelText, for the state bytes (0: not yet
    /// worked out; the level is const, so racing threads agree).
    mutable std::atomic<std::uint64_t> level_hash{0};
    /// The state bytes' definitions: saveVehicle's text of a definition
    /// (holding it, so its address is not reused) and the definition read
    /// back from a text, so that a save or a restore of the same cars does
    /// not write or parse JSON again (45 µs a buggy). A few entries: cleared
    /// when they pass kDefinitionCache. The mutex: saveStateBytes is const.
    static constexpr std::size_t kDefinitionCache = 32;
    mutable std::mutex definitions_mutex;
    /// saveStateBytes's buffer, kept between saves (under definitions_mutex).
    mutable std::vector<std::uint8_t> bytes_scratch;
    mutable std::vector<std::pair<std::shared_ptr<const VehicleDef>, std::string>> definition_text;
    mutable std::vector<std::pair<std::string, std::shared_ptr<const VehicleDef>>> definition_read;
    std::string definitionText(const std::shared_ptr<const VehicleDef>& def) const;  // state_bytes.cpp
    std::shared_ptr<const VehicleDef> definitionRead(const std::string& text, std::size_t index) const;
    void stepProps();
    void stepRaces();
    /// Enter and leave events of the cars' centres against the triggers.
    void stepTriggers();
    /// End events for the pairs still touching at the last rebuild that
    /// Box2D looked at in this step and did not find again: they parted.
    void endPartedPairs();
    /// Puts vehicle i down at a pose, moving (reset and respawn), the call's
    /// name in errors and `kind` in the recording; its race progress as it was.
    void placeVehicle(std::size_t i, const char* call, WorldCommand::Kind kind, Pose pose, Vec2 velocity,
                      double yaw_rate);
    /// Holds a vehicle gone non-finite and reports it (a Held event).
    void holdVehicle(VehicleRuntime& v);
    /// Holds every prop gone non-finite (PropHeld events); keeps the others'
    /// last finite transforms.
    void checkProps();
};

/// What WorldSnapshot holds: the whole simulation state of a World at a
/// tick (not its settings: the stage hook stays as it is).
struct WorldSnapshot::Data {
    std::uint64_t world_serial = 0;
    std::uint64_t tick = 0;
    VehicleId next_id = 1;
    std::vector<detail::VehicleSnapshot> vehicles;
    std::vector<detail::RaceRuntime> races;
    std::vector<detail::BodyMotion> props;
    std::vector<std::pair<bool, b2Transform>> props_held;  ///< held, last finite transform
    std::vector<b2Transform> props_previous;              ///< before the last step
    std::size_t static_additions = 0;
    /// The additions themselves (saveState's snapshots, not the step's
    /// canonical rebuild): a restore forward past an addition that a
    /// restore back had dropped (a replay's seek) gets it again.
    std::vector<detail::StaticAddition> additions;
    std::uint32_t walls_added = 0, obstacles_added = 0;
    std::vector<std::optional<SurfaceDef>> surfaces;
    std::vector<detail::TouchingPair> touching;
    std::vector<WorldEvent> events;
    std::vector<ContactEvent> contacts;
    std::vector<SurfaceEvent> surface_changes;
    std::vector<ContactEndEvent> contact_ends;
    std::vector<ContactEvent> hits;
    std::vector<TriggerEvent> trigger_events;
    std::shared_ptr<const detail::TriggerSet> triggers;
    std::vector<std::uint64_t> inside;
    std::size_t inside_words = 0;
    bool recording = false;
    std::size_t commands = 0;  ///< the command log's length then
};

}  // namespace traction
