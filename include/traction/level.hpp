#pragma once
// A level: where the asphalt, the mud and the ice are, plus walls, obstacles,
// spawns and checkpoints. Plain data, produced validated by the loader
// (traction/level_io.hpp, format in docs/level-format.md) and never changed
// afterwards; LevelGround (traction/level_ground.hpp) answers "which surface
// is at this point" from it, and the World builds its walls and props from it.
//
// Units: metres and degrees, as in the file. World x east, y north, angles
// counter-clockwise from +x (heading_deg 0 faces +x, 90 faces +y).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "traction/surface.hpp"
#include "traction/vec2.hpp"

namespace traction {

/// A designer's note kept with a level: a key starting with `_` in the file
/// (`"_comment": "…"`) and its value as compact JSON text. Tools ignore notes;
/// the level writer (saveLevelText) puts them back where they were read, so
/// an editor's round trip keeps them. A note inside a shape or slope object
/// (`"circle": {"_why": …}`) is kept with its element as `_circle._why`.
struct LevelNote {
    std::string key;   ///< starts with '_'
    std::string json;  ///< the value, compact JSON ("\"a string\"", ["two", "lines"], …)
    bool operator==(const LevelNote& o) const { return key == o.key && json == o.json; }
};
using LevelNotes = std::vector<LevelNote>;

/// The three shapes a region or an obstacle may have. Only the members of its
/// kind are meaningful.
enum class ShapeKind { Polygon, Circle, Rect };

struct LevelShape {
    ShapeKind kind = ShapeKind::Circle;
    /// Polygon corners in file order, m, either winding; concave allowed, never
    /// self-intersecting, at least 3, non-zero area (checked by the loader).
    std::vector<Vec2> points;
    Vec2 center;             ///< circle or rect centre, m
    double radius = 0.0;     ///< circle radius, m, > 0
    Vec2 size;               ///< rect full extent along its own x and y, m, both > 0
    double angle_deg = 0.0;  ///< rect rotation, degrees counter-clockwise
};

/// A sloped region: gravity pulls along `downhill_deg` with m·g·sin(grade).
struct LevelSlope {
    double grade_deg = 0.0;     ///< slope angle θ, degrees, [0, 45]
    double downhill_deg = 0.0;  ///< direction the ground falls towards, degrees
};

/// A ramp: a car whose centre leaves the region at its far edge, moving the
/// ramp's way, takes off (docs/physics.md, "Jumps"): it rises at its speed
/// along `heading_deg` times tan(angle_deg) and flies, the plane motion
/// going on, until it lands.
struct LevelRamp {
    double angle_deg = 15.0;   ///< take-off angle at the lip, degrees, (0, 60]
    double heading_deg = 0.0;  ///< the way up the ramp (towards the lip), degrees
};

/// One painted region. Regions paint in order: a later one covers an earlier
/// one where they overlap.
struct LevelRegion {
    std::string name;     ///< optional label for tools and designers ("" if none)
    int surface = 0;      ///< index into LevelDef::surfaces
    LevelShape shape;
    bool has_slope = false;
    LevelSlope slope;     ///< meaningful only when has_slope
    bool has_ramp = false;
    LevelRamp ramp;       ///< meaningful only when has_ramp
    LevelNotes notes = {};
};

/// Collision categories (Box2D's filter bits; World: "Collision filters"):
/// what each body is by default. Two bodies touch only when each one's
/// category is in the other's mask.
inline constexpr std::uint16_t kCategoryStatic = 0x0001;   ///< walls and static obstacles
inline constexpr std::uint16_t kCategoryVehicle = 0x0002;  ///< cars
inline constexpr std::uint16_t kCategoryProp = 0x0004;     ///< dynamic props
inline constexpr std::uint16_t kMaskAll = 0xFFFF;          ///< touches every category

/// A body's collision filter: the categories it is in and the ones it touches.
struct CollisionFilter {
    std::uint16_t category = kCategoryStatic;  ///< its category bits, not 0
    std::uint16_t mask = kMaskAll;             ///< the categories it touches
    /// Whether a body with this filter and one with `o` touch.
    bool touches(const CollisionFilter& o) const { return (category & o.mask) != 0 && (o.category & mask) != 0; }
    bool operator==(const CollisionFilter& o) const { return category == o.category && mask == o.mask; }
    bool operator!=(const CollisionFilter& o) const { return !(*this == o); }
};

/// A static chain of wall segments (Box2D chain shape in the World).
struct LevelWall {
    std::vector<Vec2> points;  ///< m, at least 2 (3 for a loop), no repeated neighbour
    bool loop = false;         ///< closes the last point back to the first
    CollisionFilter filter{kCategoryStatic, kMaskAll};  ///< the file's "category" and "mask"
    double friction = 0.3;     ///< contact friction against cars and props (Box2D), [0, 10]
    double restitution = 0.0;  ///< bounciness of its contacts, [0, 1] (Box2D takes the larger of two)
    /// How tall it is, m: a car flying higher passes over it. 0: taller
    /// than anything flies.
    double height_m = 0.0;
    LevelNotes notes = {};
};

/// A circle or rect in the way. Static when mass_kg is 0, else a dynamic prop
/// (cone, barrel) that the World slides on the ground with ground_friction.
struct LevelObstacle {
    LevelShape shape;              ///< ShapeKind::Circle or ShapeKind::Rect
    double mass_kg = 0.0;          ///< kg; 0 = static
    double friction = 0.5;         ///< contact friction against cars and walls (Box2D), —
    double ground_friction = 0.5;  ///< sliding friction μ of a prop on the ground: F = μ·m·g, —
    double restitution = 0.1;      ///< bounciness of contacts, [0, 1]
    /// The file's "category" (0 when it has none: kCategoryStatic for a
    /// static obstacle, kCategoryProp for a prop) and "mask".
    std::uint16_t category = 0;
    std::uint16_t mask = kMaskAll;
    double height_m = 0.0;         ///< m, as a wall's: 0 taller than anything flies
    LevelNotes notes = {};
};
/// The filter an obstacle's fixtures get: its category, or its kind's.
CollisionFilter obstacleFilter(const LevelObstacle& o);

struct LevelSpawn {
    Vec2 position;             ///< m, the car's centre
    double heading_deg = 0.0;  ///< degrees; 0 faces +x, 90 faces +y
    LevelNotes notes = {};
};

/// A line crossed in order; crossing the last completes a lap.
struct LevelCheckpoint {
    Vec2 a, b;  ///< ends of the segment, m, not the same point
    LevelNotes notes = {};
};

/// A named area that reports cars entering and leaving it (World::
/// triggerEvents): a pit lane, a boost pad, a finish line a game draws. It
/// has no body: nothing collides with it.
struct LevelTrigger {
    std::string name;  ///< not empty, unique in the level
    LevelShape shape;  ///< a polygon, circle or rect, as a region's
    LevelNotes notes = {};
};

/// The intended route round the checkpoint loop, for scripted drivers,
/// replays and tests: corners in driving order, joined by straight legs and
/// rounded with arcs of `corner_radius` tangent to both legs. Optional.
struct LevelDrivingLine {
    std::vector<Vec2> points;    ///< corner points, m; closed (last joins first)
    double corner_radius = 0.0;  ///< m, > 0
    LevelNotes notes = {};
};

/// A lap's target (medal) times, the optional "target_times" section: what
/// `traction play` shows beside the lap clock and judges a player's best lap
/// by. The editor sets them from the lap `traction laptime` predicts
/// (targetTimesFromLap); a designer may write their own.
struct LevelTargetTimes {
    double gold_s = 0.0;           ///< s, > 0
    double silver_s = 0.0;         ///< s, at least gold_s
    double bronze_s = 0.0;         ///< s, at least silver_s
    double predicted_lap_s = 0.0;  ///< the predicted lap they were set from, s; 0: not said
    std::string vehicle;           ///< the vehicle that lap was predicted for; "": not said
    LevelNotes notes = {};
};

/// A medal a lap earns, worst first.
enum class Medal { None, Bronze, Silver, Gold };
/// "gold", "silver", "bronze" or "none".
const char* medalName(Medal m);
/// The best medal a lap of `lap_s` earns (a time equal to a target earns it;
/// a lap of 0 or less, none: no lap yet).
Medal medalFor(const LevelTargetTimes& targets, double lap_s);

/// Ratios of the target times to the predicted lap, and the rounding: the
/// prediction is the racing AI's flying lap at full skill (an ideal a person
/// rarely matches), so gold asks a little more than it, silver and bronze
/// leave room for a player learning the track. The ratios are Trackmania's
/// medals against its author time (1.06, 1.2, 1.5), rounded up to 0.1 s.
struct TargetTimeRatios {
    double gold = 1.06;    ///< × the predicted lap
    double silver = 1.2;   ///< × the predicted lap
    double bronze = 1.5;   ///< × the predicted lap
    double round_s = 0.1;  ///< s, each target rounded up to a multiple of this
};

/// The targets for a predicted lap of `predicted_lap_s` (> 0), its vehicle
/// named: gold = ceil(1.06 × lap / 0.1) × 0.1 s, and so on.
LevelTargetTimes targetTimesFromLap(double predicted_lap_s, const std::string& vehicle,
                                    const TargetTimeRatios& ratios = {});

/// The kinds of scenery, the bundled library of decorations (docs/level-format.md,
/// "Scenery"). Appended only: a kind's name is the file's contract.
enum class SceneryKind { Tree, Stand, TyreStack, Building };

/// One kind of scenery: its name in the file and its footprint at scale 1.
struct SceneryKindDef {
    SceneryKind kind;
    const char* name;  ///< as in the file: "tree", "tyre_stack"
    double length_m;   ///< along the piece's own x axis (its rotation turns it), m
    double width_m;    ///< across it, m
    bool round;        ///< a circle of diameter length_m (a tree's crown, a stack of tyres), else a box
};

/// Every kind, in enum order.
const std::vector<SceneryKindDef>& sceneryKinds();
const SceneryKindDef& sceneryKindDef(SceneryKind kind);
/// The kind named `name`, or none.
std::optional<SceneryKind> findSceneryKind(const std::string& name);

/// A decoration: drawn by renderers, never touched by physics (the World
/// does not read scenery: no body, no contact, no ground).
struct LevelScenery {
    SceneryKind kind = SceneryKind::Tree;
    Vec2 position;             ///< the piece's centre, m
    double rotation_deg = 0.0; ///< degrees counter-clockwise
    double scale = 1.0;        ///< × the kind's footprint, (0, 100]
    LevelNotes notes = {};
};

/// The notes of one entry of the file's "surfaces" table.
struct LevelSurfaceNotes {
    std::string surface;  ///< the surface's name
    LevelNotes notes = {};
    bool operator==(const LevelSurfaceNotes& o) const { return surface == o.surface && notes == o.notes; }
};

struct LevelDef {
    std::string name;
    /// The built-in surfaces in their fixed order (a file's override replaces
    /// one in place), then the file's added surfaces, sorted by name.
    std::vector<SurfaceDef> surfaces;
    int default_surface = 0;  ///< index into surfaces: the ground outside every region
    std::vector<LevelRegion> regions;  ///< in paint order, first painted first
    std::vector<LevelWall> walls;
    std::vector<LevelObstacle> obstacles;
    std::vector<LevelSpawn> spawns;            ///< ordered: player 1 takes spawns[0]
    std::vector<LevelCheckpoint> checkpoints;  ///< in crossing order
    std::vector<LevelTrigger> triggers;        ///< in file order: a trigger's index is its place here
    LevelDrivingLine driving_line;             ///< empty points when the file has none
    std::vector<LevelScenery> scenery;         ///< decorations, in drawing order (later on top)
    std::optional<LevelTargetTimes> target_times;  ///< none when the file has no "target_times"
    LevelNotes notes;                          ///< the file's top-level notes
    std::vector<LevelSurfaceNotes> surface_notes;  ///< notes of "surfaces" entries (and the table's, as "")

    /// A surface's index by name, or -1.
    int findSurface(const std::string& surface_name) const;
};

/// Field by field, exact (doubles compared with ==, notes included): what a
/// round trip through the writer and the loader must keep.
bool operator==(const LevelShape& a, const LevelShape& b);
bool operator==(const LevelSlope& a, const LevelSlope& b);
bool operator==(const LevelRamp& a, const LevelRamp& b);
bool operator==(const LevelRegion& a, const LevelRegion& b);
bool operator==(const LevelWall& a, const LevelWall& b);
bool operator==(const LevelObstacle& a, const LevelObstacle& b);
bool operator==(const LevelSpawn& a, const LevelSpawn& b);
bool operator==(const LevelCheckpoint& a, const LevelCheckpoint& b);
bool operator==(const LevelTrigger& a, const LevelTrigger& b);
bool operator==(const LevelDrivingLine& a, const LevelDrivingLine& b);
bool operator==(const LevelScenery& a, const LevelScenery& b);
bool operator==(const LevelTargetTimes& a, const LevelTargetTimes& b);
bool operator==(const LevelDef& a, const LevelDef& b);
inline bool operator!=(const LevelDef& a, const LevelDef& b) { return !(a == b); }

}  // namespace traction
