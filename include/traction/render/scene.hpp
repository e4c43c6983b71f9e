#pragma once
// What a frame shows, copied out of a World after a tick: each car's body,
// tyres and dials, and the props. Snapshots of two ticks interpolate, so a
// window can draw between fixed ticks.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "traction/vec2.hpp"
#include "traction/world.hpp"

namespace traction::render {

struct TyreSnapshot {
    Vec2 position;           ///< tyre centre, world, m
    double angle_rad = 0.0;  ///< tyre heading, world, rad
    /// Past its traction budget or spinning/locked this tick (leaves a skid mark).
    bool skidding = false;
    /// The surface under it ("" when unknown) as it grips now: the level's
    /// name, or for a surface World::setSurface gave a built-in surface's
    /// grip, that one's ("wet_asphalt" for the level's asphalt in the rain).
    std::string surface;
};

struct CarSnapshot {
    Vec2 position;               ///< centre of mass, m
    double heading_rad = 0.0;    ///< 0 faces +x, counter-clockwise
    double speed_mps = 0.0;
    double engine_rpm = 0.0;
    double redline_rpm = 6500.0;
    int gear = 1;                ///< −1 reverse, 0 neutral, 1..n
    double length_m = 4.8, width_m = 2.1;  ///< body, m
    /// Body centre ahead of the centre of mass along the heading, m (equal overhangs).
    double body_offset_m = 0.0;
    double tyre_length_m = 0.76, tyre_width_m = 0.28;  ///< tyre footprint drawn, m
    std::array<TyreSnapshot, 4> tyres{};               ///< by traction::TyreIndex
    /// Off a ramp, its body this high above the ground, m (0 on it): drawn
    /// a little larger, its shadow on the ground beside it.
    double height_m = 0.0;
};

struct PropSnapshot {
    Vec2 position;           ///< m
    double angle_rad = 0.0;
};

struct SceneSnapshot {
    std::uint64_t tick = 0;  ///< World::tick() when taken
    double time_s = 0.0;     ///< tick × dt, s
    std::vector<CarSnapshot> cars;    ///< in World::vehicles() order
    std::vector<PropSnapshot> props;  ///< in World::props() order
    /// The walls and obstacles the game added (World::addedStatics): they
    /// are not in the level the renderer caches.
    std::vector<AddedStatic> statics;
    /// Each of the level's surfaces' colour now (World::surfaceNow, the
    /// level's order): what setSurface gave it (rain darkens asphalt).
    /// Empty for a World without a level.
    std::vector<Rgb> surface_colors;
};

/// The world as it is after its last tick.
SceneSnapshot captureScene(const World& world);

/// Between two snapshots: positions and angles blended by t (0 gives a, 1
/// gives b; angles the short way round), dials and flags taken from b. When
/// they differ in cars or props, b.
SceneSnapshot interpolateScene(const SceneSnapshot& a, const SceneSnapshot& b, double t);

}  // namespace traction::render
