#pragma once
// A new raceable level from a seed (`traction generate`, RaceEnv(level="random");
// docs/level-format.md, "Generated levels"): a closed centreline from a seeded
// random process, the track built on it by the editor's track geometry
// (traction/track_shape.hpp: the surface, the walls, the checkpoints, the grid,
// the driving line), and the style's surfaces painted over it. A pure
// function of its options: the same options give the same LevelDef, and so
// the same file, on every machine and compiler (integer random stream,
// portable trigonometry, nothing from a clock or libm's transcendentals).
// Every level it returns passes validateLevel and has no drivability warning.
#include <cstdint>
#include <optional>
#include <string>

#include "traction/level.hpp"

namespace traction {

/// What a generated level looks like.
enum class TrackStyle {
    Circuit,  ///< asphalt, 11–15 m wide, wide grass verges, sweepers and hairpins
    Rally,    ///< dirt, 8–11 m wide, narrow verges, twistier; gravel, mud and ice stretches
    City,     ///< asphalt streets at right angles, kerbs, building walls close to the road
};

/// "circuit", "rally", "city".
const char* trackStyleName(TrackStyle style);
/// The style of that name, or none.
std::optional<TrackStyle> trackStyleFromName(const std::string& name);

struct GenerateOptions {
    std::uint64_t seed = 0;
    TrackStyle style = TrackStyle::Circuit;
    /// The centreline's length, m, within [kMinGeneratedLength, kMaxGeneratedLength];
    /// 0: the style's own (circuit 1000 m, rally 1200 m, city 900 m).
    double length_m = 0.0;
};

constexpr double kMinGeneratedLength = 400.0;   ///< m: a grid and 8 checkpoints fit
constexpr double kMaxGeneratedLength = 5000.0;  ///< m: well inside the world extent

/// The style's length when options.length_m is 0, m.
double defaultGeneratedLength(TrackStyle style);

/// The level for these options. Throws std::invalid_argument for a length
/// out of range (naming it); never for a seed.
LevelDef generateLevel(const GenerateOptions& options);

}  // namespace traction
