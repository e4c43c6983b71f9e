#include "traction/track_shape.hpp"

#include <algorithm>
#include <cmath>

#include "traction/level_geometry.hpp"
#include "traction/physics/constants.hpp"
#include "traction/physics/portable_math.hpp"

namespace traction {

namespace {

constexpr int kMaxSamples = 20000;
constexpr double kGridRow = 8.0;      // m between rows of the grid (a 4.8 m car and a gap)
constexpr double kGridStagger = 4.0;  // m the right-hand column stands behind the left
constexpr double kGridBack = 6.0;     // m from the finish line to the back of the grid
constexpr double kLineStep = 10.0;    // m between driving line corners
constexpr double kCheckpointInset = 0.2;  // m a checkpoint's ends stay short of the walls

double cm(double v) { return std::round(v * 100.0) / 100.0 + 0.0; }
Vec2 cm(Vec2 p) { return {cm(p.x), cm(p.y)}; }
Vec2 leftOf(Vec2 d) { return {-d.y, d.x}; }

// The control points without repeated neighbours (the last against the first too).
std::vector<TrackControl> distinct(const std::vector<TrackControl>& in) {
    std::vector<TrackControl> out;
    for (const TrackControl& c : in)
        if (out.empty() || !(out.back().point == c.point)) out.push_back(c);
    while (out.size() > 1 && out.back().point == out.front().point) out.pop_back();
    return out;
}

// Smooth 0..1 for the width between two control points (no kink at either).
double ease(double u) { return u * u * (3.0 - 2.0 * u); }

// Where two segments cross (they are known to).
Vec2 crossing(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
    const Vec2 r = b - a, s = d - c;
    const double den = cross(r, s);
    if (den == 0.0) return b;
    return a + r * (cross(c - a, s) / den);
}

}  // namespace

Vec2 splinePoint(const std::vector<TrackControl>& controls, int segment, double u) {
    const int n = static_cast<int>(controls.size());
    if (n == 0) return {};
    auto at = [&](int k) { return controls[static_cast<std::size_t>(((k % n) + n) % n)].point; };
    const Vec2 p0 = at(segment - 1), p1 = at(segment), p2 = at(segment + 1), p3 = at(segment + 2);
    // Centripetal parameterisation (α = 1/2): no cusps or loops within a
    // segment however unevenly the points are spaced.
    auto knot = [](Vec2 a, Vec2 b) { return std::max(std::sqrt((b - a).length()), 1e-6); };
    const double t0 = 0.0, t1 = t0 + knot(p0, p1), t2 = t1 + knot(p1, p2), t3 = t2 + knot(p2, p3);
    const double t = t1 + (t2 - t1) * std::clamp(u, 0.0, 1.0);
    auto lerp = [](Vec2 a, Vec2 b, double ta, double tb, double tt) {
        return a * ((tb - tt) / (tb - ta)) + b * ((tt - ta) / (tb - ta));
    };
    const Vec2 a1 = lerp(p0, p1, t0, t1, t), a2 = lerp(p1, p2, t1, t2, t), a3 = lerp(p2, p3, t2, t3, t);
    const Vec2 b1 = lerp(a1, a2, t0, t2, t), b2 = lerp(a2, a3, t1, t3, t);
    return lerp(b1, b2, t1, t2, t);
}

std::vector<TrackSample> sampleCentreline(const std::vector<TrackControl>& raw, double step_m) {
    const std::vector<TrackControl> c = distinct(raw);
    const int n = static_cast<int>(c.size());
    if (n < 3 || !(step_m > 0.0)) return {};
    // Densely first (about every 0.25 m, 8..400 a segment), then evenly by length.
    std::vector<Vec2> dense;
    std::vector<double> width;
    for (int k = 0; k < n; ++k) {
        const double chord = (c[static_cast<std::size_t>((k + 1) % n)].point - c[static_cast<std::size_t>(k)].point).length();
        const int sub = std::clamp(static_cast<int>(std::ceil(chord / 0.25)), 8, 400);
        for (int j = 0; j < sub; ++j) {
            const double u = static_cast<double>(j) / sub;
            dense.push_back(splinePoint(c, k, u));
            const double w0 = c[static_cast<std::size_t>(k)].width_m, w1 = c[static_cast<std::size_t>((k + 1) % n)].width_m;
            width.push_back(w0 + (w1 - w0) * ease(u));
        }
    }
    dense.push_back(dense.front());
    width.push_back(width.front());
    std::vector<double> along(dense.size(), 0.0);
    for (std::size_t i = 1; i < dense.size(); ++i) along[i] = along[i - 1] + (dense[i] - dense[i - 1]).length();
    const double length = along.back();
    if (!(length > 0.0) || !std::isfinite(length)) return {};
    const int count = std::clamp(static_cast<int>(std::lround(length / step_m)), 8, kMaxSamples);
    std::vector<TrackSample> out;
    out.reserve(static_cast<std::size_t>(count));
    std::size_t j = 0;
    for (int i = 0; i < count; ++i) {
        const double s = length * i / count;
        while (j + 2 < dense.size() && along[j + 1] < s) ++j;
        const double seg = along[j + 1] - along[j];
        const double f = seg > 0.0 ? (s - along[j]) / seg : 0.0;
        TrackSample t;
        t.p = dense[j] + (dense[j + 1] - dense[j]) * f;
        t.width_m = width[j] + (width[j + 1] - width[j]) * f;
        t.s_m = s;
        out.push_back(t);
    }
    for (int i = 0; i < count; ++i) {
        const Vec2 d = out[static_cast<std::size_t>((i + 1) % count)].p - out[static_cast<std::size_t>((i + count - 1) % count)].p;
        const double len = d.length();
        out[static_cast<std::size_t>(i)].dir = len > 0.0 ? d * (1.0 / len) : Vec2{1.0, 0.0};
    }
    return out;
}

std::vector<Vec2> removeFolds(std::vector<Vec2> loop) {
    // One sweep: at each point look a little ahead (a fold spans few points:
    // a quarter of the loop, 400 at most) for a segment crossing this one,
    // cut the fold out and look again from the same point.
    std::size_t i = 0;
    while (i < loop.size() && loop.size() >= 4) {
        const std::size_t n = loop.size();
        const std::size_t reach = std::clamp<std::size_t>(n / 4, 2, 400);
        const Vec2 a = loop[i], b = loop[(i + 1) % n];
        bool cut = false;
        for (std::size_t k = 2; k <= reach && !cut; ++k) {
            const std::size_t j = (i + k) % n;
            if ((j + 1) % n == i) break;  // the segment just before i: they share a point
            const Vec2 c = loop[j], d = loop[(j + 1) % n];
            if (!segmentsIntersect(a, b, c, d)) continue;
            const Vec2 x = crossing(a, b, c, d);
            // Points i+1 .. i+k go; the crossing takes their place.
            std::vector<Vec2> next;
            next.reserve(n);
            std::size_t new_i = 0;
            for (std::size_t m = 0; m < n; ++m) {
                const std::size_t from_i = (m + n - i) % n;  // 0 at i
                if (from_i >= 1 && from_i <= k) {
                    if (from_i == 1) next.push_back(x);
                    continue;
                }
                if (m == i) new_i = next.size();
                next.push_back(loop[m]);
            }
            loop = std::move(next);
            i = new_i;
            cut = true;
        }
        if (!cut) ++i;
    }
    return loop;
}

std::vector<Vec2> offsetLoop(const std::vector<TrackSample>& samples, double extra_m, double side) {
    std::vector<Vec2> raw;
    raw.reserve(samples.size());
    for (const TrackSample& t : samples) raw.push_back(t.p + leftOf(t.dir) * (side * (0.5 * t.width_m + extra_m)));
    std::vector<Vec2> out;
    for (Vec2 p : removeFolds(std::move(raw))) {
        p = cm(p);
        if (out.empty() || (p - out.back()).length() >= 0.05) out.push_back(p);
    }
    while (out.size() > 1 && (out.back() - out.front()).length() < 0.05) out.pop_back();
    return out;
}

std::pair<double, double> gridSlot(int k, int spawns, double width_m) {
    auto behind = [](int i) { return (i / 2) * kGridRow + (i % 2) * kGridStagger; };
    double deepest = 0.0;
    for (int i = 0; i < spawns; ++i) deepest = std::max(deepest, behind(i));
    const double along = kGridBack + deepest - behind(k);
    const double across = (k % 2 == 0 ? 1.0 : -1.0) * 0.25 * width_m;
    return {along, spawns == 1 ? 0.0 : across};
}

TrackGeometry buildTrack(const TrackSpec& spec) {
    TrackGeometry g;
    for (const TrackControl& c : spec.controls)
        if (!(c.width_m > 0.0) || !std::isfinite(c.width_m) || !std::isfinite(c.point.x) || !std::isfinite(c.point.y)) {
            g.problem = "every control point needs a finite position and a width > 0 m";
            return g;
        }
    const double margin = std::clamp(std::isfinite(spec.margin_m) ? spec.margin_m : 0.0, 0.0, 100.0);
    const int checkpoints = std::clamp(spec.checkpoints, 2, 100);
    const int spawns = std::clamp(spec.spawns, 0, 32);
    const std::vector<TrackSample> s = sampleCentreline(spec.controls, 2.0);
    if (s.empty()) {
        g.problem = "a centreline needs at least 3 different points";
        return g;
    }
    const std::size_t n = s.size();
    g.length_m = s.back().s_m + (s.front().p - s.back().p).length();
    const double L = g.length_m;
    // The station nearest a distance along (the samples are evenly spaced).
    auto at = [&](double dist) -> const TrackSample& {
        const double f = std::fmod(std::fmod(dist, L) + L, L) / L;
        return s[static_cast<std::size_t>(std::lround(f * static_cast<double>(n))) % n];
    };

    // The surface: the ring between the two edges, cut across at the finish
    // and half way round into two simple polygons (one polygon cannot hold a
    // ring, and painting the infield over it would cover what is there).
    const std::size_t half = n / 2;
    for (const auto& [from, to] : {std::pair<std::size_t, std::size_t>{0, half}, {half, n}}) {
        std::vector<Vec2> poly;
        for (std::size_t i = from; i <= to; ++i) {
            const TrackSample& t = s[i % n];
            poly.push_back(t.p + leftOf(t.dir) * (0.5 * t.width_m));
        }
        for (std::size_t i = to + 1; i-- > from;) {
            const TrackSample& t = s[i % n];
            poly.push_back(t.p - leftOf(t.dir) * (0.5 * t.width_m));
        }
        std::vector<Vec2> clean;
        for (Vec2 p : removeFolds(std::move(poly))) {
            p = cm(p);
            if (clean.empty() || (p - clean.back()).length() >= 0.05) clean.push_back(p);
        }
        while (clean.size() > 1 && (clean.back() - clean.front()).length() < 0.05) clean.pop_back();
        g.surface.push_back(std::move(clean));
    }
    g.left_wall = offsetLoop(s, margin, +1.0);
    g.right_wall = offsetLoop(s, margin, -1.0);

    // The driving line: the centreline every ~10 m, corners rounded as much
    // as the shortest leg allows (an arc starts r·tan(turn/2) before its corner).
    const int corners = std::max(8, static_cast<int>(std::lround(L / kLineStep)));
    for (int k = 0; k < corners; ++k) g.line.push_back(cm(at(L * k / corners).p));
    double radius = 8.0;
    const std::size_t m = g.line.size();
    for (std::size_t k = 0; k < m; ++k) {
        const Vec2 prev = g.line[(k + m - 1) % m], here = g.line[k], next = g.line[(k + 1) % m];
        const Vec2 in = here - prev, out = next - here;
        // tan(turn/2) = sin turn / (1 + cos turn), from the cross and dot
        // products alone: no libm, the same bits everywhere.
        const double lens = in.length() * out.length();
        const double t = lens > 0.0 ? std::fabs(cross(in, out)) / (lens + dot(in, out)) : 0.0;
        if (t > 1e-9) radius = std::min(radius, 0.45 * std::min(in.length(), out.length()) / t);
    }
    g.line_radius_m = std::max(0.1, std::floor(radius * 10.0) / 10.0);

    // Checkpoints at even distances, the last (the finish) at the first control point.
    for (int k = 1; k <= checkpoints; ++k) {
        const TrackSample& t = at(L * k / checkpoints);
        const double reach = std::max(0.5 * t.width_m + margin - kCheckpointInset, 0.5 * t.width_m);
        g.checkpoints.push_back({cm(t.p + leftOf(t.dir) * reach), cm(t.p - leftOf(t.dir) * reach)});
    }

    // The grid ahead of the finish, facing the way round; it must stand
    // wholly before the first checkpoint.
    if (spawns > 0) {
        const double front = gridSlot(0, spawns, 0.0).first;
        if (front + kGridBack > L / checkpoints) {
            TrackGeometry none;
            none.problem = "a grid of " + std::to_string(spawns) + " needs " + std::to_string(static_cast<int>(front + kGridBack)) +
                           " m before the first checkpoint, which is " + std::to_string(static_cast<int>(L / checkpoints)) +
                           " m past the finish: fewer checkpoints or spawns, or a longer track";
            return none;
        }
    }
    for (int k = 0; k < spawns; ++k) {
        const auto [along, across_frac] = gridSlot(k, spawns, 1.0);
        const TrackSample& t = at(along);
        const Vec2 p = t.p + leftOf(t.dir) * (across_frac * t.width_m);
        double heading = physics::radToDeg(physics::portableAtan2(t.dir.y, t.dir.x));
        heading = std::round(heading * 10.0) / 10.0 + 0.0;
        g.spawns.push_back({cm(p), heading});
    }
    return g;
}

TrackPieces trackPieces(const TrackGeometry& g, int surface) {
    TrackPieces p;
    for (const std::vector<Vec2>& piece : g.surface) {
        LevelRegion r;
        r.surface = surface;
        r.shape.kind = ShapeKind::Polygon;
        r.shape.points = piece;
        p.regions.push_back(std::move(r));
    }
    for (const std::vector<Vec2>* side : {&g.left_wall, &g.right_wall}) {
        LevelWall w;
        w.points = *side;
        w.loop = true;
        p.walls.push_back(std::move(w));
    }
    for (const auto& [a, b] : g.checkpoints) p.checkpoints.push_back({a, b});
    for (const auto& [at, heading] : g.spawns) p.spawns.push_back({at, heading});
    p.driving_line.points = g.line;
    p.driving_line.corner_radius = g.line_radius_m;
    return p;
}

}  // namespace traction
