#include "traction/level_driving_line.hpp"

#include <algorithm>
#include <cmath>

namespace traction {

namespace {

Vec2 unit(Vec2 v) {
    const double len = v.length();
    return len > 0.0 ? v * (1.0 / len) : Vec2{1.0, 0.0};
}

// Steps of at most `step` over a length (at least one).
int stepsFor(double length, double step) {
    return std::max(1, static_cast<int>(std::ceil(length / std::max(step, 1e-3))));
}

}  // namespace

std::vector<DrivingCorner> drivingLineCorners(const LevelDrivingLine& line) {
    const std::size_t n = line.points.size();
    std::vector<DrivingCorner> corners;
    if (n < 3) return corners;
    corners.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2 prev = line.points[(i + n - 1) % n];
        const Vec2 here = line.points[i];
        const Vec2 next = line.points[(i + 1) % n];
        const Vec2 d_in = unit(here - prev);
        const Vec2 d_out = unit(next - here);
        DrivingCorner c;
        c.corner = here;
        c.turn_rad = std::atan2(cross(d_in, d_out), dot(d_in, d_out));
        c.tangent_length = line.corner_radius * std::tan(0.5 * std::fabs(c.turn_rad));
        c.entry = here - d_in * c.tangent_length;
        c.exit = here + d_out * c.tangent_length;
        // The centre lies on the inside of the turn, a radius from the entry.
        const Vec2 left{-d_in.y, d_in.x};
        c.center = c.entry + left * (c.turn_rad >= 0.0 ? line.corner_radius : -line.corner_radius);
        corners.push_back(c);
    }
    return corners;
}

std::vector<Vec2> drivingLinePath(const LevelDrivingLine& line, double step_m) {
    const std::vector<DrivingCorner> corners = drivingLineCorners(line);
    std::vector<Vec2> path;
    const std::size_t n = corners.size();
    for (std::size_t i = 0; i < n; ++i) {
        // Straight leg from this corner's exit to the next corner's entry...
        const DrivingCorner& c = corners[i];
        const DrivingCorner& d = corners[(i + 1) % n];
        const Vec2 leg = d.entry - c.exit;
        const int straight = stepsFor(leg.length(), step_m);
        for (int k = 0; k < straight; ++k) path.push_back(c.exit + leg * (static_cast<double>(k) / straight));
        // ...then round the next corner.
        const double arc_length = std::fabs(d.turn_rad) * line.corner_radius;
        if (arc_length <= 0.0) continue;
        const int arc = stepsFor(arc_length, step_m);
        const Vec2 r0 = d.entry - d.center;
        const double a0 = std::atan2(r0.y, r0.x);
        for (int k = 0; k < arc; ++k) {
            const double a = a0 + d.turn_rad * (static_cast<double>(k) / arc);
            path.push_back(d.center + Vec2{std::cos(a), std::sin(a)} * line.corner_radius);
        }
    }
    return path;
}

double drivingLineLength(const LevelDrivingLine& line) {
    const std::vector<DrivingCorner> corners = drivingLineCorners(line);
    double total = 0.0;
    for (std::size_t i = 0; i < corners.size(); ++i) {
        const DrivingCorner& c = corners[i];
        const DrivingCorner& d = corners[(i + 1) % corners.size()];
        total += (d.entry - c.exit).length() + std::fabs(c.turn_rad) * line.corner_radius;
    }
    return total;
}

}  // namespace traction
