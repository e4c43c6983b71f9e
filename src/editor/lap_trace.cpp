#include "lap_trace.hpp"

#include <algorithm>
#include <cmath>

namespace traction::editor {

namespace {
constexpr double kSlideAngleRad = 0.14;  // 8°: past the buggy's peak-grip slip angle
constexpr double kSlideRatio = 0.2;      // locking or spinning
constexpr double kMovingMps = 3.0;       // slower than this nothing counts as a slide
constexpr double kCornerDrop = 3.0;      // m/s a corner slows the car by, at least, and it gains again
}  // namespace

LapSample lapSample(const VehicleState& state, const DriverInput& input) {
    LapSample s;
    s.p = state.position;
    s.speed_mps = state.speed_mps;
    s.braking = input.brake > 0.25;
    if (state.speed_mps > kMovingMps)
        for (const TyreState& t : state.tyres)
            s.sliding = s.sliding || std::fabs(t.slip_angle_rad) > kSlideAngleRad || std::fabs(t.slip_ratio) > kSlideRatio;
    return s;
}

void addSample(LapTrace& trace, const LapSample& s, double spacing_m) {
    if (!trace.samples.empty() && !s.braking && !s.sliding && (s.p - trace.samples.back().p).length() < spacing_m) return;
    trace.samples.push_back(s);
}

LapMarks lapMarks(const std::vector<LapSample>& samples) {
    LapMarks m;
    if (samples.size() < 3) return m;
    for (std::size_t i = 0; i < samples.size(); ++i)
        if (m.top < 0 || samples[i].speed_mps > samples[static_cast<std::size_t>(m.top)].speed_mps) m.top = static_cast<int>(i);
    const double half = 0.5 * samples[static_cast<std::size_t>(m.top)].speed_mps;
    std::size_t from = 0;
    while (from < samples.size() && samples[from].speed_mps < half) ++from;
    // A corner is where the car slowed and then sped up again, by at least
    // kCornerDrop either way (a gear change's dip is not one): the lowest
    // such speed past `from`.
    const std::size_t n = samples.size();
    std::vector<double> before(n, 0.0), after(n, 0.0);  // the fastest up to and from each sample
    for (std::size_t i = from; i < n; ++i) before[i] = std::max(i > from ? before[i - 1] : 0.0, samples[i].speed_mps);
    for (std::size_t i = n; i-- > from;) after[i] = std::max(i + 1 < n ? after[i + 1] : 0.0, samples[i].speed_mps);
    for (std::size_t i = from; i < n; ++i) {
        const double v = samples[i].speed_mps;
        if (before[i] - v < kCornerDrop || after[i] - v < kCornerDrop) continue;
        if (m.slowest < 0 || v < samples[static_cast<std::size_t>(m.slowest)].speed_mps) m.slowest = static_cast<int>(i);
    }
    return m;
}

render::Rgba speedColour(double speed, double top) {
    const double f = top > 0.0 ? std::clamp(speed / top, 0.0, 1.0) : 0.0;
    // Four stops: blue, green, yellow, red.
    static const render::Rgba stops[] = {{40, 90, 255}, {40, 220, 80}, {255, 230, 40}, {255, 40, 30}};
    const double x = f * 3.0;
    const int k = std::min(2, static_cast<int>(x));
    const double t = x - k;
    auto mix = [&](std::uint8_t a, std::uint8_t b) { return static_cast<std::uint8_t>(std::lround(a + (b - a) * t)); };
    return {mix(stops[k].r, stops[k + 1].r), mix(stops[k].g, stops[k + 1].g), mix(stops[k].b, stops[k + 1].b)};
}

}  // namespace traction::editor
