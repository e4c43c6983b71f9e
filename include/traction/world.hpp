#pragma once
// The simulation a game embeds: a top-down world stepped at a fixed tick,
// holding vehicles, walls and obstacles on a Ground. No Box2D type appears
// here (pimpl): the game includes only traction's own types.
//
// One tick (World::step) runs named stages in order, like MuJoCo's mj_step:
//   inputs → surfaces → loads → drivetrain → tyre forces → Box2D step → events
//
// Hostile values: every call either takes a value Box2D can use or throws
// std::invalid_argument naming it (coordinates within ±limits::kWorldExtent,
// sizes and gaps as traction/limits.hpp says); a definition is checked by
// validateVehicle (LoadError). A vehicle or prop whose state still goes
// non-finite during a step is held where it last was finite, reported by a
// Held event, and no longer touches anything (as MuJoCo's mj_checkPos resets
// a bad state instead of simulating it).
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "traction/driver_input.hpp"
#include "traction/ground.hpp"
#include "traction/input_tape.hpp"
#include "traction/level.hpp"
#include "traction/level_geometry.hpp"
#include "traction/limits.hpp"
#include "traction/vec2.hpp"
#include "traction/vehicle_def.hpp"
#include "traction/vehicle_state.hpp"

namespace traction {

/// Tick rates a World accepts, Hz. Box2D moves a body at most 2 m per step
/// (b2_maxTranslation): a tick below 60 Hz takes Box2D steps of at most
/// 1/60 s, so no car is held below 432 km/h at any tick rate (at 30 Hz it
/// was capped at 216 km/h until issue 34).
inline constexpr double kMinTickHz = 30.0;
inline constexpr double kMaxTickHz = 2000.0;

/// Most Box2D solver iterations a World takes per step (each costs the whole
/// solver again; Box2D's own examples use 8 and 3).
inline constexpr int kMaxSolverIterations = 100;

/// What the game-side calls take (std::invalid_argument beyond): a reset's
/// speed, m/s, and yaw rate, rad/s; an impulse's component, N·s; a force's, N.
inline constexpr double kMaxResetSpeed = 500.0;
inline constexpr double kMaxResetYawRate = 100.0;
inline constexpr double kMaxGameImpulse = 1e7;
inline constexpr double kMaxGameForce = 1e8;

/// A value outside its range makes the World constructor throw
/// std::invalid_argument. What a game tunes is tick_hz; the iterations are
/// Box2D 2.4's solver's (its own defaults), for stiffer pile-ups at a cost in
/// step time (docs/embedding.md).
struct WorldConfig {
    double tick_hz = 60.0;          ///< fixed ticks per second, [kMinTickHz, kMaxTickHz]
    // Advanced: Box2D's solver.
    int velocity_iterations = 8;    ///< Box2D velocity iterations, [1, kMaxSolverIterations]
    int position_iterations = 3;    ///< Box2D position iterations, [1, kMaxSolverIterations]
    /// Saves that never change the run (docs/embedding.md, "Neutral saves"):
    /// every step starts from a Box2D world rebuilt from the World's own
    /// state, as restoreState builds it, so the state hash after N ticks is
    /// the same whether the World saved at no tick, every tick or any, and
    /// whether it restored and re-simulated. It costs step time (a rebuild
    /// and a cold solver each tick) and gives other hashes than the default,
    /// so a run and its playback must agree on it (traction run --neutral).
    bool neutral_saves = false;
    /// Contact hit events (World::contactHits): two touching bodies closing
    /// at least this fast at a contact point, m/s (Box2D v3's
    /// hitEventThreshold). It changes no run, only what is reported. ≥ 0.
    double hit_speed_mps = 1.0;
};

struct Pose {
    Vec2 position;             ///< of the vehicle's centre of mass, m
    double heading_rad = 0.0;  ///< 0 faces +x, counter-clockwise
};

/// Between pose a (alpha 0) and b (alpha 1): positions along the line,
/// headings the short way round; alpha is clamped to [0, 1], NaN counts as 1.
Pose interpolate(const Pose& a, const Pose& b, double alpha);

/// Handle of a vehicle in a World; never reused within one World, except
/// that restoreState brings back the ids of its snapshot (ids handed out
/// after it come back: the state hash includes them).
using VehicleId = std::uint32_t;

/// Something that happened during a tick, reported by World::events().
struct WorldEvent {
    /// Held: the vehicle's state went non-finite in this tick; it is held at
    /// its last finite state (World::held) until resetVehicle. PropHeld: the
    /// same for the dynamic prop `prop`.
    enum class Kind { Checkpoint, Lap, Held, PropHeld };
    Kind kind = Kind::Checkpoint;
    std::uint64_t tick = 0;  ///< the tick it happened in (World::tick() after that step)
    VehicleId vehicle = 0;   ///< 0 for a prop's event
    int checkpoint = -1;     ///< the checkpoint crossed (the last one for a lap)
    int laps = 0;            ///< laps completed so far by this vehicle
    int prop = -1;           ///< PropHeld: the prop, in World::props() order
};

/// What a body in the world is, for contacts and queries.
enum class BodyKind : std::uint8_t {
    Vehicle,   ///< id: the VehicleId
    Wall,      ///< id: the level's wall index (walls added in code follow the level's)
    Obstacle,  ///< a static obstacle; id: the level's obstacle index (code-added ones follow)
    Prop,      ///< a dynamic prop; id: its index in World::props()
};

struct BodyRef {
    BodyKind kind = BodyKind::Wall;
    std::uint32_t id = 0;
    bool operator==(const BodyRef& o) const { return kind == o.kind && id == o.id; }
};

/// An impact that began in a tick (World::contacts()): two bodies came into
/// touch. `a` is the vehicle when one of them is (or the prop, prop against
/// wall); `normal` points from a to b.
struct ContactEvent {
    std::uint64_t tick = 0;   ///< the tick it began in (World::tick() after that step)
    BodyRef a, b;
    Vec2 point;               ///< where they touched, m (the mean of the contact points)
    Vec2 normal;              ///< unit, from a towards b
    /// How fast they closed along the normal when they met, m/s (≥ 0): what a
    /// crash sound or a damage model scales with.
    double approach_speed_mps = 0.0;
    /// The normal impulse the solver applied in that tick, N·s.
    double impulse_ns = 0.0;
};

/// Two bodies that stopped touching in a tick (World::contactEnds()): the
/// end of a pair a ContactEvent began, `a` and `b` as it had them. A pair
/// ends too when one of them is held or its filter stops it touching.
struct ContactEndEvent {
    std::uint64_t tick = 0;  ///< the tick it ended in
    BodyRef a, b;
};

/// A car that came into or went out of a trigger in a tick
/// (World::triggerEvents()): its centre crossed the trigger's outline.
struct TriggerEvent {
    enum class Kind : std::uint8_t { Enter, Leave };
    Kind kind = Kind::Enter;
    std::uint64_t tick = 0;  ///< the tick it happened in
    int trigger = 0;         ///< its index in World::triggers()
    VehicleId vehicle = 0;
};

/// What a ray cast or an area query reports (Box2D v3's b2QueryFilter): a
/// body whose category is in `mask` and whose own mask holds `category`,
/// and never the car `ignore` (its own feelers). The default reports every
/// body that touches anything.
struct QueryFilter {
    std::uint16_t category = kMaskAll;  ///< what the query counts as
    std::uint16_t mask = kMaskAll;      ///< the categories it reports
    VehicleId ignore = 0;               ///< a car it never reports (0: none; ids start at 1)
    /// Whether a body `body` with filter `f` is reported.
    bool reports(BodyRef body, const CollisionFilter& f) const {
        if (body.kind == BodyKind::Vehicle && body.id == ignore && ignore != 0) return false;
        return (f.category & mask) != 0 && (f.mask & category) != 0;
    }
};

/// A tyre that came onto another surface in a tick (World::surfaceChanges()).
struct SurfaceEvent {
    std::uint64_t tick = 0;
    VehicleId vehicle = 0;
    int tyre = 0;                          ///< traction::TyreIndex
    const SurfaceDef* from = nullptr;      ///< owned by the World's ground
    const SurfaceDef* to = nullptr;
    int region_from = -1, region_to = -1;  ///< GroundSample::region
};

/// A wall or static obstacle a game added (World::addWall, addStaticBox,
/// addStaticCircle): what a renderer draws beside the level's own.
struct AddedStatic {
    enum class Kind { Wall, Box, Circle } kind = Kind::Wall;
    std::vector<Vec2> points;  ///< a wall's, m
    bool loop = false;         ///< a wall's
    Vec2 center, size;         ///< a box's (size: full sides, m) or a circle's centre
    double angle_rad = 0.0;    ///< a box's
    double radius = 0.0;       ///< a circle's, m
    BodyRef body;              ///< what contacts and rays report it as
    CollisionFilter filter;    ///< its category (kCategoryStatic unless given) and mask
};

/// The first thing a ray met (World::rayCast).
struct RayHit {
    BodyRef body;
    Vec2 point;             ///< m
    Vec2 normal;            ///< unit, facing the ray
    double fraction = 0.0;  ///< along the ray, 0 at its start, 1 at its end
};

/// What a stage hook (World::setStageHook) may change in a car's tick, after
/// the drivetrain and before the tyre forces. It starts as the model has it.
struct StageControl {
    /// The torque the drivetrain sends to the driven wheels together, N·m
    /// (a damaged engine sends less, a boost more). Finite.
    double drive_torque_nm = 0.0;
    /// Per tyre (TyreIndex order), multiplies the brake force the driver's
    /// pedal and handbrake ask for: 1 as asked, 0 none (a game-side ABS, brake
    /// fade). Within [0, kMaxStageScale].
    std::array<double, 4> brake_scale{1.0, 1.0, 1.0, 1.0};
    /// Per tyre, multiplies the road's adhesion under it: a puncture, a
    /// damaged wheel. Within [0, kMaxStageScale].
    std::array<double, 4> grip_scale{1.0, 1.0, 1.0, 1.0};
};
/// The largest StageControl scale: a value beyond, or a non-finite one,
/// holds the car (a Held event), as a non-finite state does.
inline constexpr double kMaxStageScale = 4.0;

/// A World's whole simulation state at one tick (World::saveState): every
/// body's motion, every car's state, input and definition, race progress,
/// props, the walls added in code, the surfaces setSurface changed, the last
/// step's events. Opaque; copies share it (cheap); only the World that made
/// it can restore it.
class WorldSnapshot {
public:
    WorldSnapshot() = default;
    bool empty() const { return !data_; }
    /// The tick it was taken at (0 for an empty one).
    std::uint64_t tick() const;

private:
    friend class World;
    struct Data;
    std::shared_ptr<const Data> data_;
};

/// A vehicle's progress round a level's checkpoint loop.
struct RaceProgress {
    int next_checkpoint = 0;     ///< the checkpoint to cross next
    int laps = 0;                ///< laps completed
    std::uint64_t lap_start_tick = 0;  ///< when the current lap began (0: at the start)
};

/// A game-side call that a recording World logged (World::setRecording):
/// with the input tapes, everything a replay needs to play a match back bit
/// for bit (traction/replay.hpp's recordReplay; docs/replay-format.md,
/// "Events"). Plain data; which fields mean something depends on the kind.
struct WorldCommand {
    enum class Kind : std::uint8_t {
        AddVehicle,     ///< def, pose (the car's id: car)
        RemoveVehicle,  ///< car, its recorded tape (it goes with the car), def and the pose it was added at
        Impulse,        ///< car, vector (N·s), at
        Force,          ///< car, vector (N), at
        Reset,          ///< car, pose, vector (velocity, m/s), yaw_rate
        Respawn,        ///< the same, the race going on
        Retune,         ///< car, def (setVehicleDefinition)
        SetSurface,     ///< surface, values
        ResetSurface,   ///< surface
        Wall,           ///< points, loop, filter
        Box,            ///< center, size, angle_rad, filter
        Circle,         ///< center, radius, filter
        Filter,         ///< car, filter (setCollisionFilter)
    };
    Kind kind = Kind::Impulse;
    /// World::tick() when the call was made: it acts before that tick's step.
    std::uint64_t tick = 0;
    VehicleId car = 0;
    Vec2 vector;                 ///< impulse N·s, force N, or a reset's velocity m/s
    std::optional<Vec2> at;      ///< the world point of an impulse or force, m
    Pose pose;                   ///< add, reset, respawn
    double yaw_rate = 0.0;       ///< reset, respawn, rad/s
    std::shared_ptr<const VehicleDef> def;  ///< add, retune
    InputTape tape;              ///< remove: the car's recorded inputs
    std::string surface;         ///< set and reset surface: the level's name for it
    SurfaceDef values;           ///< set surface
    std::vector<Vec2> points;    ///< wall
    bool loop = false;           ///< wall
    Vec2 center, size;           ///< box (size: full sides, m), circle (center)
    double angle_rad = 0.0;      ///< box
    double radius = 0.0;         ///< circle, m
    CollisionFilter filter;      ///< wall, box, circle, and a car's (Filter)
};

class World {
public:
    /// The ground is shared: several worlds (or replays) may use one level.
    explicit World(std::shared_ptr<const Ground> ground, WorldConfig config = {});
    /// A world built from a level: its painted ground, walls, obstacles and
    /// props, and its checkpoints for every vehicle added.
    explicit World(std::shared_ptr<const LevelDef> level, WorldConfig config = {});
    ~World();
    World(const World&) = delete;
    World& operator=(const World&) = delete;

    /// How addVehicle puts down a car that does not fit where it is asked
    /// to go: its body overlapping or touching a wall, an obstacle, a prop or
    /// another car it collides with (Box2D pushes such a car out over the
    /// first steps, and out through a wall if that is nearest: 57 of 256 cars
    /// on one spawn ended outside the city, issue 37).
    enum class Placement : std::uint8_t {
        Exact,    ///< refused: std::invalid_argument naming what is in the way
        Nearest,  ///< moved to nearestFreePose (refused when there is none)
        Overlap,  ///< put down as asked (a car made a ghost next by setCollisionFilter; a World never stepped)
    };
    /// How far Placement::Nearest looks for a free place, m.
    static constexpr double kPlacementSearch_m = 50.0;
    /// Adds a vehicle at rest. The definition is kept (shared, const) and
    /// checked by validateVehicle (throws LoadError naming the field); a pose
    /// outside ±limits::kWorldExtent or a heading that is not finite or beyond
    /// ±1e4 rad throws std::invalid_argument, and so does a pose where the car
    /// does not fit (overlapsAt), unless `placement` says otherwise. The
    /// command log (and a replay recorded from it) has the pose it was put at.
    VehicleId addVehicle(std::shared_ptr<const VehicleDef> def, Pose spawn, Placement placement = Placement::Exact);
    /// What a car of `def` put at `pose` now would sink into (its chassis
    /// box, the default collision filter): the walls, obstacles, props and
    /// cars in the way, in BodyKind then id order; empty where it fits. A
    /// shape it only touches is not in the way: Box2D's shapes have a 1 cm
    /// skin, and one sunk up to 1 cm into another's (a car resting against a
    /// wall sinks 5 mm) is not pushed out. Cars held (non-finite) and ghosts
    /// that touch no car are not in the way either.
    std::vector<BodyRef> overlapsAt(const VehicleDef& def, Pose pose) const;
    /// The nearest pose to `pose`, its heading kept, where a car of `def`
    /// fits: centres tried on rings out to `max_distance_m` (at most 200 m),
    /// nearest first, 0.25 m apart and then a tenth of their radius apart
    /// (as far apart along a ring), on a ring from straight behind the car
    /// round both ways; a centre the straight line to which from
    /// `pose` crosses a wall or static obstacle is never taken (a car is not
    /// moved through a wall). nullopt when there is none.
    std::optional<Pose> nearestFreePose(const VehicleDef& def, Pose pose,
                                        double max_distance_m = kPlacementSearch_m) const;
    /// The pose of the level's spawn `index` (throws std::out_of_range).
    Pose spawnPose(int index) const;
    /// The level this world was built from, or nullptr.
    const LevelDef* level() const;
    /// Removes a vehicle; false when there is none with that id.
    bool removeVehicle(VehicleId id);
    /// Whether a vehicle with this id is present (no allocation).
    bool hasVehicle(VehicleId id) const;
    /// Ids of the vehicles present, in the order they were added.
    std::vector<VehicleId> vehicles() const;
    /// The walls and static obstacles added so far, in the order added (a
    /// restore takes back those added after its save). Valid until the next
    /// call that adds one or restores.
    const std::vector<AddedStatic>& addedStatics() const;

    /// A static wall: a chain of segments (closed when loop). Throws
    /// std::invalid_argument unless it has 2 to limits::kMaxWallPoints points
    /// (3 for a loop) within the world extent, each at least
    /// limits::kMinWallPointGap from the one before it as floats (and, for a
    /// loop, the last from the first).
    /// `filter`: its collision category and mask (docs/embedding.md,
    /// "Collision filters"); the category must not be 0.
    void addWall(const std::vector<Vec2>& points, bool loop, CollisionFilter filter = {});
    /// A static box (centre, size, angle) as an obstacle. Throws
    /// std::invalid_argument for a centre outside the world extent, a side
    /// outside [limits::kMinShapeSize, 2 × kWorldExtent] or an angle that is
    /// not finite or beyond ±1e4 rad.
    void addStaticBox(Vec2 center, Vec2 size, double angle_rad, CollisionFilter filter = {});
    /// A static circle obstacle; the same checks on its centre and radius.
    void addStaticCircle(Vec2 center, double radius, CollisionFilter filter = {});

    // ---- collision filters and user data ----
    /// A car's collision filter from now on (by default {kCategoryVehicle,
    /// kMaskAll}): a ghost car, {kCategoryVehicle, kMaskAll & ~kCategoryVehicle},
    /// passes through other cars but not through walls. Part of the car's
    /// state (snapshots and state bytes keep it) and of a recording (it
    /// changes the run). Throws std::invalid_argument for category 0,
    /// std::out_of_range for a bad id.
    void setCollisionFilter(VehicleId id, CollisionFilter filter);
    /// Any body's filter: a car's, a wall's or obstacle's (the level's or
    /// the one it was added with), a prop's. Throws std::out_of_range for a
    /// body there is none of.
    CollisionFilter collisionFilter(BodyRef body) const;
    /// A number the game keeps with a body (an entity id, a pointer cast to
    /// it); 0 until set. It changes nothing in the run and is in no hash: a
    /// car's goes with the car (snapshots and state bytes keep it), a wall's,
    /// obstacle's or prop's with the World (a restore leaves it). Throws
    /// std::out_of_range for a body there is none of.
    void setUserData(BodyRef body, std::uint64_t value);
    std::uint64_t userData(BodyRef body) const;

    // ---- triggers ----
    /// A trigger added in code after the level's (its shape checked as a
    /// level region's; throws std::invalid_argument naming the field, for an
    /// empty or taken name, or beyond limits::kMaxTriggers). Returns its
    /// index in triggers(). A restore takes back those added after its save.
    int addTrigger(const LevelTrigger& trigger);
    /// The level's triggers, then those added in code.
    const std::vector<LevelTrigger>& triggers() const;
    /// The index of the trigger named `name`, or -1.
    int findTrigger(const std::string& name) const;
    /// Whether the car's centre was inside the trigger after the last step.
    bool inTrigger(VehicleId id, int trigger) const;

    /// The input from the next tick on. Values are clamped to their ranges
    /// (throttle, brake, handbrake 0..1, steer −1..1); NaN counts as 0.
    void setInput(VehicleId id, const DriverInput& input);
    const DriverInput& input(VehicleId id) const;

    /// The state after the last tick. Throws std::out_of_range for a bad id.
    const VehicleState& state(VehicleId id) const;
    const VehicleDef& definition(VehicleId id) const;

    /// Advances one fixed tick. A vehicle or prop that goes non-finite is
    /// held (see WorldEvent::Kind::Held); the others go on unharmed.
    void step();
    /// Whether the vehicle is held after going non-finite (until resetVehicle).
    bool held(VehicleId id) const;
    /// The events of the last step (checkpoints crossed, laps completed).
    const std::vector<WorldEvent>& events() const;
    const RaceProgress& progress(VehicleId id) const;

    /// A dynamic prop's pose (for renderers); props in the level's obstacle order.
    struct PropState {
        Vec2 position;
        double angle_rad = 0.0;
        Vec2 velocity;
        double angular_velocity = 0.0;
        /// Its pose before the last step: interpolate(previous, {position,
        /// angle_rad}, alpha) draws it between ticks as interpolatedPose does a car.
        Pose previous;
    };
    std::vector<PropState> props() const;

    /// A 64-bit hash (FNV-1a) over everything that moves: every body's
    /// transform and velocity, engine and gearbox state, tyre states, race
    /// progress and the tick. Equal runs give equal hashes, in any process of
    /// the same build.
    std::uint64_t stateHash() const;

    /// Records the inputs each vehicle is stepped with, from now on, as a tape
    /// (ticks are this world's), and every game-side call that changes the
    /// run as a WorldCommand: cars added and removed, impulses, forces,
    /// resets, respawns, retunes, setSurface, walls and obstacles added.
    /// traction/replay.hpp's recordReplay turns both into a replay.
    void setRecording(bool on);
    bool recording() const;
    /// The calls logged since recording began, in the order made. A
    /// restoreState takes the log back to the snapshot's; restoreStateBytes
    /// starts it empty, as it does the tapes.
    const std::vector<WorldCommand>& recordedCommands() const;
    /// Where a vehicle was added (what a replay's car starts from).
    Pose addedPose(VehicleId id) const;
    /// The recorded tape of a vehicle (empty when not recording).
    const InputTape& recordedInputs(VehicleId id) const;
    /// Ticks done so far.
    std::uint64_t tick() const;
    /// Length of one tick, s.
    double dt() const;
    const WorldConfig& config() const;
    const Ground& ground() const;

    // ---- events of the last step (cleared at the start of each; no
    //      allocation once they have held their most) ----
    /// Impacts that began: vehicle against wall, obstacle, prop or vehicle,
    /// prop against wall, obstacle or prop.
    const std::vector<ContactEvent>& contacts() const;
    /// The same as contacts(), by Box2D v3's name.
    const std::vector<ContactEvent>& contactBegins() const { return contacts(); }
    /// Pairs that stopped touching (each a pair contacts() began).
    const std::vector<ContactEndEvent>& contactEnds() const;
    /// Hits: a touching pair whose bodies closed at least
    /// WorldConfig::hit_speed_mps fast at a contact point at the start of
    /// the tick (the first tick of an impact, and a hard knock between two
    /// bodies that already touch), one a pair a tick, with the fastest
    /// point's speed and where, and the normal impulse the solver gave the
    /// pair in the tick.
    const std::vector<ContactEvent>& contactHits() const;
    /// Tyres that came onto another surface (not the first sample of a car).
    const std::vector<SurfaceEvent>& surfaceChanges() const;
    /// Cars whose centre came into or went out of a trigger.
    const std::vector<TriggerEvent>& triggerEvents() const;

    // ---- queries (between steps; they do not change the world) ----
    /// The first wall, obstacle, prop or vehicle the segment from → to
    /// meets, of those the filter reports.
    std::optional<RayHit> rayCast(Vec2 from, Vec2 to, const QueryFilter& filter = {}) const;
    /// Vehicles and props whose centre lies in the box or the circle, of
    /// those the filter reports.
    std::vector<BodyRef> bodiesIn(const Aabb& box, const QueryFilter& filter = {}) const;
    std::vector<BodyRef> bodiesNear(Vec2 center, double radius_m, const QueryFilter& filter = {}) const;
    /// The walls, obstacles, props and other vehicles a vehicle's body
    /// overlaps or touches now (Box2D's shapes, their 1 cm skin included),
    /// those it collides with only, in BodyKind then id order: a car put
    /// where it does not fit (a replay refuses it, docs/replay-format.md).
    /// Throws std::out_of_range for an id not in the World.
    std::vector<BodyRef> overlapsOf(VehicleId id) const;
    /// The surface and slope at any point (the World's ground, with setSurface's changes).
    GroundSample surfaceAt(Vec2 point) const;
    /// The values the level's surface `index` grips with now (its index in
    /// LevelGround(level).surfaces(), the level's order): the level's own, or
    /// what setSurface gave it. Throws std::logic_error for a World without a
    /// level, std::out_of_range for an index beyond its surfaces. The
    /// reference stays good until the next setSurface or restore.
    const SurfaceDef& surfaceNow(std::size_t index) const;

    // ---- game-side forces (throw std::invalid_argument for non-finite values) ----
    /// An impulse on the car's body now (an explosion, a boost), N·s, at a
    /// world point (default: its centre of mass).
    void applyImpulse(VehicleId id, Vec2 impulse_ns, std::optional<Vec2> at = std::nullopt);
    /// A force on the car's body for the next tick only, N (a tow, wind).
    void applyForce(VehicleId id, Vec2 force_n, std::optional<Vec2> at = std::nullopt);

    // ---- runtime tuning ----
    /// Changes a surface of the World's level from the next tick (rain makes
    /// asphalt wet): every point painted `name` grips as `values` says (its
    /// name stays). Throws std::invalid_argument for a world without a level,
    /// a name the level has not, or values validateLevel would refuse.
    void setSurface(const std::string& name, const SurfaceDef& values);
    /// The surface as the level has it again.
    void resetSurface(const std::string& name);

    /// A car's definition from the next tick on, the car going on as it is
    /// (Jolt's runtime-writable settings): engine, gears, tyres, brakes,
    /// assists, and also its mass and dimensions (the tyres then move to
    /// their new places, keeping the car's motion). A forward gear beyond
    /// the new gearbox's becomes its top gear. Checked as addVehicle's
    /// (LoadError naming the field, the car unchanged). state() and input()
    /// references stay good; a definition() reference to the old one does not
    /// (the World may have held its last owner).
    void setVehicleDefinition(VehicleId id, std::shared_ptr<const VehicleDef> def);

    /// Game code run in each car's tick between the drivetrain and the tyre
    /// forces (for assists, damage, a puncture): it sees the car's id, its
    /// state before the tick's tyre forces and its input, and may change the
    /// StageControl. Determinism contract: it is called once per car and
    /// tick, in the order of vehicles(), from World::step's thread; a
    /// replay gives the same result when the hook is a function of what it
    /// is given (and of game state that itself replays). Other cars' states
    /// are mid-tick: read only this one's. It must not change the World: a
    /// call that would (adding, removing, resetting or retuning a car, walls,
    /// surfaces, step, saveState, restoreState, setStageHook) throws
    /// std::logic_error out of step. An empty function removes it. Not part
    /// of a snapshot.
    using StageHook = std::function<void(VehicleId, const VehicleState&, const DriverInput&, StageControl&)>;
    void setStageHook(StageHook hook);

    // ---- rollback ----
    /// The state now, for restoreState. By default it also rebuilds Box2D's
    /// world from that state (its contacts and warm-starting caches are
    /// history that a snapshot cannot hold in Box2D 2.4), so that this world
    /// and one restored from the snapshot go on bit for bit alike: a run that
    /// saves can differ in the last bits from one that does not, and runs that
    /// save at the same ticks are equal. With WorldConfig::neutral_saves it
    /// changes nothing (every step rebuilds): saving is neutral. See
    /// docs/embedding.md.
    WorldSnapshot saveState();
    /// Back to a snapshot of this World: stepping on gives the same states,
    /// hashes and events as the run that saved it. Vehicles added since are
    /// gone, removed ones back, and the next id is the snapshot's; references
    /// from state(), input(), progress(), definition() and recordedInputs()
    /// taken before are invalid (saveState keeps them good). Throws
    /// std::invalid_argument for an empty snapshot or another World's.
    void restoreState(const WorldSnapshot& snapshot);

    /// The state now as bytes (docs/state-format.md): what a snapshot holds
    /// but the recorded tapes and the stage hook, little-endian, versioned,
    /// with a checksum, the level's content hash and every car's definition,
    /// so that restoreStateBytes brings it back into any World built from
    /// the same level with the same WorldConfig, in another process too.
    /// Changes nothing (it does not rebuild). Throws std::logic_error for a
    /// World built from a Ground alone (its surfaces have no names to write).
    std::vector<std::uint8_t> saveStateBytes() const;
    /// The same, carrying `extension` after the World's state under the one
    /// checksum: the bytes of a layer above the World that must travel with
    /// it (the AI drivers: traction/driver_set.hpp). The World does not read
    /// them; stateBytesExtension gives them back. An empty one writes bytes
    /// that differ from saveStateBytes() only in that field (since format version 3).
    std::vector<std::uint8_t> saveStateBytes(const std::vector<std::uint8_t>& extension) const;
    std::vector<std::uint8_t> saveStateBytes(const std::uint8_t* extension, std::size_t extension_size) const;
    /// The extension saveStateBytes carried in these bytes (empty for none,
    /// and for version 2 bytes), after checking the header and the checksum
    /// as restoreStateBytes does (std::invalid_argument naming what is
    /// wrong). Changes no World: a layer above checks its part with it
    /// before the World restores.
    static std::vector<std::uint8_t> stateBytesExtension(const std::uint8_t* data, std::size_t size);
    /// The cars the bytes hold, each with its definition (read and checked
    /// as restoreStateBytes reads them), in their order; changes nothing. A
    /// layer above finds what it needs for a car with it before the World
    /// restores (the drivers their courses).
    struct StateBytesCar {
        VehicleId id = 0;
        std::shared_ptr<const VehicleDef> def;
    };
    std::vector<StateBytesCar> stateBytesCars(const std::uint8_t* data, std::size_t size) const;
    /// One field of state bytes: its name, the scopes it is in and its own
    /// ("car 2.state.tyre front_left.load_n"; items of a list count from
    /// 1), and its value as text, every digit of it (a definition's JSON
    /// and the extension as their length and FNV-1a hash).
    struct StateBytesField {
        std::string name, value;
    };
    /// Every field the bytes hold, in their order, after checking the header
    /// and the checksum as restoreStateBytes does (std::invalid_argument
    /// naming what is wrong): what `traction diff A.state B.state` compares.
    /// Needs no World and no level.
    static std::vector<StateBytesField> stateBytesFields(const std::uint8_t* data, std::size_t size);
    /// Back to saved bytes: as restoreState, from then on the same states
    /// and hashes as the World that saved them (with neutral_saves, as any
    /// run of it). Recording goes on as the bytes say, with empty tapes.
    /// Truncated, corrupted, other-version, other-level or other-config
    /// bytes, and values a World would refuse, throw std::invalid_argument
    /// (LoadError for a car's definition) naming what is wrong, the World
    /// unchanged.
    void restoreStateBytes(const std::uint8_t* data, std::size_t size);

    // ---- interpolation for drawing between ticks ----
    /// The car's pose before the last step (its pose now for a car added or
    /// reset since).
    Pose previousPose(VehicleId id) const;
    /// Between previousPose (alpha 0) and the pose now (alpha 1), angles the
    /// short way round: what a game draws at a frame that falls between ticks.
    Pose interpolatedPose(VehicleId id, double alpha) const;

    /// Teleports a vehicle (e.g. a game's reset), at rest; a held vehicle
    /// takes part again. The pose is checked as addVehicle's (a bad one
    /// throws std::invalid_argument and changes nothing).
    void resetVehicle(VehicleId id, Pose pose);
    /// The same, moving: the body at `velocity` (m/s, world frame) turning at
    /// `yaw_rate` (rad/s), the wheels rolling with it.
    void resetVehicle(VehicleId id, Pose pose, Vec2 velocity, double yaw_rate = 0.0);
    /// A game's respawn (a car stuck or off the track put back): as
    /// resetVehicle, but the race goes on (laps, the next checkpoint and the
    /// lap's start stay; resetVehicle starts the race again). The move
    /// crosses no checkpoint.
    void respawnVehicle(VehicleId id, Pose pose, Vec2 velocity = {}, double yaw_rate = 0.0);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace traction
