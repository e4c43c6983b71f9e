#include "traction/render/level_art.hpp"

#include "game_look.hpp"
#include "labels.hpp"
#include "scenery_art.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "traction/level_driving_line.hpp"
#include "traction/level_ground.hpp"
#include "traction/physics/constants.hpp"
#include "traction/render/palette.hpp"

namespace traction::render {

namespace {

// Drawn widths, m (walls and checkpoints have none in the model).
constexpr double kWallWidth = 0.6;
constexpr double kCheckpointWidth = 0.5;
constexpr double kFinishSquare = 1.0;  // checkered squares, m

Rgb darker(Rgb c, double k) {
    return {static_cast<std::uint8_t>(c.r * k), static_cast<std::uint8_t>(c.g * k),
            static_cast<std::uint8_t>(c.b * k)};
}

std::vector<PointF> toScreen(const View& view, const std::vector<Vec2>& pts) {
    std::vector<PointF> out;
    out.reserve(pts.size());
    for (const Vec2& p : pts) out.push_back(view.toScreen(p));
    return out;
}

void fillShape(Canvas& canvas, const LevelShape& shape, const View& view, Rgba color) {
    switch (shape.kind) {
        case ShapeKind::Polygon:
            canvas.fillPolygon(toScreen(view, shape.points), color);
            break;
        case ShapeKind::Circle:
            canvas.fillCircle(view.toScreen(shape.center), view.toPixels(shape.radius), color);
            break;
        case ShapeKind::Rect: {
            const auto c = rectCorners(shape.center, shape.size, shape.angle_deg);
            const PointF q[4] = {view.toScreen(c[0]), view.toScreen(c[1]), view.toScreen(c[2]),
                                 view.toScreen(c[3])};
            canvas.fillConvex(q, 4, color);
            break;
        }
    }
}

void drawFinish(Canvas& canvas, const LevelCheckpoint& cp, const View& view, float min_px) {
    const Vec2 d = cp.b - cp.a;
    const double len = d.length();
    const double side = std::max(kFinishSquare, min_px / view.pixels_per_metre);
    const Vec2 u = d * (1.0 / len);
    const Vec2 n{-u.y, u.x};
    const int count = std::max(1, static_cast<int>(std::ceil(len / side)));
    const double step = len / count;
    for (int k = 0; k < count; ++k)
        for (int row = 0; row < 2; ++row) {
            const Vec2 o = cp.a + u * (k * step) + n * ((row - 1) * side);
            const Vec2 q[4] = {o, o + u * step, o + u * step + n * side, o + n * side};
            const PointF s[4] = {view.toScreen(q[0]), view.toScreen(q[1]), view.toScreen(q[2]),
                                 view.toScreen(q[3])};
            const bool white = (k + row) % 2 == 0;
            canvas.fillConvex(s, 4, white ? Rgba{245, 245, 245} : Rgba{15, 15, 15});
        }
}

// White with dark dashes 1 m long (or 4 px when zoomed far out).
void drawCheckpoint(Canvas& canvas, const LevelCheckpoint& cp, const View& view, float width) {
    canvas.line(view.toScreen(cp.a), view.toScreen(cp.b), width, kCheckpointColor);
    const double len = (cp.b - cp.a).length();
    const double dash = std::max(1.0, 4.0 / view.pixels_per_metre);
    const Vec2 u = (cp.b - cp.a) * (1.0 / len);
    for (double d = dash; d < len; d += 2.0 * dash)
        canvas.line(view.toScreen(cp.a + u * d), view.toScreen(cp.a + u * std::min(d + dash, len)), width,
                    kCheckpointDash);
}

// A spawn's arrow; its number comes with the labels, last.
void drawSpawn(Canvas& canvas, const LevelSpawn& s, const View& view) {
    // An arrow the size of a car (4.8 × 2.1 m), pointing the way it faces.
    const Vec2 f = directionFromDegrees(s.heading_deg);
    const Vec2 l{-f.y, f.x};
    const Vec2 tip = s.position + f * 2.4, back = s.position - f * 2.4;
    // White on a dark rim, so it shows on snow as well as on asphalt.
    const PointF rim[3] = {view.toScreen(tip + f * 0.6), view.toScreen(back + l * 1.5 - f * 0.4),
                           view.toScreen(back - l * 1.5 - f * 0.4)};
    canvas.fillConvex(rim, 3, Rgba{20, 20, 20});
    const PointF tri[3] = {view.toScreen(tip), view.toScreen(back + l * 1.05), view.toScreen(back - l * 1.05)};
    canvas.fillConvex(tri, 3, Rgba{255, 255, 255});
}

}  // namespace

// From the level and the zoom alone (not the pan), so every area of a
// cached picture puts a label in the same place. Boxes in metres, screen
// axes (a turned view's labels are placed as if it were not).
Vec2 checkpointLabelPoint(const LevelDef& level, std::size_t index, double pixels_per_metre, int text_scale) {
    const LevelCheckpoint& cp = level.checkpoints[index];
    const Vec2 usual = cp.a + (cp.b - cp.a) * 0.2;
    if (!(pixels_per_metre > 0.0) || !std::isfinite(pixels_per_metre)) return usual;
    const double m = 1.0 / pixels_per_metre;
    const std::string label = index + 1 == level.checkpoints.size() ? "FINISH" : std::to_string(index + 1);
    // The label's plate (labels.hpp: 2 px a scale round the text), and the
    // same round each spawn's number, one more pixel between the two.
    const double plate = (2 * text_scale + 1) * m;
    const double half_w = (Canvas::textWidth(label, text_scale) / 2.0 + 1) * m + plate;
    const double half_h = (Canvas::textHeight(text_scale) / 2.0 + 1) * m + plate;
    auto overlaps = [&](Vec2 c) {
        int n = 0;
        for (std::size_t k = 0; k < level.spawns.size(); ++k) {
            const LevelSpawn& s = level.spawns[k];
            const Vec2 f = directionFromDegrees(s.heading_deg);
            // Its number: text from its top-left corner, 2.5 m to its left;
            // its arrow: about 3 m round its centre.
            const Vec2 at = s.position + Vec2{-f.y, f.x} * 2.5;
            const double nw = Canvas::textWidth(std::to_string(k + 1), text_scale) * m;
            const double nh = Canvas::textHeight(text_scale) * m;
            const double pm = 2 * text_scale * m;  // the number's plate
            const bool on_number = c.x + half_w > at.x - pm && c.x - half_w < at.x + nw + pm &&
                                   c.y + half_h > at.y - nh - pm && c.y - half_h < at.y + pm;
            const bool on_arrow = std::fabs(c.x - s.position.x) < half_w + 3.0 && std::fabs(c.y - s.position.y) < half_h + 3.0;
            n += on_number || on_arrow;
        }
        return n;
    };
    Vec2 best = usual;
    int fewest = overlaps(usual);
    for (double t : {0.8, 0.05, 0.95, 0.35, 0.65, 0.5, 0.1, 0.9, 0.3, 0.7, 0.4, 0.6}) {
        if (fewest == 0) break;
        const Vec2 p = cp.a + (cp.b - cp.a) * t;
        const int n = overlaps(p);
        if (n < fewest) {
            fewest = n;
            best = p;
        }
    }
    // Nowhere on the line (a wide FINISH beside the grid): beside it, to
    // either side by its own half size across the line.
    const double len = (cp.b - cp.a).length();
    if (fewest > 0 && len > 0.0) {
        const Vec2 u = (cp.b - cp.a) * (1.0 / len), n{-u.y, u.x};
        const double across = std::fabs(n.x) * half_w + std::fabs(n.y) * half_h + m;
        for (double t : {0.05, 0.2, 0.5, 0.8, 0.95})
            for (double side : {-1.0, 1.0}) {
                if (fewest == 0) break;
                const Vec2 p = cp.a + (cp.b - cp.a) * t + n * (side * across);
                const int k = overlaps(p);
                if (k < fewest) {
                    fewest = k;
                    best = p;
                }
            }
    }
    return best;
}

Aabb levelBounds(const LevelDef& level) {
    Aabb box;
    for (const LevelRegion& r : level.regions) box.add(shapeBounds(r.shape));
    for (const LevelObstacle& o : level.obstacles) box.add(shapeBounds(o.shape));
    for (const LevelWall& w : level.walls)
        for (const Vec2& p : w.points) box.add(p);
    for (const LevelCheckpoint& c : level.checkpoints) {
        box.add(c.a);
        box.add(c.b);
    }
    for (const Vec2& p : level.driving_line.points) box.add(p);
    for (const LevelSpawn& s : level.spawns) box.add(s.position);
    for (const LevelScenery& p : level.scenery) box.add(sceneryBounds(p));
    if (box.empty()) box.add(Vec2{0.0, 0.0});
    // A level of spawns alone still gets some ground to show.
    if (box.max.x - box.min.x < 1.0 || box.max.y - box.min.y < 1.0) {
        box.add(box.min - Vec2{50.0, 50.0});
        box.add(box.max + Vec2{50.0, 50.0});
    }
    return box;
}

void drawAddedStatics(Canvas& canvas, const std::vector<AddedStatic>& statics, const View& view,
                      float min_line_px) {
    const float wall_w = std::max(min_line_px, view.toPixels(kWallWidth));
    for (const AddedStatic& a : statics) {
        if (a.kind == AddedStatic::Kind::Wall) {
            canvas.polyline(toScreen(view, a.points), wall_w, kWallColor, a.loop);
            continue;
        }
        LevelShape shape;
        shape.kind = a.kind == AddedStatic::Kind::Box ? ShapeKind::Rect : ShapeKind::Circle;
        shape.size = a.size;
        shape.radius = a.radius;
        drawObstacle(canvas, shape, a.center, a.angle_rad, view, kObstacleColor, min_line_px);
    }
}

void drawObstacle(Canvas& canvas, const LevelShape& shape, Vec2 center, double angle_rad,
                  const View& view, Rgb color, float min_line_px) {
    const float outline = std::max(min_line_px, view.toPixels(0.15));
    const Rgba edge = darker(color, 0.6);
    if (shape.kind == ShapeKind::Circle) {
        const PointF c = view.toScreen(center);
        const float r = view.toPixels(shape.radius);
        canvas.fillCircle(c, r, color);
        if (r > 3.0f * outline) canvas.ring(c, r - 0.5f * outline, outline, edge);
        return;
    }
    // A rect (obstacles are circles or rects).
    LevelShape s = shape;
    s.center = center;
    s.angle_deg = physics::radToDeg(angle_rad);
    const auto c = rectCorners(s.center, s.size, s.angle_deg);
    const std::vector<PointF> q = {view.toScreen(c[0]), view.toScreen(c[1]), view.toScreen(c[2]),
                                   view.toScreen(c[3])};
    canvas.fillConvex(q.data(), 4, color);
    if (std::min(view.toPixels(s.size.x), view.toPixels(s.size.y)) > 3.0f * outline)
        canvas.polyline(q, outline, edge, true);
}

// An arrow downhill with the grade, at the middle of each sloped region;
// one arrow for regions that share a centre and a slope (a road and its
// verges painted as one hill), so their labels do not pile up.
void drawSlopeArrows(Canvas& canvas, const LevelDef& level, const View& view, int s, const Aabb* cull,
                     std::vector<RectI>* label_boxes) {
    std::vector<std::pair<Vec2, LevelSlope>> drawn;
    for (const LevelRegion& r : level.regions) {
        if (!r.has_slope || r.slope.grade_deg <= 0.0) continue;
        const Aabb b = shapeBounds(r.shape);
        if (cull && !cull->overlaps(b)) continue;
        const Vec2 c = (b.min + b.max) * 0.5;
        bool seen = false;
        for (const auto& [at, slope] : drawn)
            seen = seen || ((at - c).length() < 1.0 && slope.grade_deg == r.slope.grade_deg &&
                            slope.downhill_deg == r.slope.downhill_deg);
        if (seen) continue;
        drawn.emplace_back(c, r.slope);
        const Vec2 d = directionFromDegrees(r.slope.downhill_deg);
        const double len = std::min(8.0, 0.3 * std::min(b.max.x - b.min.x, b.max.y - b.min.y));
        const Vec2 tip = c + d * (0.5 * len), tail = c - d * (0.5 * len);
        const Vec2 l{-d.y, d.x};
        const Rgba ink{255, 255, 255, 230};
        canvas.line(view.toScreen(tail), view.toScreen(tip), static_cast<float>(2 * s), ink);
        const PointF head[3] = {view.toScreen(tip + d * (0.25 * len)), view.toScreen(tip + l * (0.2 * len)),
                                view.toScreen(tip - l * (0.2 * len))};
        canvas.fillConvex(head, 3, ink);
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.0f°", r.slope.grade_deg);
        // On a plate, as the other labels (white text alone vanished on snow and
        // gravel), beside the arrow on the side of `l`: its near edge 0.3 len
        // from the shaft, past the head's 0.2 len.
        const PointF mid = view.toScreen(c), side = view.toScreen(c + l * (0.3 * len));
        const int tw = Canvas::textWidth(buf, s), th = Canvas::textHeight(s), m = 2 * s;
        const float dx = side.x - mid.x, dy = side.y - mid.y;
        int x = static_cast<int>(side.x), y = static_cast<int>(side.y);
        if (std::fabs(dx) >= std::fabs(dy)) {
            x = dx < 0 ? x - m - tw : x + m;
            y -= th / 2;
        } else {
            x -= tw / 2;
            y = dy < 0 ? y - m - th : y + m;
        }
        const RectI plate = drawPlatedLabel(canvas, x, y, buf, s, Rgba{255, 255, 255});
        if (label_boxes) label_boxes->push_back(plate);
    }
}

View pictureView(const LevelDef& level, RectI area) {
    constexpr double kMargin = 6.0;  // ground shown round the level, m
    Aabb box = levelBounds(level);
    box.min = box.min - Vec2{kMargin, kMargin};
    box.max = box.max + Vec2{kMargin, kMargin};
    return fitView(box, area);
}

int playLoop(const LevelDef& level) {
    int best = -1;
    double best_area = 0.0;
    for (std::size_t i = 0; i < level.walls.size(); ++i) {
        const LevelWall& w = level.walls[i];
        if (!w.loop || w.points.size() < 3) continue;
        bool holds_spawn = false;
        for (const LevelSpawn& sp : level.spawns) holds_spawn = holds_spawn || pointInPolygon(w.points, sp.position);
        const double area = std::fabs(polygonSignedArea(w.points));
        if (holds_spawn && area > best_area) {
            best_area = area;
            best = static_cast<int>(i);
        }
    }
    return best;
}

namespace {

// Darkens every pixel of `area` outside the loop, row by row: the spans
// between the loop's crossings of the row's centre line.
void shadeOutside(Canvas& canvas, const std::vector<Vec2>& loop, const View& view, RectI area, Rgba shade) {
    // In screen space, so a turned view shades the same way.
    std::vector<PointF> pts;
    pts.reserve(loop.size());
    for (const Vec2& p : loop) pts.push_back(view.toScreen(p));
    // Each edge works only on the rows whose centre line it crosses, found by
    // an edge table (issue 24: every edge was tested on every row, rows × n
    // for a 100,000-point loop); the crossings are computed as before.
    struct Edge {
        PointF a, b;
        int last;  // last row crossed
    };
    std::vector<Edge> edges;
    std::vector<std::vector<std::size_t>> starting(static_cast<std::size_t>(std::max(area.h, 0)));
    const std::size_t n = pts.size();
    const double top = area.y, bottom = static_cast<double>(area.y) + area.h - 1;
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
        const PointF a = pts[j], b = pts[i];
        // Rows r with lo <= r + 0.5 < hi: one end above the centre line, one not.
        const double lo = std::min(a.y, b.y), hi = std::max(a.y, b.y);
        if (!(lo < hi)) continue;  // flat, or not finite
        const double first = std::max(std::ceil(lo - 0.5), top), last = std::min(std::ceil(hi - 0.5) - 1.0, bottom);
        if (!(first <= last)) continue;
        starting[static_cast<std::size_t>(first - top)].push_back(edges.size());
        edges.push_back({a, b, static_cast<int>(last)});
    }
    std::vector<std::size_t> active;
    std::vector<double> xs;
    for (int row = area.y; row < area.y + area.h; ++row) {
        const double y = row + 0.5;
        const auto& now = starting[static_cast<std::size_t>(row - area.y)];
        active.insert(active.end(), now.begin(), now.end());
        xs.clear();
        for (std::size_t e : active) {
            const PointF a = edges[e].a, b = edges[e].b;
            xs.push_back(a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y));
        }
        active.erase(std::remove_if(active.begin(), active.end(), [&](std::size_t e) { return edges[e].last == row; }),
                     active.end());
        std::sort(xs.begin(), xs.end());
        // Outside: before the first crossing, between pairs, after the last.
        double from = area.x;
        for (std::size_t k = 0; k <= xs.size(); k += 2) {
            const double to = k < xs.size() ? xs[k] : area.x + area.w;
            const int x0 = static_cast<int>(std::ceil(std::max(from, static_cast<double>(area.x)) - 0.5));
            const int x1 = static_cast<int>(std::ceil(std::min(to, static_cast<double>(area.x + area.w)) - 0.5));
            if (x1 > x0) canvas.fillRect({x0, row, x1 - x0, 1}, shade);
            if (k + 1 < xs.size()) from = xs[k + 1];
            else break;
        }
    }
}

}  // namespace

std::vector<std::size_t> blockWalls(const LevelDef& level) {
    std::vector<std::size_t> blocks;
    for (std::size_t i = 0; i < level.walls.size(); ++i) {
        const LevelWall& w = level.walls[i];
        if (!w.loop || w.points.size() < 3) continue;
        bool holds_spawn = false;
        for (const LevelSpawn& s : level.spawns) holds_spawn = holds_spawn || pointInPolygon(w.points, s.position);
        if (!holds_spawn) blocks.push_back(i);
    }
    return blocks;
}

void drawLevel(Canvas& canvas, const LevelDef& level, const View& view, const LevelArtOptions& options) {
    drawLevelArea(canvas, level, view, RectI{0, 0, canvas.width(), canvas.height()}, options);
}

namespace {

// The labels, only those whose anchor lies in `cull` (m) when given.
void drawLevelLabels(Canvas& canvas, const LevelDef& level, const View& view, const LevelArtOptions& options,
                     const Aabb* cull) {
    const auto seen = [&](Vec2 a, Vec2 b) {
        Aabb box;
        box.add(a);
        box.add(b);
        return !cull || cull->overlaps(box);
    };
    const int ts = options.text_scale;
    auto keep = [&](RectI plate) {
        if (options.label_boxes) options.label_boxes->push_back(plate);
    };
    if (options.checkpoints && options.labels)
        for (std::size_t i = 0; i < level.checkpoints.size(); ++i) {
            const LevelCheckpoint& cp = level.checkpoints[i];
            if (!seen(cp.a, cp.b)) continue;
            const std::string label = i + 1 == level.checkpoints.size() ? "FINISH" : std::to_string(i + 1);
            const PointF at = view.toScreen(checkpointLabelPoint(level, i, view.pixels_per_metre, ts));
            keep(drawPlatedLabel(canvas, static_cast<int>(at.x) - Canvas::textWidth(label, ts) / 2,
                                 static_cast<int>(at.y) - Canvas::textHeight(ts) / 2, label, ts));
        }
    if (options.spawns)
        for (std::size_t i = 0; i < level.spawns.size(); ++i) {
            const LevelSpawn& s = level.spawns[i];
            if (!seen(s.position - Vec2{3, 3}, s.position + Vec2{3, 3})) continue;
            const Vec2 f = directionFromDegrees(s.heading_deg);
            const PointF at = view.toScreen(s.position + Vec2{-f.y, f.x} * 2.5);
            keep(drawPlatedLabel(canvas, static_cast<int>(at.x), static_cast<int>(at.y), std::to_string(i + 1), ts));
        }
}

}  // namespace

void drawLevelLabels(Canvas& canvas, const LevelDef& level, const View& view, const LevelArtOptions& options) {
    drawLevelLabels(canvas, level, view, options, nullptr);
}

void drawLevelArea(Canvas& canvas, const LevelDef& level, const View& view, RectI area,
                   const LevelArtOptions& options) {
    const auto surface = [&](int i) {
        return level.surfaces.at(static_cast<std::size_t>(i)).color;
    };
    const bool whole = area.x <= 0 && area.y <= 0 && area.x + area.w >= canvas.width() &&
                       area.y + area.h >= canvas.height();
    // What may show in the area: its world box grown by the art's reach
    // (text scales with options.text_scale).
    const double reach = (kLevelArtReachPx * std::max(1, options.text_scale)) / view.pixels_per_metre;
    Aabb cull;  // all four corners: a turned view's area is a turned box
    cull.add(view.toWorld(area.x, area.y));
    cull.add(view.toWorld(area.x + area.w, area.y));
    cull.add(view.toWorld(area.x, area.y + area.h));
    cull.add(view.toWorld(area.x + area.w, area.y + area.h));
    cull.min = cull.min - Vec2{reach, reach};
    cull.max = cull.max + Vec2{reach, reach};
    auto pointsBox = [](const std::vector<Vec2>& pts) {
        Aabb b;
        for (const Vec2& p : pts) b.add(p);
        return b;
    };
    auto segmentBox = [](Vec2 a, Vec2 b) {
        Aabb box;
        box.add(a);
        box.add(b);
        return box;
    };

    if (whole) {
        canvas.clear(surface(level.default_surface));
    } else {
        canvas.setClip(area);
        canvas.fillRect(area, surface(level.default_surface));
    }
    for (const LevelRegion& r : level.regions)
        if (cull.overlaps(shapeBounds(r.shape))) fillShape(canvas, r.shape, view, surface(r.surface));
    if (options.game) textureGround(canvas, LevelGround(level), view, area);

    if (options.driving_line && level.driving_line.points.size() >= 3 &&
        cull.overlaps(pointsBox(level.driving_line.points)))
        canvas.polyline(toScreen(view, drivingLinePath(level.driving_line, 2.0)),
                        std::max(1.0f, view.toPixels(0.3)), Rgba{kDrivingLineColor, 200}, true);

    if (options.checkpoints) {
        const float w = std::max(options.min_line_px, view.toPixels(kCheckpointWidth));
        for (std::size_t i = 0; i < level.checkpoints.size(); ++i) {
            const LevelCheckpoint& cp = level.checkpoints[i];
            if (!cull.overlaps(segmentBox(cp.a, cp.b))) continue;
            if (i + 1 == level.checkpoints.size()) drawFinish(canvas, cp, view, 2.0f * options.min_line_px);
            else drawCheckpoint(canvas, cp, view, w);
        }
    }

    if (options.slopes) drawSlopeArrows(canvas, level, view, options.text_scale, &cull);

    // Outside the wall round the track is out of play: shaded, so it does
    // not read as more road.
    if (options.shade_out_of_play)
        if (const int outer = playLoop(level); outer >= 0)
            shadeOutside(canvas, level.walls[static_cast<std::size_t>(outer)].points, view, area, kOutOfPlayShade);

    // The sun's shadows first, under the blocks and walls that cast them.
    if (options.game) {
        for (std::size_t i : blockWalls(level))
            if (cull.overlaps(pointsBox(level.walls[i].points))) blockShadow(canvas, level.walls[i].points, view);
        for (const LevelWall& wall : level.walls)
            if (cull.overlaps(pointsBox(wall.points))) wallShadow(canvas, wall.points, wall.loop, kWallWidth, view);
    }
    // Blocks filled, so a city's houses read as buildings, not as roads.
    for (std::size_t i : blockWalls(level))
        if (cull.overlaps(pointsBox(level.walls[i].points)))
            canvas.fillPolygon(toScreen(view, level.walls[i].points), kBlockColor);
    if (options.game) {
        // Trees where the ground is natural, roofs in a town.
        const SurfaceLook ground = surfaceLook(level.surfaces.at(static_cast<std::size_t>(level.default_surface)).name);
        const bool snowy = ground == SurfaceLook::Snow || ground == SurfaceLook::Powder || ground == SurfaceLook::Ice;
        const bool forest = snowy || ground == SurfaceLook::Grass || ground == SurfaceLook::Dirt ||
                            ground == SurfaceLook::Mud || ground == SurfaceLook::Gravel;
        textureBlocks(canvas, kBlockColor, forest, snowy, view, area);
    }
    const float wall_w = std::max(options.min_line_px, view.toPixels(kWallWidth));
    for (const LevelWall& wall : level.walls)
        if (cull.overlaps(pointsBox(wall.points))) {
            if (options.game) drawBarrier(canvas, wall.points, wall.loop, kWallWidth, view, options.min_line_px);
            else canvas.polyline(toScreen(view, wall.points), wall_w, kWallColor, wall.loop);
        }

    for (const LevelObstacle& o : level.obstacles) {
        const bool dynamic = o.mass_kg > 0.0;
        if (dynamic && !options.dynamic_props) continue;
        if (!cull.overlaps(shapeBounds(o.shape))) continue;
        drawObstacle(canvas, o.shape, o.shape.center, physics::degToRad(o.shape.angle_deg), view,
                     dynamic ? kPropColor : kObstacleColor, options.min_line_px);
    }

    // Scenery over the ground, walls and props it stands among (a tree's
    // crown over the verge's wall), under the spawns and the labels.
    for (const LevelScenery& piece : level.scenery)
        if (cull.overlaps(sceneryBounds(piece))) drawScenery(canvas, piece, view, options.game);

    const auto near_spawn = [&](std::size_t i) {
        return cull.overlaps(segmentBox(level.spawns[i].position - Vec2{3, 3}, level.spawns[i].position + Vec2{3, 3}));
    };
    if (options.spawns)
        for (std::size_t i = 0; i < level.spawns.size(); ++i)
            if (near_spawn(i)) drawSpawn(canvas, level.spawns[i], view);

    // The labels last, each on its dark plate: over walls, shading and
    // arrows, readable on snow as on asphalt.
    if (!options.defer_labels) drawLevelLabels(canvas, level, view, options, &cull);
    if (!whole) canvas.resetClip();
}

}  // namespace traction::render
