#include "traction/render/racing_line_picture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "traction/physics/constants.hpp"
#include "labels.hpp"
#include "legend.hpp"
#include "traction/render/level_picture.hpp"

namespace traction::render {

Rgba speedColour(double v, double top) {
    const double t = top > 0.0 ? std::clamp(v / top, 0.0, 1.0) : 0.0;
    // Five stops: blue, cyan, green, yellow, red.
    static const double stops[5][3] = {{40, 60, 255}, {0, 200, 255}, {40, 220, 60}, {255, 230, 0}, {255, 30, 20}};
    const double x = t * 4.0;
    const int k = std::min(3, static_cast<int>(x));
    const double f = x - k;
    auto mix = [&](int c) { return static_cast<std::uint8_t>(stops[k][c] + (stops[k + 1][c] - stops[k][c]) * f); };
    return Rgba(mix(0), mix(1), mix(2));
}

void drawRacingLinePicture(Canvas& canvas, const LevelDef& level, const RacingLine& line, const SpeedPlan& plan,
                           const std::string& title, PictureLayout* layout) {
    // The figures and the speed scale head the legend, beside the map (a box
    // of them on the map covered the track's corner).
    char buf[160];
    std::vector<LegendEntry> first;
    first.push_back({LegendEntry::Kind::Title, {}, title});
    std::snprintf(buf, sizeof buf, "PREDICTED LAP %.2f S", plan.lap_time_s);
    first.push_back({LegendEntry::Kind::Text, {}, buf});
    std::snprintf(buf, sizeof buf, "TOP %.0f, SLOWEST %.0f KM/H", physics::mpsToKmh(plan.top_speed_mps),
                  physics::mpsToKmh(plan.slowest_corner_mps));
    first.push_back({LegendEntry::Kind::Text, {}, buf});
    std::snprintf(buf, sizeof buf, "%.0f M LINE", line.length_m);
    first.push_back({LegendEntry::Kind::Text, {}, buf});
    std::snprintf(buf, sizeof buf, "SPEED 0 - %.0f KM/H", physics::mpsToKmh(plan.top_speed_mps));
    first.push_back({LegendEntry::Kind::Ramp, {}, buf});
    first.push_back({LegendEntry::Kind::Line, Rgb{255, 255, 255}, "BRAKING"});
    first.push_back({LegendEntry::Kind::Gap, {}, ""});
    PictureLayout own;
    PictureLayout& placed = layout ? *layout : own;
    const View view = drawLevelPictureWith(canvas, level, first, &placed, true);
    const int s = std::max(1, std::min(canvas.width() / 640, canvas.height() / 360));
    const std::size_t n = line.size();
    if (n < 2 || plan.v_mps.size() != n) {
        drawLevelLabels(canvas, level, view, levelPictureArt(s, &placed));
        drawSlopeArrows(canvas, level, view, s, nullptr, &placed.labels);
        return;
    }
    const float w = std::max(2.0f, view.toPixels(1.0));
    // The corridor's centre, thin, for reference.
    std::vector<PointF> centre;
    for (Vec2 p : line.centre) centre.push_back(view.toScreen(p));
    canvas.polyline(centre, 1.0f, Rgba(200, 200, 200, 140), true);
    // Braking zones: a white band under the line.
    for (std::size_t i = 0; i < n; ++i) {
        if (plan.phase[i] != PlanPhase::Brake) continue;
        canvas.line(view.toScreen(line.points[i]), view.toScreen(line.points[(i + 1) % n]), w * 2.6f,
                    Rgba(255, 255, 255, 230));
    }
    for (std::size_t i = 0; i < n; ++i) {
        const double v = 0.5 * (plan.v_mps[i] + plan.v_mps[(i + 1) % n]);
        canvas.line(view.toScreen(line.points[i]), view.toScreen(line.points[(i + 1) % n]), w * 1.4f,
                    speedColour(v, plan.top_speed_mps));
    }
    // The level's labels over the line (they went under it).
    drawLevelLabels(canvas, level, view, levelPictureArt(s, &placed));
    drawSlopeArrows(canvas, level, view, s, nullptr, &placed.labels);
    // The slowest corner and the top speed, ringed, their speeds beside on
    // plates clear of every other label, of the legend and of the line.
    const PointF low = view.toScreen(line.points[plan.slowest_corner_at]);
    const PointF top = view.toScreen(line.points[plan.top_speed_at]);
    const float ring = w * 4.0f;
    canvas.ring(low, ring, 2.0f, Rgba(40, 60, 255));
    canvas.ring(top, ring, 2.0f, Rgba(255, 30, 20));
    const RectI map{0, 0, placed.panels.empty() ? canvas.width() : placed.panels.front().x, canvas.height()};
    LabelPlacer labels(map);
    for (const RectI& r : placed.labels) labels.reserve(r);
    const int lw = static_cast<int>(std::ceil(w * 1.4f));
    for (std::size_t i = 0; i < n; i += 2) {
        const PointF p = view.toScreen(line.points[i]);
        labels.reserve({static_cast<int>(p.x) - lw, static_cast<int>(p.y) - lw, 2 * lw, 2 * lw});
    }
    for (const PointF p : {low, top}) {
        const int r = static_cast<int>(std::ceil(ring)) + 2;
        labels.reserve({static_cast<int>(p.x) - r, static_cast<int>(p.y) - r, 2 * r, 2 * r});
    }
    std::snprintf(buf, sizeof buf, "%.0f KM/H", physics::mpsToKmh(plan.slowest_corner_mps));
    placed.labels.push_back(labels.place(canvas, low, ring + 2.0f, buf, s));
    std::snprintf(buf, sizeof buf, "%.0f KM/H", physics::mpsToKmh(plan.top_speed_mps));
    placed.labels.push_back(labels.place(canvas, top, ring + 2.0f, buf, s));
}

}  // namespace traction::render
