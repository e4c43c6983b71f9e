#include "traction/editor/level_measure.hpp"

#include <cmath>
#include <cstdio>

#include "traction/level_geometry.hpp"
#include "traction/physics/constants.hpp"

namespace traction::editor {

namespace {

// Calls f(a, b) for each wall segment.
template <typename F>
void eachWallSegment(const LevelDef& level, F f) {
    for (const LevelWall& w : level.walls) {
        const std::size_t n = w.points.size();
        for (std::size_t k = 0; k + 1 < n + (w.loop && n > 2 ? 1 : 0); ++k) f(w.points[k], w.points[(k + 1) % n]);
    }
}

Vec2 closestOnSegment(Vec2 p, Vec2 a, Vec2 b) {
    const Vec2 ab = b - a;
    const double len2 = dot(ab, ab);
    const double t = len2 > 0.0 ? std::fmax(0.0, std::fmin(1.0, dot(p - a, ab) / len2)) : 0.0;
    return a + ab * t;
}

}  // namespace

std::string rulerText(Vec2 a, Vec2 b) {
    const Vec2 d = b - a;
    double deg = physics::radToDeg(std::atan2(d.y, d.x));
    deg = std::round(deg * 10.0) / 10.0 + 0.0;
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.2f m at %.1f°", d.length(), deg);
    return buf;
}

std::optional<double> trackWidthAt(const LevelDef& level, Vec2 p, double reach_m) {
    double best = reach_m;
    Vec2 near;
    bool found = false;
    eachWallSegment(level, [&](Vec2 a, Vec2 b) {
        const Vec2 q = closestOnSegment(p, a, b);
        const double d = (q - p).length();
        if (d < best) {
            best = d;
            near = q;
            found = true;
        }
    });
    if (!found || best <= 0.0) return std::nullopt;
    // On from p, away from the nearest wall, to the first wall crossed.
    const Vec2 u = (p - near) * (1.0 / best);
    const Vec2 far = p + u * reach_m;
    double beyond = reach_m;
    bool hit = false;
    eachWallSegment(level, [&](Vec2 a, Vec2 b) {
        const Vec2 r = far - p, s = b - a;
        const double den = cross(r, s);
        if (den == 0.0) return;
        const double t = cross(a - p, s) / den, v = cross(a - p, r) / den;
        if (t > 1e-9 && t <= 1.0 && v >= 0.0 && v <= 1.0 && t * reach_m < beyond) {
            beyond = t * reach_m;
            hit = true;
        }
    });
    if (!hit) return std::nullopt;
    return best + beyond;
}

}  // namespace traction::editor
