#include "traction/render/racing_line_picture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "traction/physics/constants.hpp"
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
                           const std::string& title) {
    const View view = drawLevelPicture(canvas, level);
    const std::size_t n = line.size();
    if (n < 2 || plan.v_mps.size() != n) return;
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
    // The slowest corner and the top speed.
    const PointF low = view.toScreen(line.points[plan.slowest_corner_at]);
    const PointF top = view.toScreen(line.points[plan.top_speed_at]);
    canvas.ring(low, w * 4.0f, 2.0f, Rgba(40, 60, 255));
    canvas.ring(top, w * 4.0f, 2.0f, Rgba(255, 30, 20));
    char buf[160];
    std::snprintf(buf, sizeof buf, "%.0f KM/H", physics::mpsToKmh(plan.slowest_corner_mps));
    canvas.text(static_cast<int>(low.x + w * 5), static_cast<int>(low.y - 4), buf, Rgba(255, 255, 255), 2);
    std::snprintf(buf, sizeof buf, "%.0f KM/H", physics::mpsToKmh(plan.top_speed_mps));
    canvas.text(static_cast<int>(top.x + w * 5), static_cast<int>(top.y - 4), buf, Rgba(255, 255, 255), 2);
    // The figures, top left, on a dark box.
    std::snprintf(buf, sizeof buf, "%s\nPREDICTED LAP %.2f S\nTOP %.0f KM/H  SLOWEST %.0f KM/H\n%.0f M LINE",
                  title.c_str(), plan.lap_time_s, physics::mpsToKmh(plan.top_speed_mps),
                  physics::mpsToKmh(plan.slowest_corner_mps), line.length_m);
    const int tw = Canvas::textWidth(buf, 2), th = Canvas::textHeight(2) * 4 + 12;
    canvas.fillRect({6, 6, tw + 12, th + 8}, Rgba(0, 0, 0, 170));
    canvas.text(12, 12, buf, Rgba(255, 255, 255), 2);
    // The speed scale beneath.
    const int sy = 12 + th + 6;
    canvas.fillRect({6, sy - 2, 212, 28}, Rgba(0, 0, 0, 170));
    for (int x = 0; x < 200; ++x)
        canvas.fillRect({12 + x, sy, 1, 10}, speedColour(plan.top_speed_mps * x / 199.0, plan.top_speed_mps));
    canvas.text(12, sy + 13, "SLOW", Rgba(255, 255, 255), 1);
    canvas.text(12 + 200 - Canvas::textWidth("FAST"), sy + 13, "FAST", Rgba(255, 255, 255), 1);
    canvas.text(12 + 80, sy + 13, "WHITE: BRAKING", Rgba(255, 255, 255), 1);
}

}  // namespace traction::render
