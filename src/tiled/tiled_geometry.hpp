#pragma once
// Tiled's placement of a shape's points: relative to the object's x, y and
// turned about it by its rotation (degrees clockwise on screen, y down).
#include <cmath>

#include "tiled/decimal.hpp"
#include "traction/physics/constants.hpp"
#include "traction/vec2.hpp"

namespace traction::tiled {

/// origin + relative turned by rotation_deg. Unturned, the sum is decimal
/// (exact for numbers as written); turned, it is trigonometry in doubles.
inline Vec2 placePoint(Vec2 origin, Vec2 relative, double rotation_deg) {
    if (rotation_deg == 0.0) return {decimalAdd(origin.x, relative.x), decimalAdd(origin.y, relative.y)};
    const double a = physics::degToRad(rotation_deg);
    const double c = std::cos(a), s = std::sin(a);
    return {origin.x + relative.x * c - relative.y * s, origin.y + relative.x * s + relative.y * c};
}

}  // namespace traction::tiled
