#include "labels.hpp"

#include <algorithm>
#include <cmath>

namespace traction::render {

RectI labelPlate(int x, int y, const std::string& text, int scale) {
    const int m = 2 * scale;
    return {x - m, y - m, Canvas::textWidth(text, scale) + 2 * m, Canvas::textHeight(scale) + 2 * m};
}

RectI drawPlatedLabel(Canvas& canvas, int x, int y, const std::string& text, int scale, Rgba ink) {
    const RectI plate = labelPlate(x, y, text, scale);
    canvas.fillRect(plate, Rgba{0, 0, 0, 180});
    canvas.text(x, y, text, ink, scale);
    return plate;
}

bool overlaps(RectI a, RectI b) {
    return a.w > 0 && a.h > 0 && b.w > 0 && b.h > 0 && a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h &&
           b.y < a.y + a.h;
}

RectI LabelPlacer::place(Canvas& canvas, PointF anchor, float gap, const std::string& text, int scale, Rgba ink) {
    const int tw = Canvas::textWidth(text, scale), th = Canvas::textHeight(scale);
    const int m = 2 * scale;
    // Candidate top-left corners of the text: right, left, above, below, the
    // diagonals; then the same twice as far.
    std::vector<std::pair<int, int>> spots;
    for (const float k : {1.0f, 2.0f}) {
        const float g = gap * k + static_cast<float>(m);
        const int ax = static_cast<int>(std::lround(anchor.x)), ay = static_cast<int>(std::lround(anchor.y));
        const int gx = static_cast<int>(std::lround(g));
        spots.insert(spots.end(), {{ax + gx, ay - th / 2},
                                   {ax - gx - tw, ay - th / 2},
                                   {ax - tw / 2, ay - gx - th},
                                   {ax - tw / 2, ay + gx},
                                   {ax + gx, ay - gx - th},
                                   {ax - gx - tw, ay - gx - th},
                                   {ax + gx, ay + gx},
                                   {ax - gx - tw, ay + gx}});
    }
    int best = 0, best_cost = -1;
    for (std::size_t i = 0; i < spots.size(); ++i) {
        const RectI plate = labelPlate(spots[i].first, spots[i].second, text, scale);
        const bool inside = plate.x >= bounds_.x && plate.y >= bounds_.y && plate.x + plate.w <= bounds_.x + bounds_.w &&
                            plate.y + plate.h <= bounds_.y + bounds_.h;
        int cost = inside ? 0 : 1000;
        for (const RectI& t : taken_) cost += overlaps(plate, t) ? 1 : 0;
        if (best_cost < 0 || cost < best_cost) {
            best_cost = cost;
            best = static_cast<int>(i);
        }
        if (cost == 0) break;
    }
    const auto [x, y] = spots[static_cast<std::size_t>(best)];
    const RectI plate = drawPlatedLabel(canvas, x, y, text, scale, ink);
    taken_.push_back(plate);
    return plate;
}

}  // namespace traction::render
