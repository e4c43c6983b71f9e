// A level from a seed (traction/level_generate.hpp). Three steps:
//  1. a raw closed centreline with a width at each point, by style: circuit
//     and rally from polar control points (CarRacing's way: a point per
//     sector at a random angle and radius, a spline through them), city from
//     a random union of grid blocks whose outline turns at right angles,
//     corners rounded by arcs;
//  2. checks that a track can be built on it (every bend wider than the
//     road's half width and verge, no two parts of the lap closer than their
//     roads and verges), drawing again from the same stream until one passes;
//  3. the start put on its straightest stretch, the line turned into control
//     points 8 m apart, and the editor's buildTrack (traction/track_shape.hpp)
//     making surface, walls, checkpoints, grid and driving line of them; then
//     the style's surfaces painted over (rally stretches, kerbs).
// Every number comes from SplitMix64 on the seed and from +, −, ×, ÷, √ and
// the portable trigonometry, so the same options give the same bits on
// every machine (the build turns off FMA contraction).
#include "traction/level_generate.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "json/json_reader.hpp"
#include "traction/level_io.hpp"
#include "traction/physics/portable_math.hpp"
#include "traction/track_shape.hpp"

namespace traction {

namespace {

using physics::portableCos;
using physics::portableSin;

constexpr double kTwoPi = 6.283185307179586;
constexpr double kPi = 3.141592653589793;
constexpr double kControlSpacing = 8.0;  // m between the control points handed to buildTrack
constexpr double kStationStep = 2.0;     // m between stations, as buildTrack samples
constexpr double kMinBendRadius = 10.0;  // m, on the centreline, whatever the width
constexpr double kWallGap = 1.0;         // m at least between the walls of two parts of the lap
constexpr int kSpawns = 8;
constexpr int kMaxAttempts = 400;
constexpr double kKerbWidth = 0.8;       // m, painted inside the road's edge

// SplitMix64 (Steele, Lea, Flood 2014): 64-bit integers, the same everywhere.
class Stream {
public:
    explicit Stream(std::uint64_t seed) : s_(seed) {}
    std::uint64_t next() {
        std::uint64_t z = (s_ += 0x9e3779b97f4a7c15ULL);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        return z ^ (z >> 31);
    }
    /// Uniform in [lo, hi): 53 random bits.
    double uniform(double lo, double hi) {
        return lo + (hi - lo) * (static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0));
    }
    /// Uniform integer in [lo, hi].
    int integer(int lo, int hi) { return lo + static_cast<int>(next() % static_cast<std::uint64_t>(hi - lo + 1)); }
    bool chance(double p) { return uniform(0.0, 1.0) < p; }

private:
    std::uint64_t s_;
};

struct StyleParams {
    const char* road;          // the road's surface
    const char* verge;         // the level's default surface: the verge and what lies beyond the walls
    double width_lo, width_hi; // m
    double margin;             // m from the road's edge to the wall
    int kerb_colour[3];
};

StyleParams paramsOf(TrackStyle s) {
    switch (s) {
        case TrackStyle::Circuit: return {"asphalt", "grass", 11.0, 15.0, 5.0, {200, 200, 200}};
        case TrackStyle::Rally: return {"dirt", "grass", 8.0, 11.0, 2.5, {150, 150, 150}};
        case TrackStyle::City: return {"asphalt", "concrete", 10.0, 14.0, 1.5, {180, 180, 180}};
    }
    return {"asphalt", "grass", 11.0, 15.0, 5.0, {200, 200, 200}};
}

// A point of a raw centreline and the road's width there.
struct RawPoint {
    Vec2 p;
    double width_m;
};

double cm(double v) { return std::round(v * 100.0) / 100.0 + 0.0; }
double dm(double v) { return std::round(v * 10.0) / 10.0 + 0.0; }

// Polar control points round the origin, one per sector (circuit, rally):
// at a random angle within its sector and a random radius, at most
// `depth_m` (or 55 %) inside the circle the length asks for.
std::vector<RawPoint> polarLine(Stream& rng, double length_m, double sector_m, double jitter, double depth_m,
                                const StyleParams& p) {
    const int sectors = std::clamp(static_cast<int>(std::lround(length_m / sector_m)), 10, 200);
    const double radius = length_m / kTwoPi;
    const double depth = std::min(0.55 * radius, depth_m);
    std::vector<TrackControl> controls;
    for (int k = 0; k < sectors; ++k) {
        const double a = kTwoPi * (k + rng.uniform(-jitter, jitter)) / sectors;
        const double r = radius - rng.uniform(0.0, depth);
        controls.push_back({{r * portableCos(a), r * portableSin(a)}, dm(rng.uniform(p.width_lo, p.width_hi))});
    }
    std::vector<RawPoint> out;
    for (const TrackSample& t : sampleCentreline(controls, 1.0)) out.push_back({t.p, t.width_m});
    return out;
}

// A random union of grid blocks with a simple outline (city): the outline's
// corners, counter-clockwise, in block units.
std::vector<Vec2> blockOutline(Stream& rng) {
    const int cols = rng.integer(3, 5), rows = rng.integer(2, 4);
    // in[x][y] with a ring of "out" round it.
    std::vector<std::vector<bool>> in(static_cast<std::size_t>(cols + 2), std::vector<bool>(static_cast<std::size_t>(rows + 2), false));
    auto at = [&](int x, int y) { return in[static_cast<std::size_t>(x)][static_cast<std::size_t>(y)]; };
    for (int x = 1; x <= cols; ++x)
        for (int y = 1; y <= rows; ++y) in[static_cast<std::size_t>(x)][static_cast<std::size_t>(y)] = true;
    auto count = [&](bool v) {
        int n = 0;
        for (int x = 0; x < cols + 2; ++x)
            for (int y = 0; y < rows + 2; ++y) n += at(x, y) == v;
        return n;
    };
    // Cells of one kind all reachable from one of them, 4-connected.
    auto connected = [&](bool v) {
        std::vector<std::vector<bool>> seen(in.size(), std::vector<bool>(in[0].size(), false));
        std::vector<std::pair<int, int>> todo;
        for (int x = 0; x < cols + 2 && todo.empty(); ++x)
            for (int y = 0; y < rows + 2 && todo.empty(); ++y)
                if (at(x, y) == v) todo.push_back({x, y});
        int reached = 0;
        while (!todo.empty()) {
            const auto [x, y] = todo.back();
            todo.pop_back();
            if (x < 0 || y < 0 || x >= cols + 2 || y >= rows + 2 || at(x, y) != v ||
                seen[static_cast<std::size_t>(x)][static_cast<std::size_t>(y)])
                continue;
            seen[static_cast<std::size_t>(x)][static_cast<std::size_t>(y)] = true;
            ++reached;
            todo.push_back({x + 1, y});
            todo.push_back({x - 1, y});
            todo.push_back({x, y + 1});
            todo.push_back({x, y - 1});
        }
        return reached == count(v);
    };
    // No 2×2 window whose cells touch only diagonally (the outline would pinch).
    auto noPinch = [&] {
        for (int x = 0; x + 1 < cols + 2; ++x)
            for (int y = 0; y + 1 < rows + 2; ++y)
                if (at(x, y) == at(x + 1, y + 1) && at(x + 1, y) == at(x, y + 1) && at(x, y) != at(x + 1, y)) return false;
        return true;
    };
    const int cuts = rng.integer(1, std::max(1, cols * rows / 3));
    for (int tries = 0, done = 0; tries < 60 && done < cuts; ++tries) {
        const int x = rng.integer(1, cols), y = rng.integer(1, rows);
        if (!at(x, y)) continue;
        in[static_cast<std::size_t>(x)][static_cast<std::size_t>(y)] = false;
        if (count(true) >= 4 && connected(true) && connected(false) && noPinch()) ++done;
        else in[static_cast<std::size_t>(x)][static_cast<std::size_t>(y)] = true;
    }
    // The outline: each in-cell's sides that face out, directed with the
    // inside on the left, chained from corner to corner.
    std::vector<std::pair<Vec2, Vec2>> edges;
    for (int x = 1; x <= cols; ++x)
        for (int y = 1; y <= rows; ++y) {
            if (!at(x, y)) continue;
            const double X = x, Y = y;
            if (!at(x, y - 1)) edges.push_back({{X, Y}, {X + 1, Y}});
            if (!at(x + 1, y)) edges.push_back({{X + 1, Y}, {X + 1, Y + 1}});
            if (!at(x, y + 1)) edges.push_back({{X + 1, Y + 1}, {X, Y + 1}});
            if (!at(x - 1, y)) edges.push_back({{X, Y + 1}, {X, Y}});
        }
    std::vector<Vec2> loop{edges.front().first};
    Vec2 here = edges.front().second;
    for (std::size_t guard = 0; guard < edges.size() && !(here == loop.front()); ++guard) {
        loop.push_back(here);
        for (const auto& e : edges)
            if (e.first == here) {
                here = e.second;
                break;
            }
    }
    // Corners only: drop the points where the outline goes straight on.
    std::vector<Vec2> corners;
    const std::size_t n = loop.size();
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2 a = loop[(i + n - 1) % n], b = loop[i], c = loop[(i + 1) % n];
        if (cross(b - a, c - b) != 0.0) corners.push_back(b);
    }
    return corners;
}

// The block outline as a street: legs `block_m` per block, each corner an arc.
std::vector<RawPoint> cityLine(Stream& rng, double length_m, const StyleParams& p) {
    const std::vector<Vec2> corners = blockOutline(rng);
    const std::size_t n = corners.size();
    double perimeter = 0.0;
    for (std::size_t i = 0; i < n; ++i) perimeter += (corners[(i + 1) % n] - corners[i]).length();
    const double block = length_m / perimeter;
    std::vector<double> radius(n), width(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double in = (corners[i] - corners[(i + n - 1) % n]).length() * block;
        const double out = (corners[(i + 1) % n] - corners[i]).length() * block;
        radius[i] = std::min(rng.uniform(10.0, 22.0), 0.45 * std::min(in, out));
        width[i] = dm(rng.uniform(p.width_lo, p.width_hi));
    }
    std::vector<RawPoint> out;
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2 prev = corners[(i + n - 1) % n] * block, c = corners[i] * block, next = corners[(i + 1) % n] * block;
        const Vec2 din = (c - prev) * (1.0 / (c - prev).length()), dout = (next - c) * (1.0 / (next - c).length());
        const double r = radius[i];
        // The arc from r before the corner to r after it, centred off the inside.
        const Vec2 from = c - din * r;
        const double turn = cross(din, dout) > 0.0 ? 1.0 : -1.0;  // + left
        const Vec2 centre = from + Vec2{-din.y, din.x} * (turn * r);
        const int steps = std::max(4, static_cast<int>(std::ceil(0.5 * kPi * r / 1.0)));
        const double a0 = physics::portableAtan2(from.y - centre.y, from.x - centre.x);
        for (int k = 0; k < steps; ++k) {
            const double a = a0 + turn * 0.5 * kPi * k / steps;
            out.push_back({centre + Vec2{portableCos(a), portableSin(a)} * r, width[i]});
        }
        // The straight on to the next corner's arc, its width easing across.
        const Vec2 leg_from = c + dout * r, leg_to = next - dout * radius[(i + 1) % n];
        const double leg = (leg_to - leg_from).length();
        const int m = std::max(1, static_cast<int>(std::ceil(leg / 1.0)));
        for (int k = 0; k < m; ++k) {
            const double f = static_cast<double>(k) / m;
            out.push_back({leg_from + (leg_to - leg_from) * f, width[i] + (width[(i + 1) % n] - width[i]) * f});
        }
    }
    return out;
}

// Curvature of the circle through three points, 1/m (0 when collinear).
double curvature(Vec2 a, Vec2 b, Vec2 c) {
    const double ab = (b - a).length(), bc = (c - b).length(), ca = (a - c).length();
    const double den = ab * bc * ca;
    return den > 0.0 ? 2.0 * cross(b - a, c - b) / den : 0.0;
}

// Opens up every bend of the raw line (points about 1 m apart) tighter than
// its road and verge allow: the points there, and 10 either side, are moved
// to the mean of their neighbours (7 points), again until none is too tight
// (at most 200 rounds; what is left the fit check refuses).
void relaxBends(std::vector<RawPoint>& raw, double margin) {
    const std::size_t n = raw.size();
    constexpr std::size_t kReach = 6, kSpread = 10, kHalfWindow = 3;
    std::vector<bool> tight(n);
    std::vector<Vec2> was(n);
    for (int round = 0; round < 200; ++round) {
        bool any = false;
        std::fill(tight.begin(), tight.end(), false);
        for (std::size_t i = 0; i < n; ++i) {
            const double k = std::fabs(curvature(raw[(i + n - kReach) % n].p, raw[i].p, raw[(i + kReach) % n].p));
            const double need = 1.25 * std::max(kMinBendRadius, 0.5 * raw[i].width_m + margin + 0.5);
            if (k * need <= 1.0) continue;
            any = true;
            for (std::size_t d = 0; d <= 2 * kSpread; ++d) tight[(i + n - kSpread + d) % n] = true;
        }
        if (!any) return;
        for (std::size_t i = 0; i < n; ++i) was[i] = raw[i].p;
        for (std::size_t i = 0; i < n; ++i) {
            if (!tight[i]) continue;
            Vec2 sum{};
            for (std::size_t d = 0; d <= 2 * kHalfWindow; ++d) sum = sum + was[(i + n - kHalfWindow + d) % n];
            raw[i].p = sum * (1.0 / (2 * kHalfWindow + 1));
        }
    }
}

// The raw line resampled evenly `step` m apart from point `start` on.
std::vector<RawPoint> resample(const std::vector<RawPoint>& raw, std::size_t start, double step) {
    const std::size_t n = raw.size();
    std::vector<double> along(n + 1, 0.0);
    for (std::size_t k = 0; k < n; ++k)
        along[k + 1] = along[k] + (raw[(start + k + 1) % n].p - raw[(start + k) % n].p).length();
    const double length = along[n];
    const int count = std::max(8, static_cast<int>(std::lround(length / step)));
    std::vector<RawPoint> out;
    std::size_t j = 0;
    for (int i = 0; i < count; ++i) {
        const double s = length * i / count;
        while (j + 1 < n && along[j + 1] < s) ++j;
        const RawPoint& a = raw[(start + j) % n];
        const RawPoint& b = raw[(start + j + 1) % n];
        const double seg = along[j + 1] - along[j];
        const double f = seg > 0.0 ? (s - along[j]) / seg : 0.0;
        out.push_back({a.p + (b.p - a.p) * f, a.width_m + (b.width_m - a.width_m) * f});
    }
    return out;
}

double loopLength(const std::vector<RawPoint>& raw) {
    double l = 0.0;
    for (std::size_t i = 0; i < raw.size(); ++i) l += (raw[(i + 1) % raw.size()].p - raw[i].p).length();
    return l;
}

// Whether a road of its widths and `margin` verges fits on the stations:
// every bend's radius at least half the road and verge plus half a metre (the
// inside wall does not fold) and kMinBendRadius; no two parts of the lap
// nearer than their roads, verges and kWallGap, except neighbours along the
// lap (a bend of that radius brings no two points nearer than that before
// they are π/2 times as far apart along it).
bool fits(const std::vector<TrackSample>& s, double margin) {
    const std::size_t n = s.size();
    if (n < 16) return false;
    constexpr std::size_t kReach = 3;  // stations each side for the curvature (6 m)
    for (std::size_t i = 0; i < n; ++i) {
        const double k = std::fabs(curvature(s[(i + n - kReach) % n].p, s[i].p, s[(i + kReach) % n].p));
        const double need = std::max(kMinBendRadius, 0.5 * s[i].width_m + margin + 0.5);
        if (k * need > 1.0) return false;
    }
    const double length = s.back().s_m + (s.front().p - s.back().p).length();
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j) {
            const double need = 0.5 * (s[i].width_m + s[j].width_m) + 2.0 * margin + kWallGap;
            const Vec2 d = s[j].p - s[i].p;
            if (dot(d, d) >= need * need) continue;
            const double ds = s[j].s_m - s[i].s_m;
            if (std::min(ds, length - ds) >= 0.5 * kPi * need * 1.05) return false;
        }
    return true;
}

// The station where the straightest stretch begins: the one whose next
// 60 m (the grid, up to the first checkpoint) and last 12 m bend least.
std::size_t straightestStart(const std::vector<RawPoint>& line) {
    const std::size_t n = line.size();  // 1 m apart
    std::vector<double> k(n);
    for (std::size_t i = 0; i < n; ++i)
        k[i] = std::fabs(curvature(line[(i + n - 6) % n].p, line[i].p, line[(i + 6) % n].p));
    std::size_t best = 0;
    double best_k = 1e300;
    for (std::size_t i = 0; i < n; i += 2) {
        double worst = 0.0;
        for (std::size_t d = 0; d < 72; ++d) worst = std::max(worst, k[(i + n - 12 + d) % n]);
        if (worst < best_k) best_k = worst, best = i;
    }
    return best;
}

// A band across the road between offsets lo and hi (m, + left) from station
// a to station b (b − a at most half the lap), as a polygon: folds cut,
// centimetres, points 5 cm apart.
std::vector<Vec2> band(const std::vector<TrackSample>& s, std::size_t a, std::size_t b, double lo_frac, double lo_m,
                       double hi_frac, double hi_m) {
    const std::size_t n = s.size();
    std::vector<Vec2> poly;
    auto edge = [&](std::size_t i, double frac, double m) {
        const TrackSample& t = s[i % n];
        return t.p + Vec2{-t.dir.y, t.dir.x} * (frac * t.width_m + m);
    };
    for (std::size_t i = a; i <= b; ++i) poly.push_back(edge(i, hi_frac, hi_m));
    for (std::size_t i = b + 1; i-- > a;) poly.push_back(edge(i, lo_frac, lo_m));
    std::vector<Vec2> clean;
    for (Vec2 p : removeFolds(std::move(poly))) {
        p = {cm(p.x), cm(p.y)};
        if (clean.empty() || (p - clean.back()).length() >= 0.05) clean.push_back(p);
    }
    while (clean.size() > 1 && (clean.back() - clean.front()).length() < 0.05) clean.pop_back();
    return clean;
}

int surfaceIndex(const LevelDef& level, const char* name) {
    const int i = level.findSurface(name);
    if (i < 0) throw std::logic_error(std::string("generateLevel: no surface ") + name);
    return i;
}

void paint(LevelDef& level, std::vector<Vec2> poly, int surface, const std::string& name) {
    if (poly.size() < 3) return;
    LevelRegion r;
    r.name = name;
    r.surface = surface;
    r.shape.kind = ShapeKind::Polygon;
    r.shape.points = std::move(poly);
    level.regions.push_back(std::move(r));
}

// Rally: stretches of gravel, mud and ice across the road, clear of the grid.
void paintStretches(LevelDef& level, Stream& rng, const std::vector<TrackSample>& s) {
    const std::size_t n = s.size();
    const char* kinds[] = {"gravel", "mud", "ice"};
    const int count = rng.integer(3, 5);
    // Stations 40 (80 m: the grid and its run to the first checkpoint) to n − 8 are free.
    std::size_t from = 40;
    for (int k = 0; k < count; ++k) {
        const std::size_t room = (n - 8 > from) ? n - 8 - from : 0;
        const std::size_t len = static_cast<std::size_t>(rng.integer(12, 35));  // 24..70 m
        if (room < len + 10) break;
        const std::size_t start = from + static_cast<std::size_t>(rng.integer(5, static_cast<int>(std::min<std::size_t>(room - len, n / 3))));
        const char* kind = k < 3 ? kinds[k] : kinds[rng.integer(0, 2)];
        paint(level, band(s, start, start + len, -0.5, -0.3, 0.5, 0.3), surfaceIndex(level, kind), std::string(kind) + " stretch");
        from = start + len + 5;
    }
}

// Kerbs inside both edges of the road: all round (city), or on the bends
// (circuit: where the radius is under 80 m). Each band spans at most a
// quarter of the lap, so its polygon stays simple.
void paintKerbs(LevelDef& level, const std::vector<TrackSample>& s, bool bends_only) {
    const std::size_t n = s.size();
    std::vector<bool> on(n, true);
    if (bends_only)
        for (std::size_t i = 0; i < n; ++i)
            on[i] = std::fabs(curvature(s[(i + n - 3) % n].p, s[i].p, s[(i + 3) % n].p)) > 1.0 / 80.0;
    // Runs of stations, from one that is off (so none wraps) or from 0.
    std::size_t first = 0;
    while (first < n && on[first]) ++first;
    if (first == n) first = 0;
    std::vector<std::pair<std::size_t, std::size_t>> runs;  // [a, b], unwrapped
    for (std::size_t k = 0; k < n;) {
        if (!on[(first + k) % n]) {
            ++k;
            continue;
        }
        std::size_t len = 0;
        while (k + len < n && on[(first + k + len) % n] && len < n / 4) ++len;
        if (len >= 3) runs.push_back({first + k, first + k + std::min(len, n - 1 - k)});
        k += len;
    }
    const int kerb = surfaceIndex(level, "kerb");
    for (const auto& [a, b] : runs) {
        paint(level, band(s, a, b, 0.5, -kKerbWidth, 0.5, 0.0), kerb, "kerb");
        paint(level, band(s, a, b, -0.5, 0.0, -0.5, kKerbWidth), kerb, "kerb");
    }
}

void addNote(LevelDef& level, const GenerateOptions& o, double length_m) {
    // Compact, keys sorted: as the loader keeps a note, so the file loads back equal.
    level.notes.push_back({"_generated", "{\"generator\":1,\"length_m\":" + jsonio::formatNumber(length_m) +
                                             ",\"seed\":" + std::to_string(o.seed) + ",\"style\":\"" +
                                             trackStyleName(o.style) + "\"}"});
}

}  // namespace

const char* trackStyleName(TrackStyle style) {
    switch (style) {
        case TrackStyle::Circuit: return "circuit";
        case TrackStyle::Rally: return "rally";
        case TrackStyle::City: return "city";
    }
    return "?";
}

std::optional<TrackStyle> trackStyleFromName(const std::string& name) {
    for (TrackStyle s : {TrackStyle::Circuit, TrackStyle::Rally, TrackStyle::City})
        if (name == trackStyleName(s)) return s;
    return std::nullopt;
}

double defaultGeneratedLength(TrackStyle style) {
    switch (style) {
        case TrackStyle::Circuit: return 1000.0;
        case TrackStyle::Rally: return 1200.0;
        case TrackStyle::City: return 900.0;
    }
    return 1000.0;
}

LevelDef generateLevel(const GenerateOptions& options) {
    const double length = options.length_m == 0.0 ? defaultGeneratedLength(options.style) : options.length_m;
    if (!(length >= kMinGeneratedLength && length <= kMaxGeneratedLength))
        throw std::invalid_argument("generateLevel: length " + std::to_string(length) + " m is outside [" +
                                    std::to_string(static_cast<int>(kMinGeneratedLength)) + ", " +
                                    std::to_string(static_cast<int>(kMaxGeneratedLength)) + "] m");
    const StyleParams p = paramsOf(options.style);
    // One stream per style, so a seed's circuit and rally are unrelated.
    Stream rng(options.seed ^ (0x5bd1e9955bd1e995ULL * (static_cast<std::uint64_t>(options.style) + 1)));
    const int checkpoints = std::clamp(static_cast<int>(std::lround(length / 100.0)), 8, 40);

    for (int attempt = 0; attempt < kMaxAttempts; ++attempt) {
        std::vector<RawPoint> raw;
        switch (options.style) {
            case TrackStyle::Circuit: raw = polarLine(rng, length, 80.0, 0.35, 90.0, p); break;
            case TrackStyle::Rally: raw = polarLine(rng, length, 55.0, 0.4, 110.0, p); break;
            case TrackStyle::City: raw = cityLine(rng, length, p); break;
        }
        if (raw.size() < 16) continue;
        // To the length asked (the polar lines are drawn at an arbitrary scale), 1 m apart.
        const double scale = length / loopLength(raw);
        for (RawPoint& r : raw) r.p = r.p * scale;
        raw = resample(raw, 0, 1.0);
        relaxBends(raw, p.margin);
        const double rescale = length / loopLength(raw);  // relaxing shortened it a little
        for (RawPoint& r : raw) r.p = r.p * rescale;
        raw = resample(raw, 0, 1.0);
        if (rng.chance(0.5)) std::reverse(raw.begin(), raw.end());  // clockwise half the time

        // The control points from the straightest stretch on.
        const std::vector<RawPoint> pts = resample(raw, straightestStart(raw), kControlSpacing);
        TrackSpec spec;
        for (const RawPoint& r : pts) spec.controls.push_back({{cm(r.p.x), cm(r.p.y)}, dm(r.width_m)});
        spec.margin_m = p.margin;
        spec.checkpoints = checkpoints;
        spec.spawns = kSpawns;
        const std::vector<TrackSample> stations = sampleCentreline(spec.controls, kStationStep);
        if (!fits(stations, p.margin)) continue;
        const TrackGeometry g = buildTrack(spec);
        if (!g.problem.empty()) continue;

        LevelDef level;
        level.name = std::string(trackStyleName(options.style)) + " " + std::to_string(options.seed);
        level.surfaces = builtinSurfaces();
        SurfaceDef kerb = builtinSurface("concrete");
        kerb.name = "kerb";
        kerb.color = Rgb{static_cast<std::uint8_t>(p.kerb_colour[0]), static_cast<std::uint8_t>(p.kerb_colour[1]),
                         static_cast<std::uint8_t>(p.kerb_colour[2])};
        level.surfaces.push_back(kerb);
        level.default_surface = surfaceIndex(level, p.verge);
        TrackPieces pieces = trackPieces(g, surfaceIndex(level, p.road));
        for (LevelRegion& r : pieces.regions) r.name = "road";
        level.regions = std::move(pieces.regions);
        level.walls = std::move(pieces.walls);
        level.checkpoints = std::move(pieces.checkpoints);
        level.spawns = std::move(pieces.spawns);
        level.driving_line = std::move(pieces.driving_line);
        if (options.style == TrackStyle::Rally) paintStretches(level, rng, stations);
        if (options.style == TrackStyle::City) paintKerbs(level, stations, false);
        if (options.style == TrackStyle::Circuit) paintKerbs(level, stations, true);
        addNote(level, options, length);
        if (!levelProblems(level, "generated").empty()) continue;
        return level;
    }
    throw std::logic_error("generateLevel: no track fitted in " + std::to_string(kMaxAttempts) + " attempts for seed " +
                           std::to_string(options.seed));
}

}  // namespace traction
