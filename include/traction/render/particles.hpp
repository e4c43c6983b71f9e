#pragma once
// Surface particles (issue 31, item 6): dust off dirt and gravel, spray off
// wet tarmac, snow off snow, clods off mud, thrown by tyres that slip or
// roll fast. Each is a pure function of one scene (its time, each car's
// tyres, surfaces, speed and velocity), with no memory of earlier frames: a
// rolled-back frame, an interpolated one or a frame drawn twice shows the
// same particles, and their count is bounded by the cars' tyres. The game
// look draws them (SceneOptions::particles); the flat look, that tests and
// plots use, never does (docs/rendering.md, "Looks").
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "traction/render/scene.hpp"
#include "traction/surface.hpp"
#include "traction/vec2.hpp"

namespace traction::render {

enum class ParticleKind { Dust, Spray, Snow, Mud };

/// How one kind of surface throws particles: the per-surface data.
struct ParticleStyle {
    ParticleKind kind = ParticleKind::Dust;
    Rgb color;                     ///< the particle's colour
    std::uint8_t alpha = 160;      ///< its opacity when new, 0..255 (it fades to 0 over its life)
    double start_radius_m = 0.3;   ///< its radius when thrown, m
    double end_radius_m = 1.0;     ///< and at the end of its life, m (dust spreads, clods do not)
    double life_s = 1.0;           ///< how long one lasts, s
    int per_tyre = 8;              ///< the most alive behind one tyre at once (≤ kMaxParticlesPerTyre)
    double throw_mps = 2.0;        ///< how fast it leaves the tyre, against the car's way, m/s
    /// Rolling (not slipping) tyres throw none below start_speed_mps and
    /// every particle from full_speed_mps on (a slipping tyre throws every
    /// one whatever its speed), m/s.
    double start_speed_mps = 6.0, full_speed_mps = 22.0;
};

inline constexpr int kMaxParticlesPerTyre = 12;
/// The most particles one scene gives: 64 cars' tyres at kMaxParticlesPerTyre.
inline constexpr std::size_t kMaxParticles = 64 * 4 * kMaxParticlesPerTyre;

/// The particles a surface throws, by its name as a tyre reads it
/// (TyreSnapshot::surface: "dirt", "wet_dirt", "gravel" dust or clods,
/// "wet_asphalt" spray, "snow", "powder", "slush" snow, "mud" clods);
/// nullptr for one that throws none (dry asphalt, concrete, cobbles,
/// grass, ice, "" for a tyre in the air).
const ParticleStyle* particleStyle(const std::string& surface_name);

/// A particle as drawn: a disc on the ground.
struct Particle {
    Vec2 position;              ///< m
    double radius_m = 0.0;
    Rgb color;
    std::uint8_t alpha = 0;     ///< 1..255
    ParticleKind kind = ParticleKind::Dust;
};

/// How hard a tyre throws its surface's particles, 0..1: 1 while it
/// slips, else its car's speed between the style's start and full speeds.
double particleIntensity(const ParticleStyle& style, bool slipping, double speed_mps);

/// The particles of `scene` into `out` (cleared first; its room kept, so a
/// reused vector allocates nothing once warm): for each tyre on the ground
/// on a surface with a style, up to per_tyre particles, thrown at fixed
/// times (life_s / per_tyre apart) and each of them shown or not by a hash
/// of its throw and the tyre against the tyre's intensity now; at most
/// kMaxParticles.
void surfaceParticles(const SceneSnapshot& scene, std::vector<Particle>& out);

}  // namespace traction::render
