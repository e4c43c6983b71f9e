#include "traction/render/overview.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "labels.hpp"
#include "legend.hpp"
#include "traction/physics/constants.hpp"
#include "traction/render/level_art.hpp"
#include "traction/render/palette.hpp"

namespace traction::render {

namespace {

// Below this the driver is not braking (pedal fraction).
constexpr double kBrakeThreshold = 0.05;
// A run whose paths span less than this share of the level (both ways) is
// framed on its own extent: a brake test's 60 m are lost in a 300 m level.
constexpr double kOwnExtentShare = 0.4;
// Ground round a run framed on its own extent: this share of its size, at least kOwnMarginMinM.
constexpr double kOwnMarginShare = 0.25;
constexpr double kOwnMarginMinM = 15.0;

}  // namespace

View overviewView(const LevelDef& level, const RunTrace& trace, RectI area) {
    Aabb run;
    for (const CarTrace& c : trace.cars())
        for (const CarSample& s : c.samples) run.add(s.position);
    const Aabb whole = levelBounds(level);
    if (run.empty()) return pictureView(level, area);
    const Vec2 size = run.max - run.min, level_size = whole.max - whole.min;
    if (size.x > kOwnExtentShare * level_size.x || size.y > kOwnExtentShare * level_size.y)
        return pictureView(level, area);
    const double margin = std::max(kOwnMarginMinM, kOwnMarginShare * std::max(size.x, size.y));
    run.min = run.min - Vec2{margin, margin};
    run.max = run.max + Vec2{margin, margin};
    return fitView(run, area);
}

View drawOverview(Canvas& canvas, const LevelDef& level, const RunTrace& trace) {
    const int w = canvas.width(), h = canvas.height();
    const int s = std::max(1, std::min(w / 640, h / 360));
    const double vmax_kmh = physics::mpsToKmh(trace.maxSpeed());

    char buf[128];
    std::vector<LegendEntry> entries;
    entries.push_back({LegendEntry::Kind::Title, {}, level.name.empty() ? "LEVEL" : level.name});
    std::snprintf(buf, sizeof buf, "SPEED 0 - %.0f KM/H", vmax_kmh);
    entries.push_back({LegendEntry::Kind::Ramp, {}, buf});
    entries.push_back({LegendEntry::Kind::Line, kBrakeMarkColor, "BRAKING"});
    entries.push_back({LegendEntry::Kind::Line, kSlideMarkColor, "TYRE PAST BUDGET"});
    entries.push_back({LegendEntry::Kind::Ring, kCheckpointColor, "CHECKPOINT CROSSED"});
    entries.push_back({LegendEntry::Kind::Gap, {}, ""});
    for (std::size_t i = 0; i < trace.cars().size(); ++i) {
        const CarTrace& c = trace.cars()[i];
        int laps = 0;
        for (const TraceCrossing& x : trace.crossings()) laps += x.car == i && x.lap ? 1 : 0;
        double top = 0.0;
        for (const CarSample& cs : c.samples) top = std::max(top, cs.speed_mps);
        std::snprintf(buf, sizeof buf, "CAR %zu %s", i + 1, c.vehicle.c_str());
        entries.push_back({LegendEntry::Kind::Swatch, carColor(i), buf});
        std::snprintf(buf, sizeof buf, "  MAX %.0f KM/H, %d LAP%s", physics::mpsToKmh(top), laps, laps == 1 ? "" : "S");
        entries.push_back({LegendEntry::Kind::Text, {}, buf});
    }
    const int legend_w = std::min(legendWidth(entries, s), w / 2);

    const View view = overviewView(level, trace, RectI{0, 0, w - legend_w, h});
    LevelArtOptions art;
    art.min_line_px = 1.0f;
    drawLevel(canvas, level, view, art);

    LabelPlacer labels(RectI{0, 0, w - legend_w, h});
    const float path_w = std::max(2.0f, 1.5f * static_cast<float>(s));
    const float brake_w = path_w + 4.0f * static_cast<float>(s);
    const float slide_w = path_w + 8.0f * static_cast<float>(s);
    for (std::size_t car = 0; car < trace.cars().size(); ++car) {
        const auto& ss = trace.cars()[car].samples;
        if (ss.empty()) continue;
        // Bands under the path: slides widest, then braking, then the path.
        for (int pass = 0; pass < 3; ++pass) {
            std::size_t from = 0;
            for (std::size_t i = 1; i < ss.size(); ++i) {
                const PointF a = view.toScreen(ss[from].position), b = view.toScreen(ss[i].position);
                const float dx = b.x - a.x, dy = b.y - a.y;
                // Join ticks until the path has moved a pixel (a stopped car
                // would otherwise pile up squares).
                if (dx * dx + dy * dy < 1.0f && i + 1 < ss.size()) continue;
                const CarSample& c = ss[i];
                if (pass == 0 && c.skidding) canvas.line(a, b, slide_w, kSlideMarkColor);
                if (pass == 1 && c.brake > kBrakeThreshold) canvas.line(a, b, brake_w, kBrakeMarkColor);
                if (pass == 2) {
                    const double f = trace.maxSpeed() > 0.0 ? c.speed_mps / trace.maxSpeed() : 0.0;
                    canvas.line(a, b, path_w, speedColor(f));
                    canvas.fillCircle(b, 0.5f * path_w, speedColor(f));
                }
                from = i;
            }
        }
        // The start: the car's colour, numbered.
        const PointF start = view.toScreen(ss.front().position);
        canvas.fillCircle(start, 3.0f * path_w, carColor(car));
        labels.place(canvas, start, 3.0f * path_w, std::to_string(car + 1), s);
    }
    // Crossings: a ring round the point, clear of the path inside it, and
    // the checkpoint's number (L and the lap at the finish).
    const float ring_r = 3.0f * path_w + 2.0f * static_cast<float>(s);
    for (const TraceCrossing& x : trace.crossings()) {
        const PointF p = view.toScreen(x.position);
        // A dark rim under the light ring keeps it visible on snow and ice.
        canvas.ring(p, ring_r, 3.0f * static_cast<float>(s), Rgba{30, 30, 34});
        canvas.ring(p, ring_r, static_cast<float>(s), kCheckpointColor);
        int lap = 0;
        for (const TraceCrossing& y : trace.crossings())
            if (y.car == x.car && y.lap && y.tick <= x.tick) ++lap;
        const std::string label = x.lap ? "L" + std::to_string(lap) : std::to_string(x.checkpoint + 1);
        // White text on a dark plate beside the ring, clear of the others.
        labels.place(canvas, p, ring_r + 2.0f, label, s);
    }
    drawLegend(canvas, RectI{w - legend_w, 0, legend_w, h}, entries, s, &view);
    return view;
}

}  // namespace traction::render
