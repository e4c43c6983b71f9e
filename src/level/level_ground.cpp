#include "traction/level_ground.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "traction/physics/constants.hpp"

namespace traction {

namespace {

// Grid sizing. A cell a sixth of the median region's narrow side means most
// cells lie wholly inside one region or touch none, so most queries test no
// shape at all (74 % of cells at 10,000 random regions). Smaller cells answer
// more queries directly but cost memory, which at 10,000 regions means cache
// misses. Random queries at 10,000 regions (bench/level_bench.cpp) cost
// 13.5 ns with cells of 1/2 and 16 cells a region, 10.8 ns at 1/4 and 64,
// 10.3 ns at 1/6 and 64. The budget bounds memory at 4 bytes a cell: 64
// cells per region, at least 64 × 64, at most 4M (16 MB).
constexpr double kCellsPerRegionSide = 6.0;
constexpr std::size_t kCellsPerRegion = 64;
constexpr std::size_t kMinCellBudget = 64 * 64;
constexpr std::size_t kMaxCellBudget = std::size_t{1} << 22;

}  // namespace

LevelGround::LevelGround(const LevelDef& level) : surfaces_(level.surfaces) {
    const int n_surfaces = static_cast<int>(surfaces_.size());
    if (level.default_surface < 0 || level.default_surface >= n_surfaces)
        throw std::invalid_argument("LevelGround: default surface index " +
                                    std::to_string(level.default_surface) + " is out of range");
    if (level.regions.size() >= kDirect)
        throw std::invalid_argument("LevelGround: too many regions");

    paints_.push_back({static_cast<std::uint32_t>(level.default_surface), 0});

    // Polygons and rects as outlines, used only while building the grid.
    std::vector<std::vector<Vec2>> outlines;
    std::vector<Aabb> boxes;
    outlines.reserve(level.regions.size());
    boxes.reserve(level.regions.size());
    regions_.reserve(level.regions.size());
    for (std::size_t i = 0; i < level.regions.size(); ++i) {
        const LevelRegion& src = level.regions[i];
        if (src.surface < 0 || src.surface >= n_surfaces)
            throw std::invalid_argument("LevelGround: region " + std::to_string(i) +
                                        " has surface index " + std::to_string(src.surface) +
                                        ", out of range");
        const LevelShape& s = src.shape;
        Region r;
        r.kind = s.kind;
        const Aabb box = shapeBounds(s);
        switch (s.kind) {
            case ShapeKind::Polygon:
                r.first = static_cast<std::uint32_t>(vertices_.size());
                r.count = static_cast<std::uint32_t>(s.points.size());
                vertices_.insert(vertices_.end(), s.points.begin(), s.points.end());
                r.a = box.min;
                r.b = box.max;
                break;
            case ShapeKind::Circle:
                r.a = s.center;
                r.c = {s.radius * s.radius, 0.0};
                break;
            case ShapeKind::Rect:
                r.a = s.center;
                r.b = directionFromDegrees(s.angle_deg);
                r.c = {0.5 * s.size.x, 0.5 * s.size.y};
                break;
        }
        regions_.push_back(r);
        outlines.push_back(shapeOutline(s));
        boxes.push_back(box);

        Paint paint{static_cast<std::uint32_t>(src.surface), 0};
        if (src.has_slope) {
            slopes_.push_back({physics::degToRad(src.slope.grade_deg), directionFromDegrees(src.slope.downhill_deg)});
            paint.slope = static_cast<std::uint32_t>(slopes_.size());
        }
        paints_.push_back(paint);
    }
    buildGrid(outlines, boxes);
}

bool LevelGround::contains(const Region& r, Vec2 p) const {
    // The same arithmetic as pointInShape, so both agree to the bit; only a
    // polygon's test is worth a bounding-box check first.
    switch (r.kind) {
        case ShapeKind::Polygon:
            if (p.x < r.a.x || p.x > r.b.x || p.y < r.a.y || p.y > r.b.y) return false;
            return pointInPolygon(vertices_.data() + r.first, r.count, p);
        case ShapeKind::Circle: {
            const Vec2 d = p - r.a;
            return dot(d, d) <= r.c.x;
        }
        case ShapeKind::Rect: {
            const Vec2 d = p - r.a;
            return std::fabs(dot(d, r.b)) <= r.c.x && std::fabs(cross(r.b, d)) <= r.c.y;
        }
    }
    return false;
}

GroundSample LevelGround::answer(std::uint32_t index) const {
    const Paint paint = paints_[index];
    GroundSample s;
    s.surface = &surfaces_[paint.surface];
    s.region = static_cast<int>(index) - 1;
    if (paint.slope != 0) {
        const Slope& slope = slopes_[paint.slope - 1];
        s.grade_rad = slope.grade_rad;
        s.downhill = slope.downhill;
    }
    return s;
}

GroundSample LevelGround::sample(Vec2 p) const {
    const double fx = (p.x - origin_.x) * inv_cell_;
    const double fy = (p.y - origin_.y) * inv_cell_;
    // Outside the grid (or NaN): no region reaches there.
    if (!(fx >= 0.0 && fy >= 0.0 && fx <= columns_ && fy <= rows_)) return answer(0);
    const int ix = std::min(static_cast<int>(fx), columns_ - 1);
    const int iy = std::min(static_cast<int>(fy), rows_ - 1);
    const std::uint32_t cell = cells_[static_cast<std::size_t>(iy) * static_cast<std::size_t>(columns_) +
                                      static_cast<std::size_t>(ix)];
    if (cell & kDirect) return answer(cell & ~kDirect);
    for (const std::uint32_t* e = entries_.data() + cell;; ++e) {
        const std::uint32_t v = *e;
        if (v & kDirect) return answer(v & ~kDirect);
        if (contains(regions_[v], p)) return answer(v + 1);
    }
}

GroundSample LevelGround::sampleWithoutIndex(Vec2 p) const {
    for (std::size_t i = regions_.size(); i-- > 0;)
        if (contains(regions_[i], p)) return answer(static_cast<std::uint32_t>(i + 1));
    return answer(0);
}

void LevelGround::buildGrid(const std::vector<std::vector<Vec2>>& outlines, const std::vector<Aabb>& boxes) {
    Aabb bounds;
    for (const Aabb& box : boxes) bounds.add(box);
    if (bounds.empty()) bounds = Aabb{{0.0, 0.0}, {1.0, 1.0}};
    // A hair of margin: a shape's exact test may accept a point that its
    // computed bounding box, rounded, just misses.
    const double margin = 1e-9 * (std::fabs(bounds.min.x) + std::fabs(bounds.min.y) + std::fabs(bounds.max.x) +
                                  std::fabs(bounds.max.y)) + 1e-12;
    bounds.min = bounds.min - Vec2{margin, margin};
    bounds.max = bounds.max + Vec2{margin, margin};
    const double width = std::max(bounds.max.x - bounds.min.x, 1e-6);
    const double height = std::max(bounds.max.y - bounds.min.y, 1e-6);
    // A level past the world extent (validateLevel rejects one; a LevelDef
    // built in code may not have been validated) could overflow the sizes
    // below into infinity or NaN, and a NaN cast to int is undefined.
    if (!(std::isfinite(width) && std::isfinite(height) && std::isfinite(width * height)))
        throw std::invalid_argument("LevelGround: the regions' bounds are not finite (validate the level first)");

    // Cell size from the median region's narrow side, then capped by the budget.
    double cell = std::max(width, height);
    if (!regions_.empty()) {
        std::vector<double> sides;
        sides.reserve(regions_.size());
        for (const Aabb& box : boxes) sides.push_back(std::min(box.max.x - box.min.x, box.max.y - box.min.y));
        auto mid = sides.begin() + static_cast<std::ptrdiff_t>(sides.size() / 2);
        std::nth_element(sides.begin(), mid, sides.end());
        if (*mid > 0.0) cell = std::min(cell, *mid / kCellsPerRegionSide);
    }
    const std::size_t budget =
        std::clamp(kCellsPerRegion * regions_.size(), kMinCellBudget, kMaxCellBudget);
    const double cells_wanted = (width / cell) * (height / cell);
    if (cells_wanted > static_cast<double>(budget))
        cell = std::sqrt(width * height / static_cast<double>(budget));
    // Keep each axis within a sane count even for a long thin level.
    cell = std::max({cell, width / 65536.0, height / 65536.0});

    origin_ = bounds.min;
    inv_cell_ = 1.0 / cell;
    columns_ = std::max(1, static_cast<int>(std::ceil(width * inv_cell_)));
    rows_ = std::max(1, static_cast<int>(std::ceil(height * inv_cell_)));
    const std::size_t n_cells = static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_);

    // Tests run on cells grown by a hair, so a point that rounds into a
    // neighbouring cell's index is still inside the box tested for that cell:
    // both "overlaps" and "covers" stay conservative.
    const double eps = 1e-6 * cell + 1e-9 * (std::fabs(origin_.x) + std::fabs(origin_.y) + width + height);
    auto cellBox = [&](int ix, int iy) {
        Aabb b;
        b.min = {origin_.x + ix * cell - eps, origin_.y + iy * cell - eps};
        b.max = {origin_.x + (ix + 1) * cell + eps, origin_.y + (iy + 1) * cell + eps};
        return b;
    };
    auto index = [&](double v, double o, int n) {
        // Clamped as a double: a NaN or far-off value never reaches the cast.
        const double f = (v - o) * inv_cell_;
        if (!(f >= 0.0)) return 0;
        return f >= static_cast<double>(n - 1) ? n - 1 : static_cast<int>(f);
    };

    // Per-cell lists as linked nodes in one pool (a vector per cell would cost
    // 24 bytes a cell before holding anything).
    struct Node {
        std::uint32_t value, next;
    };
    constexpr std::uint32_t kNone = 0xffffffffu;
    std::vector<Node> pool;
    std::vector<std::uint32_t> head(n_cells, kNone), tail(n_cells, kNone);
    std::vector<unsigned char> closed(n_cells, 0);
    auto append = [&](std::size_t c, std::uint32_t value) {
        const auto id = static_cast<std::uint32_t>(pool.size());
        pool.push_back({value, kNone});
        if (tail[c] == kNone) head[c] = id;
        else pool[tail[c]].next = id;
        tail[c] = id;
    };

    std::vector<unsigned char> touched;  // a polygon's cells that one of its edges meets
    // Topmost first, so each cell's list comes out in the order a query tests it.
    for (std::size_t i = regions_.size(); i-- > 0;) {
        const Region& r = regions_[i];
        const std::vector<Vec2>& outline = outlines[i];
        // Grown by eps like the cells: a point the exact test accepts a hair
        // outside the computed box still finds the region listed.
        const Aabb& box = boxes[i];
        const int x0 = index(box.min.x - eps, origin_.x, columns_), x1 = index(box.max.x + eps, origin_.x, columns_);
        const int y0 = index(box.min.y - eps, origin_.y, rows_), y1 = index(box.max.y + eps, origin_.y, rows_);
        auto cellAt = [&](int ix, int iy) {
            return static_cast<std::size_t>(iy) * static_cast<std::size_t>(columns_) + static_cast<std::size_t>(ix);
        };
        if (r.kind == ShapeKind::Circle) {
            for (int iy = y0; iy <= y1; ++iy) {
                for (int ix = x0; ix <= x1; ++ix) {
                    const std::size_t c = cellAt(ix, iy);
                    if (closed[c]) continue;
                    const Aabb b = cellBox(ix, iy);
                    const Vec2 centre = r.a;
                    const double radius2 = r.c.x;
                    const Vec2 nearest{std::clamp(centre.x, b.min.x, b.max.x), std::clamp(centre.y, b.min.y, b.max.y)};
                    const Vec2 d = nearest - centre;
                    if (dot(d, d) > radius2) continue;
                    const double fx = std::max(std::fabs(b.min.x - centre.x), std::fabs(b.max.x - centre.x));
                    const double fy = std::max(std::fabs(b.min.y - centre.y), std::fabs(b.max.y - centre.y));
                    if (fx * fx + fy * fy <= radius2) {
                        append(c, kDirect | static_cast<std::uint32_t>(i + 1));
                        closed[c] = 1;
                    } else {
                        append(c, static_cast<std::uint32_t>(i));
                    }
                }
            }
            continue;
        }
        // A polygon or a rect's outline. The cells an edge meets (each edge
        // tested only against the cells of its own box) hold part of it; a
        // row's run of other cells, not interrupted by one of those or by a
        // cell already covered, lies wholly inside or wholly outside (no edge
        // crosses it), so one point-in-polygon test at its first cell's
        // centre decides the run: the same answers as testing every cell
        // against every edge, at the cost of the edges' lengths.
        const int span = x1 - x0 + 1;
        touched.assign(static_cast<std::size_t>(span) * static_cast<std::size_t>(y1 - y0 + 1), 0);
        for (std::size_t k = 0, j = outline.size() - 1; k < outline.size(); j = k++) {
            const Vec2 a = outline[j], e = outline[k];
            const int ex0 = std::max(x0, index(std::min(a.x, e.x) - eps, origin_.x, columns_));
            const int ex1 = std::min(x1, index(std::max(a.x, e.x) + eps, origin_.x, columns_));
            const int ey0 = std::max(y0, index(std::min(a.y, e.y) - eps, origin_.y, rows_));
            const int ey1 = std::min(y1, index(std::max(a.y, e.y) + eps, origin_.y, rows_));
            for (int iy = ey0; iy <= ey1; ++iy)
                for (int ix = ex0; ix <= ex1; ++ix) {
                    unsigned char& t = touched[static_cast<std::size_t>(iy - y0) * static_cast<std::size_t>(span) +
                                               static_cast<std::size_t>(ix - x0)];
                    if (!t && !closed[cellAt(ix, iy)] && segmentIntersectsBox(a, e, cellBox(ix, iy))) t = 1;
                }
        }
        for (int iy = y0; iy <= y1; ++iy) {
            bool in_run = false, inside = false;
            for (int ix = x0; ix <= x1; ++ix) {
                const std::size_t c = cellAt(ix, iy);
                if (closed[c]) {
                    in_run = false;
                    continue;
                }
                if (touched[static_cast<std::size_t>(iy - y0) * static_cast<std::size_t>(span) + static_cast<std::size_t>(ix - x0)]) {
                    append(c, static_cast<std::uint32_t>(i));
                    in_run = false;
                    continue;
                }
                if (!in_run) {
                    const Aabb b = cellBox(ix, iy);
                    inside = pointInPolygon(outline, (b.min + b.max) * 0.5);
                    in_run = true;
                }
                if (inside) {
                    append(c, kDirect | static_cast<std::uint32_t>(i + 1));
                    closed[c] = 1;
                }
            }
        }
    }

    cells_.assign(n_cells, 0);
    entries_.clear();
    stats_ = GridStats{};
    stats_.columns = columns_;
    stats_.rows = rows_;
    stats_.cell_size = cell;
    for (std::size_t c = 0; c < n_cells; ++c) {
        if (!closed[c]) append(c, kDirect);  // falls through to the default surface
        if (pool[head[c]].next == kNone) {
            cells_[c] = pool[head[c]].value;
            ++stats_.direct_cells;
            continue;
        }
        cells_[c] = static_cast<std::uint32_t>(entries_.size());
        std::size_t length = 0, points = 0, biggest = 0;
        int biggest_region = -1;
        for (std::uint32_t id = head[c]; id != kNone; id = pool[id].next) {
            const std::uint32_t v = pool[id].value;
            entries_.push_back(v);
            ++length;
            if (v & kDirect) continue;
            const Region& r = regions_[v];
            const std::size_t cost = r.kind == ShapeKind::Polygon ? r.count : 1;
            points += cost;
            if (cost > biggest) {
                biggest = cost;
                biggest_region = static_cast<int>(v);
            }
        }
        if (points > stats_.max_sample_points) {
            stats_.max_sample_points = points;
            stats_.max_sample_region = biggest_region;
            const std::size_t ix = c % static_cast<std::size_t>(columns_), iy = c / static_cast<std::size_t>(columns_);
            stats_.max_sample_at = {origin_.x + (static_cast<double>(ix) + 0.5) * cell,
                                    origin_.y + (static_cast<double>(iy) + 0.5) * cell};
        }
        stats_.listed_entries += length - 1;
        stats_.max_list = std::max(stats_.max_list, length - 1);
    }
    if (entries_.size() >= kDirect) throw std::length_error("LevelGround: grid lists too long");
}

}  // namespace traction
