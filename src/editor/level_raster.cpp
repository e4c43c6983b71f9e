#include "level_raster.hpp"

#include <algorithm>
#include <cmath>

#include "traction/render/level_art.hpp"

namespace traction::editor {

using render::RectI;

namespace {

// More changed rectangles than this are merged into their union.
constexpr std::size_t kMaxRects = 16;

Aabb pointsBox(const std::vector<Vec2>& pts) {
    Aabb b;
    for (const Vec2& p : pts) b.add(p);
    return b;
}

Aabb segmentBox(Vec2 a, Vec2 b) {
    Aabb box;
    box.add(a);
    box.add(b);
    return box;
}

Aabb spawnBox(const LevelSpawn& s) { return segmentBox(s.position - Vec2{3.0, 3.0}, s.position + Vec2{3.0, 3.0}); }

// The boxes of the items that differ between two lists: the common head and
// tail (an insert or delete leaves the rest alone) are skipped. When
// `numbered` (spawns and checkpoints wear their index, and the last checkpoint
// is the finish), a change in count repaints everything after the head.
template <typename T, typename Box>
void changedItems(const std::vector<T>& before, const std::vector<T>& after, Box box, bool numbered,
                  std::vector<Aabb>& out) {
    std::size_t head = 0;
    while (head < before.size() && head < after.size() && before[head] == after[head]) ++head;
    std::size_t tail = 0;
    if (!(numbered && before.size() != after.size()))
        while (tail < before.size() - head && tail < after.size() - head &&
               before[before.size() - 1 - tail] == after[after.size() - 1 - tail])
            ++tail;
    if (numbered && before.size() != after.size() && head > 0) --head;  // the old finish becomes a number
    for (std::size_t i = head; i + tail < before.size(); ++i) out.push_back(box(before[i]));
    for (std::size_t i = head; i + tail < after.size(); ++i) out.push_back(box(after[i]));
}

RectI clampRect(RectI r, int w, int h) {
    const int x0 = std::max(0, r.x), y0 = std::max(0, r.y);
    const int x1 = std::min(w, r.x + r.w), y1 = std::min(h, r.y + r.h);
    return {x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0)};
}

RectI unite(RectI a, RectI b) {
    const int x0 = std::min(a.x, b.x), y0 = std::min(a.y, b.y);
    const int x1 = std::max(a.x + a.w, b.x + b.w), y1 = std::max(a.y + a.h, b.y + b.h);
    return {x0, y0, x1 - x0, y1 - y0};
}

}  // namespace

LevelRaster::LevelRaster(int width, int height, render::LevelArtOptions options)
    : width_(width), height_(height), options_(options), a_(width, height), b_(width, height), front_(&a_), back_(&b_) {}

void LevelRaster::redrawAll(const LevelDef& level, const render::View& view) {
    render::drawLevel(*front_, level, view, options_);
    ++stats_.full_redraws;
    stats_.pixels_redrawn += static_cast<std::uint64_t>(width_) * static_cast<std::uint64_t>(height_);
}

void LevelRaster::redraw(const LevelDef& level, const render::View& view, std::vector<RectI> rects) {
    for (RectI& r : rects) r = clampRect(r, width_, height_);
    rects.erase(std::remove_if(rects.begin(), rects.end(), [](const RectI& r) { return r.w <= 0 || r.h <= 0; }),
                rects.end());
    if (rects.empty()) return;
    if (rects.size() > kMaxRects) {
        RectI u = rects[0];
        for (const RectI& r : rects) u = unite(u, r);
        rects = {u};
    }
    for (const RectI& r : rects) {
        render::drawLevelArea(*front_, level, view, r, options_);
        stats_.pixels_redrawn += static_cast<std::uint64_t>(r.w) * static_cast<std::uint64_t>(r.h);
    }
    ++stats_.partial_redraws;
}

std::vector<RectI> LevelRaster::changedRects(const LevelDef& before, const LevelDef& after,
                                             const render::View& view) const {
    std::vector<Aabb> boxes;
    changedItems(before.regions, after.regions, [](const LevelRegion& r) { return shapeBounds(r.shape); }, false, boxes);
    changedItems(before.walls, after.walls, [](const LevelWall& w) { return pointsBox(w.points); }, false, boxes);
    changedItems(before.obstacles, after.obstacles, [](const LevelObstacle& o) { return shapeBounds(o.shape); }, false,
                 boxes);
    changedItems(before.spawns, after.spawns, spawnBox, true, boxes);
    changedItems(before.checkpoints, after.checkpoints,
                 [](const LevelCheckpoint& c) { return segmentBox(c.a, c.b); }, true, boxes);
    changedItems(before.scenery, after.scenery, [](const LevelScenery& p) { return sceneryBounds(p); }, false, boxes);
    if (!(before.driving_line == after.driving_line)) {
        boxes.push_back(pointsBox(before.driving_line.points));
        boxes.push_back(pointsBox(after.driving_line.points));
    }
    // Where checkpoint labels go depends on the spawns too.
    if (!(before.spawns == after.spawns))
        for (std::size_t i = 0; i < std::min(before.checkpoints.size(), after.checkpoints.size()); ++i)
            if (!(render::checkpointLabelPoint(before, i, view.pixels_per_metre, options_.text_scale) ==
                  render::checkpointLabelPoint(after, i, view.pixels_per_metre, options_.text_scale))) {
                boxes.push_back(segmentBox(before.checkpoints[i].a, before.checkpoints[i].b));
                boxes.push_back(segmentBox(after.checkpoints[i].a, after.checkpoints[i].b));
            }
    // Which loops are filled as blocks depends on the spawns.
    const auto blocks_before = render::blockWalls(before), blocks_after = render::blockWalls(after);
    if (blocks_before != blocks_after) {
        for (std::size_t i : blocks_before) boxes.push_back(pointsBox(before.walls[i].points));
        for (std::size_t i : blocks_after) boxes.push_back(pointsBox(after.walls[i].points));
    }
    std::vector<RectI> rects;
    const auto pad = static_cast<float>(render::kLevelArtReachPx * std::max(1, options_.text_scale));
    for (const Aabb& b : boxes) {
        if (b.empty()) continue;
        const render::PointF p0 = view.toScreen({b.min.x, b.max.y});
        const render::PointF p1 = view.toScreen({b.max.x, b.min.y});
        if (!(std::isfinite(p0.x) && std::isfinite(p0.y) && std::isfinite(p1.x) && std::isfinite(p1.y))) continue;
        const float x0 = std::max(p0.x - pad, -1.0f), y0 = std::max(p0.y - pad, -1.0f);
        const float x1 = std::min(p1.x + pad, static_cast<float>(width_) + 1.0f);
        const float y1 = std::min(p1.y + pad, static_cast<float>(height_) + 1.0f);
        if (x1 <= x0 || y1 <= y0) continue;
        const int ix = static_cast<int>(std::floor(x0)), iy = static_cast<int>(std::floor(y0));
        rects.push_back({ix, iy, static_cast<int>(std::ceil(x1)) - ix, static_cast<int>(std::ceil(y1)) - iy});
    }
    return rects;
}

const render::Canvas& LevelRaster::update(const LevelDef& level, std::uint64_t revision, const render::View& view) {
    const bool same_scale = valid_ && view.pixels_per_metre == view_.pixels_per_metre;
    const bool level_changed = !valid_ || revision != drawn_revision_;
    // What changes everything: the surfaces (colours), the default one, and
    // which wall is the one round the track (all outside it is shaded).
    const bool global = !valid_ || !(level.surfaces == drawn_.surfaces) || level.default_surface != drawn_.default_surface ||
                        (level_changed && render::playLoop(level) != render::playLoop(drawn_));
    if (!same_scale || global) {
        view_ = view;
        if (level_changed) drawn_ = level;
        drawn_revision_ = revision;
        valid_ = true;
        redrawAll(level, view);
        return *front_;
    }

    // A pan by whole pixels: move what is drawn, redraw the strips uncovered.
    if (!(view.top_left == view_.top_left)) {
        const double fx = (view.top_left.x - view_.top_left.x) * view.pixels_per_metre;
        const double fy = (view_.top_left.y - view.top_left.y) * view.pixels_per_metre;
        const double rx = std::round(fx), ry = std::round(fy);
        if (std::fabs(fx - rx) > 1e-3 || std::fabs(fy - ry) > 1e-3 || std::fabs(rx) >= width_ ||
            std::fabs(ry) >= height_) {
            view_ = view;
            if (level_changed) drawn_ = level;
            drawn_revision_ = revision;
            redrawAll(level, view);
            return *front_;
        }
        const int dx = static_cast<int>(rx), dy = static_cast<int>(ry);  // content moves by (−dx, −dy)
        back_->blit(*front_, RectI{std::max(0, dx), std::max(0, dy), width_ - std::abs(dx), height_ - std::abs(dy)},
                    RectI{std::max(0, -dx), std::max(0, -dy), width_ - std::abs(dx), height_ - std::abs(dy)});
        std::swap(front_, back_);
        view_ = view;
        ++stats_.scrolls;
        std::vector<RectI> strips;
        if (dx > 0) strips.push_back({width_ - dx, 0, dx, height_});
        if (dx < 0) strips.push_back({0, 0, -dx, height_});
        if (dy > 0) strips.push_back({0, height_ - dy, width_, dy});
        if (dy < 0) strips.push_back({0, 0, width_, -dy});
        // The strips show the level as it was drawn; an edit is applied below.
        redraw(drawn_, view_, strips);
    }

    if (level_changed) {
        redraw(level, view_, changedRects(drawn_, level, view_));
        drawn_ = level;
        drawn_revision_ = revision;
    }
    return *front_;
}

}  // namespace traction::editor
