#pragma once
// The checks a World call makes on its arguments before Box2D sees them:
// what passes is a value Box2D can take (traction/limits.hpp), what fails
// throws std::invalid_argument naming the call and the value. Internal.
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "json/json_reader.hpp"
#include "traction/level_geometry.hpp"
#include "traction/limits.hpp"
#include "traction/vec2.hpp"

namespace traction::detail {

/// Largest angle a World call takes, rad: a float still turns sensibly there.
inline constexpr double kMaxAngleRad = 1e4;

inline std::string describe(Vec2 p) {
    return "(" + jsonio::formatNumber(p.x) + ", " + jsonio::formatNumber(p.y) + ")";
}

/// What checkPoint and checkAngle pass (false for NaN), for a caller that
/// names the value only when it fails.
inline bool pointOk(Vec2 p) {
    const double e = limits::kWorldExtent;
    return std::fabs(p.x) <= e && std::fabs(p.y) <= e;
}
inline bool angleOk(double rad) { return std::fabs(rad) <= kMaxAngleRad; }

inline void checkPoint(const std::string& call, const std::string& what, Vec2 p) {
    const double e = limits::kWorldExtent;
    if (!pointOk(p))
        throw std::invalid_argument(call + ": " + what + " " + describe(p) + " must be finite and within ±" +
                                    jsonio::formatNumber(e) + " m (limits::kWorldExtent)");
}

inline void checkAngle(const std::string& call, const std::string& what, double rad) {
    if (!angleOk(rad))
        throw std::invalid_argument(call + ": " + what + " " + jsonio::formatNumber(rad) +
                                    " must be finite and within ±" + jsonio::formatNumber(kMaxAngleRad) + " rad");
}

/// A number within ±bound (finite).
inline void checkBounded(const std::string& call, const std::string& what, double v, double bound) {
    if (!(std::fabs(v) <= bound))
        throw std::invalid_argument(call + ": " + what + " " + jsonio::formatNumber(v) + " must be finite and within ±" +
                                    jsonio::formatNumber(bound));
}

/// A vector whose components are within ±bound (finite).
inline void checkBounded(const std::string& call, const std::string& what, Vec2 v, double bound) {
    if (!(std::fabs(v.x) <= bound && std::fabs(v.y) <= bound))
        throw std::invalid_argument(call + ": " + what + " " + describe(v) + " must be finite and within ±" +
                                    jsonio::formatNumber(bound));
}

inline void checkSize(const std::string& call, const std::string& what, double v) {
    const double lo = limits::kMinShapeSize, hi = 2.0 * limits::kWorldExtent;
    if (!(v >= lo && v <= hi))
        throw std::invalid_argument(call + ": " + what + " " + jsonio::formatNumber(v) + " must be within [" +
                                    jsonio::formatNumber(lo) + ", " + jsonio::formatNumber(hi) + "] m");
}

/// A wall's points as Box2D chains them: count, extent, and the float gap
/// between neighbours (and between the last and the first of a loop).
inline void checkWall(const std::string& call, const std::vector<Vec2>& points, bool loop) {
    const std::size_t need = loop ? 3 : 2;
    if (points.size() < need || points.size() > limits::kMaxWallPoints)
        throw std::invalid_argument(call + ": a " + (loop ? std::string("loop") : std::string("wall")) + " needs " +
                                    std::to_string(need) + " to " + std::to_string(limits::kMaxWallPoints) +
                                    " points, got " + std::to_string(points.size()));
    for (std::size_t i = 0; i < points.size(); ++i) checkPoint(call, "point " + std::to_string(i), points[i]);
    const std::size_t n = points.size();
    for (std::size_t i = 1; i < n + (loop ? 1 : 0); ++i)
        if (floatDistance(points[i - 1], points[i % n]) < limits::kMinWallPointGap)
            throw std::invalid_argument(call + ": point " + std::to_string(i % n) + " " + describe(points[i % n]) +
                                        " is within " + jsonio::formatNumber(limits::kMinWallPointGap) +
                                        " m of point " + std::to_string(i - 1) + " as floats");
}

}  // namespace traction::detail
