#include "traction/render/scene.hpp"

#include <cmath>

#include "traction/physics/constants.hpp"
#include "traction/surface.hpp"

namespace traction::render {

namespace {

constexpr double kTwoPi = 2.0 * physics::kPi;

Vec2 lerp(Vec2 a, Vec2 b, double t) { return a + (b - a) * t; }

// Angles the short way round, rad.
double lerpAngle(double a, double b, double t) {
    double d = std::fmod(b - a, kTwoPi);
    if (d > 0.5 * kTwoPi) d -= kTwoPi;
    if (d < -0.5 * kTwoPi) d += kTwoPi;
    return a + d * t;
}

// Whether two surfaces grip alike (every value of the tyre model's; name and
// colour aside).
bool gripsAlike(const SurfaceDef& a, const SurfaceDef& b) {
    return a.adhesion == b.adhesion && a.rolling_resistance == b.rolling_resistance &&
           a.sink_drag_per_mps == b.sink_drag_per_mps && a.sliding_adhesion == b.sliding_adhesion;
}

// The name a level's surface shows now: its own, or, when setSurface made
// it grip as a built-in surface does (rain: asphalt as wet_asphalt), that one's.
std::string nameNow(const SurfaceDef& level_own, const SurfaceDef& now) {
    if (gripsAlike(level_own, now)) return level_own.name;
    for (const SurfaceDef& b : builtinSurfaces())
        if (gripsAlike(b, now)) return b.name;
    return level_own.name;
}

}  // namespace

SceneSnapshot captureScene(const World& world) {
    SceneSnapshot s;
    s.tick = world.tick();
    s.time_s = static_cast<double>(world.tick()) * world.dt();
    // The level's surfaces as they are now (setSurface's changes).
    const LevelDef* level = world.level();
    std::vector<std::string> names;
    if (level) {
        s.surface_colors.reserve(level->surfaces.size());
        names.reserve(level->surfaces.size());
        for (std::size_t i = 0; i < level->surfaces.size(); ++i) {
            const SurfaceDef& now = world.surfaceNow(i);
            s.surface_colors.push_back(now.color);
            names.push_back(nameNow(level->surfaces[i], now));
        }
    }
    auto surfaceName = [&](const SurfaceDef* t) {
        if (!t) return std::string();
        if (level)
            for (std::size_t i = 0; i < level->surfaces.size(); ++i)
                if (level->surfaces[i].name == t->name) return names[i];
        return t->name;
    };
    for (const VehicleId id : world.vehicles()) {
        const VehicleState& st = world.state(id);
        const VehicleDef& def = world.definition(id);
        CarSnapshot c;
        c.position = st.position;
        c.heading_rad = st.heading_rad;
        c.speed_mps = st.speed_mps;
        c.engine_rpm = st.engine_rpm;
        c.redline_rpm = def.engine.redline_rpm;
        c.gear = st.gear;
        c.length_m = def.body.length_m;
        c.width_m = def.body.width_m;
        // The World's body box has equal overhangs (src/world/vehicle_runtime.cpp).
        c.body_offset_m = 0.5 * (def.body.cg_to_front_axle_m - def.body.cg_to_rear_axle_m);
        c.tyre_length_m = 2.0 * def.tyres.radius_m;
        c.tyre_width_m = def.tyres.width_m;
        c.height_m = st.airborne ? st.height_m : 0.0;
        for (std::size_t i = 0; i < 4; ++i) {
            const TyreState& t = st.tyres[i];
            TyreSnapshot& ts = c.tyres[i];
            ts.position = t.position;
            ts.angle_rad = t.angle_rad;
            ts.skidding = t.saturated || t.sliding;
            ts.surface = surfaceName(t.surface);
        }
        s.cars.push_back(std::move(c));
    }
    for (const World::PropState& p : world.props()) s.props.push_back({p.position, p.angle_rad});
    s.statics = world.addedStatics();
    return s;
}

SceneSnapshot interpolateScene(const SceneSnapshot& a, const SceneSnapshot& b, double t) {
    if (a.cars.size() != b.cars.size() || a.props.size() != b.props.size()) return b;
    SceneSnapshot s = b;
    s.time_s = a.time_s + (b.time_s - a.time_s) * t;
    for (std::size_t i = 0; i < s.cars.size(); ++i) {
        CarSnapshot& c = s.cars[i];
        const CarSnapshot& ca = a.cars[i];
        c.position = lerp(ca.position, c.position, t);
        c.heading_rad = lerpAngle(ca.heading_rad, c.heading_rad, t);
        c.speed_mps = ca.speed_mps + (c.speed_mps - ca.speed_mps) * t;
        c.engine_rpm = ca.engine_rpm + (c.engine_rpm - ca.engine_rpm) * t;
        c.height_m = ca.height_m + (c.height_m - ca.height_m) * t;
        for (std::size_t k = 0; k < 4; ++k) {
            c.tyres[k].position = lerp(ca.tyres[k].position, c.tyres[k].position, t);
            c.tyres[k].angle_rad = lerpAngle(ca.tyres[k].angle_rad, c.tyres[k].angle_rad, t);
        }
    }
    for (std::size_t i = 0; i < s.props.size(); ++i) {
        s.props[i].position = lerp(a.props[i].position, b.props[i].position, t);
        s.props[i].angle_rad = lerpAngle(a.props[i].angle_rad, b.props[i].angle_rad, t);
    }
    return s;
}

}  // namespace traction::render
