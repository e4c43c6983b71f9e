#pragma once
// Ear clipping: a simple polygon (either winding, concave allowed) cut into
// n − 2 triangles, for filling shapes a software rasteriser can only draw as
// triangles. O(n²): Canvas::fillPolygon no longer uses it (a 25,000-point
// region took 2.5 s; it fills by scanline, polygon_fill.hpp).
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
