#pragma once
// Ear clipping: a simple polygon (either winding, concave allowed) cut into
// n − 2 triangles, for filling shapes a software rasteriser can only draw as
// triangles. O(n²), meant for a level's regions once per rasterisation.
#include <array>
#include <cstddef>
#include <vector>

#include "traction/vec2.hpp"

namespace traction::render {

/// Triangles as index triples into `points`, each counter-clockwise. Repeated
/// or collinear corners are allowed (they give no area). A polygon that
/// crosses itself still gets n − 2 triangles, but they may not cover it exactly.
std::vector<std::array<std::size_t, 3>> triangulate(const std::vector<Vec2>& points);

}  // namespace traction::render
