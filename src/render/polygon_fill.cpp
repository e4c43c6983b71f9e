#include "traction/render/polygon_fill.hpp"

#include <algorithm>
#include <cmath>

namespace traction::render {

namespace {

// Corners are clamped to ±2^28 px (far beyond any canvas), so that every
// product below fits in 64 bits.
constexpr double kMaxCoord = 268435456.0;

std::int64_t snap(float v) {
    return static_cast<std::int64_t>(std::clamp(std::round(static_cast<double>(v)), -kMaxCoord, kMaxCoord));
}

// ⌈a / b⌉ for b > 0.
std::int64_t ceilDiv(std::int64_t a, std::int64_t b) { return a >= 0 ? (a + b - 1) / b : -((-a) / b); }

struct Edge {
    std::int64_t x0, y0, dx, dy;  // from (x0, y0), dy > 0 rows down
    std::int64_t row_end;         // last row crossed, inside the clip
};

// The first column whose centre is at or right of where `e` crosses row r's
// centre line: the pixel x for which x + 0.5 >= x*, i.e. ⌈x* − 0.5⌉, with
// x* = x0 + dx (r + 0.5 − y0) / dy worked out exactly in halves.
std::int64_t column(const Edge& e, std::int64_t r) {
    return ceilDiv(2 * e.x0 * e.dy + e.dx * (2 * (r - e.y0) + 1) - e.dy, 2 * e.dy);
}

}  // namespace

PolygonFillWork polygonSpans(const PointF* corners, std::size_t count, RectI clip, std::vector<PixelSpan>& out) {
    out.clear();
    PolygonFillWork work;
    if (count < 3 || clip.w <= 0 || clip.h <= 0) return work;
    for (std::size_t i = 0; i < count; ++i)
        if (!std::isfinite(corners[i].x) || !std::isfinite(corners[i].y)) return work;

    const std::int64_t row_lo = clip.y, row_hi = static_cast<std::int64_t>(clip.y) + clip.h;  // rows [lo, hi)
    const std::int64_t col_lo = clip.x, col_hi = static_cast<std::int64_t>(clip.x) + clip.w;
    // Edges that cross at least one row centre inside the clip; row r's
    // centre line y = r + 0.5 lies strictly between two whole-pixel corners,
    // so no corner is ever on it and horizontal edges never count.
    std::vector<Edge> edges;
    std::vector<std::int64_t> first_row;
    for (std::size_t i = 0; i < count; ++i) {
        const PointF& p = corners[i];
        const PointF& q = corners[i + 1 == count ? 0 : i + 1];
        std::int64_t ax = snap(p.x), ay = snap(p.y), bx = snap(q.x), by = snap(q.y);
        if (ay == by) continue;
        if (ay > by) {
            std::swap(ax, bx);
            std::swap(ay, by);
        }
        const std::int64_t r0 = std::max(ay, row_lo), r1 = std::min(by - 1, row_hi - 1);  // rows ay..by−1
        if (r0 > r1) continue;
        edges.push_back({ax, ay, bx - ax, by - ay, r1});
        first_row.push_back(r0);
    }
    work.edges = edges.size();
    if (edges.empty()) return work;

    std::vector<std::size_t> order(edges.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return first_row[a] < first_row[b]; });

    std::vector<std::size_t> active;
    std::vector<std::int64_t> cols;
    std::size_t next = 0;
    std::int64_t r = first_row[order[0]];
    while (next < order.size() || !active.empty()) {
        if (active.empty()) r = std::max(r, first_row[order[next]]);  // skip rows no edge crosses
        while (next < order.size() && first_row[order[next]] == r) active.push_back(order[next++]);
        cols.clear();
        for (std::size_t e : active) cols.push_back(column(edges[e], r));
        work.crossings += cols.size();
        std::sort(cols.begin(), cols.end());
        for (std::size_t k = 0; k + 1 < cols.size(); k += 2) {
            const std::int64_t x0 = std::clamp(cols[k], col_lo, col_hi);
            const std::int64_t x1 = std::clamp(cols[k + 1], col_lo, col_hi);
            if (x1 > x0) out.push_back({static_cast<int>(r), static_cast<int>(x0), static_cast<int>(x1)});
        }
        active.erase(std::remove_if(active.begin(), active.end(), [&](std::size_t e) { return edges[e].row_end == r; }),
                     active.end());
        ++r;
    }
    return work;
}

}  // namespace traction::render
