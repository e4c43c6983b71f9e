#pragma once
// Every limit the loaders and the World enforce, in one place; docs/limits.md
// gives the reason for each. A value past a limit is an error with a message
// naming the file and the JSON path (LoadError) or, for a World call,
// std::invalid_argument: never a clamp, a crash inside Box2D or a hang.
//
// Box2D works in single-precision floats, the loaders in doubles: the limits
// are chosen so that whatever passes them is still meaningful as a float.
#include <cstddef>
#include <cstdint>

namespace traction::limits {

// ---- files -----------------------------------------------------------------

/// Largest file a loader reads (level, vehicle, engine, replay), bytes: 64 MiB.
/// A day-long hand-driven replay at 60 Hz is about 15 MB.
inline constexpr std::uint64_t kMaxFileBytes = std::uint64_t{64} << 20;
/// Deepest nesting of arrays and objects in a JSON file. The formats need 5.
inline constexpr int kMaxJsonDepth = 64;
/// Values (objects, arrays, numbers, strings, true/false/null) one JSON file
/// may hold, counted before it is parsed: 4 million, twice a day-long
/// hand-driven replay's. A 64 MiB level of 22 million empty objects took
/// 19.6 s and 2.3 GB to be accepted (issue 24).
inline constexpr std::size_t kMaxJsonValues = 4000000;
/// Longest piece of the file quoted back in a message (a key, a name), in
/// characters; longer ones are cut and end in "…".
inline constexpr std::size_t kMaxQuotedChars = 60;

// ---- the world -------------------------------------------------------------

/// Every coordinate of a level (points, centres, spawns, checkpoints) and
/// every pose given to a World lies within ±kWorldExtent m on both axes. A
/// float there still resolves 1 mm (2^-10 m), a fifth of Box2D's linear slop.
inline constexpr double kWorldExtent = 10000.0;
/// Nearest two neighbouring wall points may be, m, measured between the float
/// points Box2D is given: twice Box2D's linear slop (0.005 m), which its chain
/// shapes assert.
inline constexpr double kMinWallPointGap = 0.01;
/// Smallest circle radius or rect side of an obstacle or static shape, m: a
/// dynamic prop's area must stay well above FLT_EPSILON for Box2D's mass
/// computation, and a shape far below Box2D's 1 cm skin does not collide sensibly.
inline constexpr double kMinShapeSize = 0.05;
/// A dynamic prop's mass, kg (0 makes an obstacle static).
inline constexpr double kMinPropMass = 0.1;
inline constexpr double kMaxPropMass = 100000.0;
/// A contact's friction coefficient, and a prop's ground friction.
inline constexpr double kMaxFriction = 10.0;
/// A wall's or obstacle's height, m (0: taller than anything flies): a
/// kilometre is more than any jump.
inline constexpr double kMaxStaticHeight = 1000.0;

// ---- levels ----------------------------------------------------------------

inline constexpr std::size_t kMaxRegions = 100000;
/// Cells of one Tiled tile layer, checked before they are decoded (4 bytes
/// each: 16 MB): 2048 × 2048 tiles, a 20 km map at 10 m a tile.
inline constexpr std::size_t kMaxTileCells = 2048 * 2048;
inline constexpr std::size_t kMaxWalls = 10000;
inline constexpr std::size_t kMaxObstacles = 10000;
inline constexpr std::size_t kMaxSpawns = 256;
inline constexpr std::size_t kMaxCheckpoints = 1000;
/// Triggers a level or a World may have: every car tests each one every
/// tick (a bounding box first), so 256 cars and 1000 triggers are 256,000
/// box tests a tick.
inline constexpr std::size_t kMaxTriggers = 1000;
/// Scenery pieces: drawn every frame (a box or a circle each, culled by the
/// view), never simulated; 10,000 trees is a forest.
inline constexpr std::size_t kMaxScenery = 10000;
/// A scenery piece's scale, × its kind's footprint: a 100× tree is 600 m.
inline constexpr double kMaxSceneryScale = 100.0;
/// A target time, s: a day.
inline constexpr double kMaxTargetTime = 86400.0;
/// Points of one region polygon, one wall, or the driving line.
inline constexpr std::size_t kMaxPolygonPoints = 100000;
inline constexpr std::size_t kMaxWallPoints = 100000;
inline constexpr std::size_t kMaxDrivingLinePoints = 10000;
/// Points of all region polygons and all walls together: bounds the spawn
/// checks (each spawn against every wall segment) and the ground's grid.
inline constexpr std::size_t kMaxLevelPoints = 1000000;
/// The per-tick cost of the ground: polygon points one surface sample (a
/// wheel, each tick) may have to test, where regions' outlines pass through
/// the same cell of the ground's grid (a circle or rect counts 1). One
/// 100,000-point region is 100,000; ten stacked ones were 1,000,000 and cost
/// about 1 ms a wheel (issue 24). Checked by validateLevel.
inline constexpr std::size_t kMaxSamplePoints = 200000;

// ---- vehicles ----------------------------------------------------------------

/// The car's mass, kg; sizes (length, width, axle distances, heights), m.
inline constexpr double kMinVehicleMass = 1.0;
inline constexpr double kMaxVehicleMass = 100000.0;
inline constexpr double kMinVehicleSize = 0.1;
inline constexpr double kMaxVehicleSize = 100.0;
/// Yaw inertia, kg·m² (0 derives it from the mass and the footprint).
inline constexpr double kMaxYawInertia = 1e8;
/// Tyre radius and width, m; mass, kg; spin inertia, kg·m²; peak friction.
inline constexpr double kMinTyreSize = 0.01;
inline constexpr double kMaxTyreSize = 5.0;
inline constexpr double kMinTyreMass = 0.01;
inline constexpr double kMinSpinInertia = 1e-4;
inline constexpr double kMaxSpinInertia = 1000.0;
inline constexpr double kMaxPeakMu = 10.0;
/// Engine speeds, rpm; torque and engine braking, N·m; gear ratios.
inline constexpr double kMaxRpm = 100000.0;
inline constexpr double kMaxTorque = 100000.0;
inline constexpr double kMaxRatio = 100.0;
/// Drag: areas m², coefficients, air density kg/m³.
inline constexpr double kMaxArea = 1000.0;
inline constexpr double kMaxDragCoefficient = 10.0;
inline constexpr double kMaxAirDensity = 100.0;
/// Brakes: stopping distance m, speed m/s, deceleration m/s² (100 g).
inline constexpr double kMaxStoppingDistance = 10000.0;
inline constexpr double kMaxSpeed = 1000.0;
inline constexpr double kMaxDeceleration = 1000.0;
/// Steering rate, degrees per second.
inline constexpr double kMaxSteerRate = 10000.0;

// ---- replays -----------------------------------------------------------------

/// Defaults of ReplayLimits (traction/replay.hpp), which a caller may raise.
/// Each car is five Box2D bodies and four joints; 256 fill a grid of any level.
inline constexpr std::size_t kDefaultMaxCars = 256;
/// Simulated time of one replay, s: an hour is a long race; at 2000 Hz it is
/// 7.2 million ticks.
inline constexpr double kDefaultMaxReplaySeconds = 3600.0;

}  // namespace traction::limits
