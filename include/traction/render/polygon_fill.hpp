#pragma once
// Scanline polygon fill: the rows of pixels a polygon covers, as spans, in
// O(n log n + crossings) for n corners (crossings: the (edge, pixel row)
// pairs where an edge passes a row's centre line inside the clip), so a
// region of 100,000 points costs what its outline costs, not n².
//
// The rule is the one the level's surface lookup uses (pointInPolygon in
// traction/level_geometry.hpp): even-odd, a crossing count along each row.
// Which pixels: those whose centre is inside the polygon after each corner is
// rounded to the nearest whole pixel, exactly as Canvas::fillTriangles draws
// a triangle (SDL's software rasteriser with its top-left rule: a centre
// exactly on an edge belongs to the pixel run on its right), so a simple
// polygon fills the same pixels as its triangles did.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "traction/render/canvas.hpp"

namespace traction::render {

/// Pixels x0..x1−1 of row y.
struct PixelSpan {
    int y = 0, x0 = 0, x1 = 0;
};

/// What a fill cost: edges set up, and edge crossings of a pixel row worked out.
struct PolygonFillWork {
    std::size_t edges = 0;
    std::size_t crossings = 0;
};

/// Appends to `out` (cleared first) the spans of the polygon `corners[0..count)`
/// (any winding; self-crossing ones filled even-odd) inside `clip`, top row
/// first and left to right in a row. Corners that are not finite fill nothing.
PolygonFillWork polygonSpans(const PointF* corners, std::size_t count, RectI clip, std::vector<PixelSpan>& out);

}  // namespace traction::render
