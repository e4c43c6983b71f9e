#include "traction/racing_line.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <queue>
#include <string>
#include <utility>

#include "traction/level_checkpoints.hpp"
#include "traction/level_geometry.hpp"
#include "traction/level_ground.hpp"

namespace traction {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// A narrow passage (RacingLineConfig::margin_m cannot be kept): the room its
// middle leaves either side of the car, m (a passage of 1.3 car widths of a
// 2.1 m car leaves 0.3 m), and how much a metre through it costs the way.
constexpr double kNarrowSide = 0.05;
constexpr double kNarrowCost = 20.0;

// "checkpoint 5 (/checkpoints/4)": the 1-based name beside the JSON path,
// as every message a designer reads numbers things (issue 23).
std::string checkpointName(std::size_t k) {
    return "checkpoint " + std::to_string(k + 1) + " (/checkpoints/" + std::to_string(k) + ")";
}

Vec2 unit(Vec2 v) {
    const double l = v.length();
    return l > 1e-12 ? v * (1.0 / l) : Vec2{1.0, 0.0};
}

// The level on a square grid: each cell's clearance from walls and obstacles
// (m, from an exact Euclidean distance transform of the cells they touch),
// its surface's speed score, and the checkpoint whose gate runs through it.
struct Grid {
    Vec2 origin;
    double cell = 0.5;
    int w = 0, h = 0;
    std::vector<float> clearance;
    std::vector<float> score;
    std::vector<int> gate;

    int index(int x, int y) const { return y * w + x; }
    Vec2 centre(int i) const { return {origin.x + (i % w + 0.5) * cell, origin.y + (i / w + 0.5) * cell}; }
    bool locate(Vec2 p, int& x, int& y) const {
        x = static_cast<int>(std::floor((p.x - origin.x) / cell));
        y = static_cast<int>(std::floor((p.y - origin.y) / cell));
        return x >= 0 && y >= 0 && x < w && y < h;
    }
    double clearanceAt(Vec2 p) const {
        int x, y;
        return locate(p, x, y) ? clearance[static_cast<std::size_t>(index(x, y))] : 0.0;
    }
};

// Felzenszwalb & Huttenlocher's 1D squared distance transform of f (0 at the
// seeds, a large value elsewhere) into d; v and z are scratch of n and n + 1.
void distance1d(const std::vector<double>& f, std::vector<double>& d, std::vector<int>& v, std::vector<double>& z,
                int n, std::vector<int>* arg = nullptr) {
    int k = 0;
    v[0] = 0;
    z[0] = -kInf;
    z[1] = kInf;
    for (int q = 1; q < n; ++q) {
        double s;
        while (true) {
            const int p = v[static_cast<std::size_t>(k)];
            s = ((f[static_cast<std::size_t>(q)] + q * q) - (f[static_cast<std::size_t>(p)] + p * p)) /
                (2.0 * q - 2.0 * p);
            if (s <= z[static_cast<std::size_t>(k)] && k > 0) --k;
            else break;
        }
        if (s <= z[static_cast<std::size_t>(k)]) {  // k == 0: q replaces the first parabola
            v[0] = q;
            z[0] = -kInf;
            z[1] = kInf;
            continue;
        }
        ++k;
        v[static_cast<std::size_t>(k)] = q;
        z[static_cast<std::size_t>(k)] = s;
        z[static_cast<std::size_t>(k) + 1] = kInf;
    }
    k = 0;
    for (int q = 0; q < n; ++q) {
        while (z[static_cast<std::size_t>(k) + 1] < q) ++k;
        const int p = v[static_cast<std::size_t>(k)];
        d[static_cast<std::size_t>(q)] = (q - p) * (q - p) + f[static_cast<std::size_t>(p)];
        if (arg) (*arg)[static_cast<std::size_t>(q)] = p;
    }
}

void markSegment(Grid& g, std::vector<char>& seed, Vec2 a, Vec2 b) {
    const double len = (b - a).length();
    const int steps = std::max(1, static_cast<int>(std::ceil(len / (g.cell * 0.25))));
    for (int k = 0; k <= steps; ++k) {
        const Vec2 p = a + (b - a) * (static_cast<double>(k) / steps);
        int x, y;
        if (g.locate(p, x, y)) seed[static_cast<std::size_t>(g.index(x, y))] = 1;
    }
}

Grid buildGrid(const LevelDef& level, const LevelGround& ground, const RacingLineConfig& cfg) {
    Aabb box;
    for (const LevelWall& w : level.walls)
        for (Vec2 p : w.points) box.add(p);
    for (const LevelCheckpoint& c : level.checkpoints) {
        box.add(c.a);
        box.add(c.b);
    }
    for (const LevelSpawn& s : level.spawns) box.add(s.position);
    for (const LevelObstacle& o : level.obstacles) box.add(shapeBounds(o.shape));
    const double pad = level.walls.empty() ? cfg.max_half_width_m : 10.0;
    Grid g;
    g.cell = cfg.cell_m;
    g.origin = {box.min.x - pad, box.min.y - pad};
    g.w = static_cast<int>(std::ceil((box.max.x - box.min.x + 2.0 * pad) / g.cell));
    g.h = static_cast<int>(std::ceil((box.max.y - box.min.y + 2.0 * pad) / g.cell));
    if (g.w <= 0 || g.h <= 0 || static_cast<double>(g.w) * g.h > 2.5e7)
        throw RacingLineError("the level is too large for a racing line grid of " + std::to_string(g.cell) + " m");
    const std::size_t n = static_cast<std::size_t>(g.w) * static_cast<std::size_t>(g.h);

    // Seeds: every cell a wall runs through or an obstacle covers.
    std::vector<char> seed(n, 0);
    for (const LevelWall& w : level.walls) {
        for (std::size_t i = 0; i + 1 < w.points.size(); ++i) markSegment(g, seed, w.points[i], w.points[i + 1]);
        if (w.loop && w.points.size() > 2) markSegment(g, seed, w.points.back(), w.points.front());
    }
    for (const LevelObstacle& o : level.obstacles) {
        const Aabb b = shapeBounds(o.shape);
        int x0, y0, x1, y1;
        g.locate(b.min, x0, y0);
        g.locate(b.max, x1, y1);
        for (int y = std::max(0, y0); y <= std::min(g.h - 1, y1); ++y)
            for (int x = std::max(0, x0); x <= std::min(g.w - 1, x1); ++x) {
                const int i = g.index(x, y);
                if (distanceToShape(o.shape, g.centre(i)) <= g.cell * 0.71) seed[static_cast<std::size_t>(i)] = 1;
            }
    }
    // Exact squared distances in cells, columns then rows.
    const double big = 1e12;
    std::vector<double> dist(n);
    for (std::size_t i = 0; i < n; ++i) dist[i] = seed[i] ? 0.0 : big;
    const int m = std::max(g.w, g.h);
    std::vector<double> f(static_cast<std::size_t>(m)), d(static_cast<std::size_t>(m)),
        z(static_cast<std::size_t>(m) + 1);
    std::vector<int> v(static_cast<std::size_t>(m));
    for (int x = 0; x < g.w; ++x) {
        for (int y = 0; y < g.h; ++y) f[static_cast<std::size_t>(y)] = dist[static_cast<std::size_t>(g.index(x, y))];
        distance1d(f, d, v, z, g.h);
        for (int y = 0; y < g.h; ++y) dist[static_cast<std::size_t>(g.index(x, y))] = d[static_cast<std::size_t>(y)];
    }
    for (int y = 0; y < g.h; ++y) {
        for (int x = 0; x < g.w; ++x) f[static_cast<std::size_t>(x)] = dist[static_cast<std::size_t>(g.index(x, y))];
        distance1d(f, d, v, z, g.w);
        for (int x = 0; x < g.w; ++x) dist[static_cast<std::size_t>(g.index(x, y))] = d[static_cast<std::size_t>(x)];
    }
    g.clearance.resize(n);
    g.score.resize(n);
    // A seed cell's geometry may lie anywhere in it: half a diagonal less.
    const double slack = g.cell * 0.71;
    const bool any_seed = std::find(seed.begin(), seed.end(), 1) != seed.end();
    for (std::size_t i = 0; i < n; ++i) {
        g.clearance[i] = any_seed ? static_cast<float>(std::max(0.0, std::sqrt(dist[i]) * g.cell - slack)) : 1e6f;
        const SurfaceDef& s = *ground.sample(g.centre(static_cast<int>(i))).surface;
        g.score[i] = static_cast<float>(surfaceSpeedScore(s.adhesion, s.rolling_resistance, s.sink_drag_per_mps));
    }
    // The gates, as runs of cells (sampled at a quarter cell: no diagonal gap).
    g.gate.assign(n, -1);
    for (std::size_t k = 0; k < level.checkpoints.size(); ++k) {
        const LevelCheckpoint& c = level.checkpoints[k];
        const int steps = std::max(1, static_cast<int>(std::ceil((c.b - c.a).length() / (g.cell * 0.25))));
        for (int j = 0; j <= steps; ++j) {
            int x, y;
            if (!g.locate(c.a + (c.b - c.a) * (static_cast<double>(j) / steps), x, y)) continue;
            int& cell = g.gate[static_cast<std::size_t>(g.index(x, y))];
            if (cell < 0) cell = static_cast<int>(k);
        }
    }
    return g;
}

FreeSpace freeSpaceOf(const Grid& g) {
    FreeSpace f;
    f.origin = g.origin;
    f.cell_m = g.cell;
    f.w = g.w;
    f.h = g.h;
    f.clearance_m = g.clearance;
    return f;
}

// For every cell, the station of the polyline `c` (closed) nearest to it in
// a straight line: an exact distance transform that carries its seeds' labels.
std::vector<int> nearestStation(const Grid& g, const std::vector<Vec2>& c) {
    const std::size_t n = static_cast<std::size_t>(g.w) * static_cast<std::size_t>(g.h);
    const double big = 1e12;
    std::vector<double> dist(n, big);
    std::vector<int> label(n, -1);
    const std::size_t m = c.size();
    for (std::size_t i = 0; i < m; ++i) {
        const Vec2 a = c[i], b = c[(i + 1) % m];
        const int steps = std::max(1, static_cast<int>(std::ceil((b - a).length() / (g.cell * 0.5))));
        for (int k = 0; k < steps; ++k) {
            const double t = static_cast<double>(k) / steps;
            int x, y;
            if (!g.locate(a + (b - a) * t, x, y)) continue;
            const std::size_t j = static_cast<std::size_t>(g.index(x, y));
            dist[j] = 0.0;
            label[j] = static_cast<int>(t < 0.5 ? i : (i + 1) % m);
        }
    }
    const int mx = std::max(g.w, g.h);
    std::vector<double> f(static_cast<std::size_t>(mx)), d(static_cast<std::size_t>(mx)),
        z(static_cast<std::size_t>(mx) + 1);
    std::vector<int> v(static_cast<std::size_t>(mx)), arg(static_cast<std::size_t>(mx)),
        lab(static_cast<std::size_t>(mx));
    for (int x = 0; x < g.w; ++x) {
        for (int y = 0; y < g.h; ++y) {
            f[static_cast<std::size_t>(y)] = dist[static_cast<std::size_t>(g.index(x, y))];
            lab[static_cast<std::size_t>(y)] = label[static_cast<std::size_t>(g.index(x, y))];
        }
        distance1d(f, d, v, z, g.h, &arg);
        for (int y = 0; y < g.h; ++y) {
            dist[static_cast<std::size_t>(g.index(x, y))] = d[static_cast<std::size_t>(y)];
            label[static_cast<std::size_t>(g.index(x, y))] = lab[static_cast<std::size_t>(arg[static_cast<std::size_t>(y)])];
        }
    }
    for (int y = 0; y < g.h; ++y) {
        for (int x = 0; x < g.w; ++x) {
            f[static_cast<std::size_t>(x)] = dist[static_cast<std::size_t>(g.index(x, y))];
            lab[static_cast<std::size_t>(x)] = label[static_cast<std::size_t>(g.index(x, y))];
        }
        distance1d(f, d, v, z, g.w, &arg);
        for (int x = 0; x < g.w; ++x)
            label[static_cast<std::size_t>(g.index(x, y))] = lab[static_cast<std::size_t>(arg[static_cast<std::size_t>(x)])];
    }
    return label;
}

// The cheapest way from cell `from` to cell `to` over cells that are free and
// belong to no gate but `gate_a`'s and `gate_b`'s (A*, 8-connected, no
// corner cutting). Cost per metre rises on slow surfaces and near walls, so
// the path keeps to the middle of the fastest ground: the corridor's centre.
// Scratch the searches share: costs and parents, reset only where a search wrote.
struct SearchScratch {
    std::vector<float> best;
    std::vector<int> parent;
    std::vector<int> touched;
};

std::vector<int> findPath(const Grid& g, const std::vector<char>& free_cell, const std::vector<float>& cost, int from,
                          int to, int gate_a, int gate_b, SearchScratch& scratch) {
    const std::size_t n = g.clearance.size();
    if (scratch.best.size() != n) {
        scratch.best.assign(n, std::numeric_limits<float>::infinity());
        scratch.parent.assign(n, -1);
    }
    for (int i : scratch.touched) {
        scratch.best[static_cast<std::size_t>(i)] = std::numeric_limits<float>::infinity();
        scratch.parent[static_cast<std::size_t>(i)] = -1;
    }
    scratch.touched.clear();
    std::vector<float>& best = scratch.best;
    std::vector<int>& parent = scratch.parent;
    auto passable = [&](int i) {
        if (!free_cell[static_cast<std::size_t>(i)]) return false;
        const int gi = g.gate[static_cast<std::size_t>(i)];
        return gi < 0 || gi == gate_a || gi == gate_b;
    };
    using Item = std::pair<float, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
    const Vec2 goal = g.centre(to);
    // Weighted A* (1.2 × the straight-line distance): a little off the
    // cheapest path at worst, which for a corridor's centre does not matter,
    // and several times fewer cells opened.
    auto heuristic = [&](int i) { return 1.2f * static_cast<float>((g.centre(i) - goal).length()); };
    best[static_cast<std::size_t>(from)] = 0.0f;
    scratch.touched.push_back(from);
    open.push({heuristic(from), from});
    const int dx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
    const int dy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
    while (!open.empty()) {
        const auto [f, i] = open.top();
        open.pop();
        if (i == to) break;
        const float gi = best[static_cast<std::size_t>(i)];
        if (f - heuristic(i) > gi + 1e-3f * (1.0f + gi)) continue;  // a stale entry
        const int x = i % g.w, y = i / g.w;
        for (int k = 0; k < 8; ++k) {
            const int nx = x + dx[k], ny = y + dy[k];
            if (nx < 0 || ny < 0 || nx >= g.w || ny >= g.h) continue;
            const int j = g.index(nx, ny);
            if (!passable(j)) continue;
            if (k >= 4 && (!passable(g.index(nx, y)) || !passable(g.index(x, ny)))) continue;
            const float step = static_cast<float>((k >= 4 ? 1.41421356 : 1.0) * g.cell) * 0.5f *
                               (cost[static_cast<std::size_t>(i)] + cost[static_cast<std::size_t>(j)]);
            const float nb = gi + step;
            if (nb < best[static_cast<std::size_t>(j)]) {
                if (std::isinf(best[static_cast<std::size_t>(j)])) scratch.touched.push_back(j);
                best[static_cast<std::size_t>(j)] = nb;
                parent[static_cast<std::size_t>(j)] = i;
                open.push({nb + heuristic(j), j});
            }
        }
    }
    if (parent[static_cast<std::size_t>(to)] < 0 && to != from) return {};
    std::vector<int> path;
    for (int i = to; i >= 0; i = parent[static_cast<std::size_t>(i)]) {
        path.push_back(i);
        if (i == from) break;
    }
    std::reverse(path.begin(), path.end());
    return path;
}

// Points about `step` apart along a closed polyline; `marks` (indices into
// `poly`) come back as the index of the resampled point at each.
std::vector<Vec2> resampleClosed(const std::vector<Vec2>& poly, double step, std::vector<int>& marks) {
    const std::size_t n = poly.size();
    std::vector<double> s(n + 1, 0.0);
    for (std::size_t i = 0; i < n; ++i) s[i + 1] = s[i] + (poly[(i + 1) % n] - poly[i]).length();
    const double total = s[n];
    const int count = std::max(8, static_cast<int>(std::round(total / step)));
    const double ds = total / count;
    std::vector<Vec2> out;
    out.reserve(static_cast<std::size_t>(count));
    std::size_t seg = 0;
    for (int k = 0; k < count; ++k) {
        const double at = k * ds;
        while (seg + 1 < n && s[seg + 1] < at) ++seg;
        const double len = s[seg + 1] - s[seg];
        const double t = len > 0 ? (at - s[seg]) / len : 0.0;
        out.push_back(poly[seg] + (poly[(seg + 1) % n] - poly[seg]) * t);
    }
    for (int& m : marks) m = static_cast<int>(std::lround(s[static_cast<std::size_t>(m)] / ds)) % count;
    return out;
}

// One Gauss-Seidel solve of the minimum-curvature problem at one resolution.
// The points x = c + α·n are kept as they change (no modulo, no recomputing
// a neighbour), so a sweep is a few multiplies a station.
int solveLevel(const std::vector<Vec2>& c, const std::vector<Vec2>& nrm, const std::vector<double>& lo,
               const std::vector<double>& hi, std::vector<double>& alpha, int max_sweeps, double lambda) {
    const std::size_t n = c.size();
    const double omega = 1.85;  // over-relaxation: long waves converge in far fewer sweeps
    const double w1 = 4.0 + lambda, inv = 1.0 / (6.0 + 2.0 * lambda);
    std::vector<Vec2> x(n);
    for (std::size_t i = 0; i < n; ++i) x[i] = c[i] + nrm[i] * alpha[i];
    int sweep = 0;
    for (; sweep < max_sweeps; ++sweep) {
        double moved = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            const std::size_t im1 = i == 0 ? n - 1 : i - 1, im2 = im1 == 0 ? n - 1 : im1 - 1;
            const std::size_t ip1 = i + 1 == n ? 0 : i + 1, ip2 = ip1 + 1 == n ? 0 : ip1 + 1;
            const Vec2 target = ((x[im1] + x[ip1]) * w1 - (x[im2] + x[ip2])) * inv;
            const double a_star = dot(target - c[i], nrm[i]);
            const double a_new = std::clamp(alpha[i] + omega * (a_star - alpha[i]), lo[i], hi[i]);
            moved = std::max(moved, std::fabs(a_new - alpha[i]));
            alpha[i] = a_new;
            x[i] = c[i] + nrm[i] * a_new;
        }
        if (moved < 5e-4) break;  // half a millimetre: far below what a car can follow
    }
    return sweep + 1;
}

}  // namespace

std::vector<double> smoothedCurvature(const std::vector<Vec2>& centre, const std::vector<Vec2>& normals,
                                      const std::vector<double>& alpha) {
    // Curvature over ±2 stations, then averaged with its neighbours: the
    // stations' small zigzags are not corners.
    const std::size_t m = centre.size();
    std::vector<Vec2> p(m);
    for (std::size_t i = 0; i < m; ++i) p[i] = centre[i] + normals[i] * alpha[i];
    std::vector<double> k(m), out(m);
    for (std::size_t i = 0; i < m; ++i) k[i] = curvatureThrough(p[(i + m - 2) % m], p[i], p[(i + 2) % m]);
    for (std::size_t i = 0; i < m; ++i) out[i] = (k[(i + m - 1) % m] + 2.0 * k[i] + k[(i + 1) % m]) * 0.25;
    return out;
}

double curvatureThrough(Vec2 a, Vec2 b, Vec2 c) {
    const double ab = (b - a).length(), bc = (c - b).length(), ca = (a - c).length();
    const double denom = ab * bc * ca;
    if (denom < 1e-12) return 0.0;
    return 2.0 * cross(b - a, c - a) / denom;
}

double surfaceSpeedScore(double adhesion, double rolling_resistance, double sink_drag_per_mps) {
    return adhesion - 2.0 * rolling_resistance - 20.0 * sink_drag_per_mps;
}

std::vector<double> minimumCurvatureOffsets(const std::vector<Vec2>& centre, const std::vector<Vec2>& normals,
                                            const std::vector<double>& lo, const std::vector<double>& hi,
                                            int max_sweeps, int* sweeps, double length_weight,
                                            const std::vector<double>* initial) {
    const std::size_t n = centre.size();
    std::vector<double> alpha(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) alpha[i] = std::clamp(0.0, lo[i], hi[i]);
    int total = 0;
    if (initial && initial->size() == n) {  // warm: the fine stations alone, from there
        for (std::size_t i = 0; i < n; ++i) alpha[i] = std::clamp((*initial)[i], lo[i], hi[i]);
        total = solveLevel(centre, normals, lo, hi, alpha, max_sweeps, length_weight);
        if (sweeps) *sweeps = total;
        return alpha;
    }
    if (n < 5) {
        if (sweeps) *sweeps = 0;
        return alpha;
    }
    // Coarse to fine: every 8th, 4th, 2nd station, then all of them, each
    // level started from the one before (linear between its stations).
    for (std::size_t stride : {8u, 4u, 2u, 1u}) {
        if (n / stride < 8) continue;
        std::vector<std::size_t> idx;
        for (std::size_t i = 0; i < n; i += stride) idx.push_back(i);
        std::vector<Vec2> c, nr;
        std::vector<double> l, h, a;
        for (std::size_t i : idx) {
            c.push_back(centre[i]);
            nr.push_back(normals[i]);
            l.push_back(lo[i]);
            h.push_back(hi[i]);
            a.push_back(alpha[i]);
        }
        // A coarse level's stations are `stride` apart: its second differences
        // grow as stride², its first as stride, so λ scales by stride².
        total += solveLevel(c, nr, l, h, a, stride == 1 ? max_sweeps : max_sweeps / 4,
                            length_weight * static_cast<double>(stride * stride));
        for (std::size_t k = 0; k < idx.size(); ++k) {
            const std::size_t i0 = idx[k], i1 = k + 1 < idx.size() ? idx[k + 1] : n;
            const double a0 = a[k], a1 = a[(k + 1) % idx.size()];
            for (std::size_t i = i0; i < i1; ++i) {
                const double t = static_cast<double>(i - i0) / static_cast<double>(i1 - i0);
                alpha[i] = std::clamp(a0 + (a1 - a0) * t, lo[i], hi[i]);
            }
        }
    }
    if (sweeps) *sweeps = total;
    return alpha;
}

RacingLine computeRacingLine(const LevelDef& level, double car_width_m, const RacingLineConfig& cfg,
                             const RacingLineScorer& scorer) {
    const std::size_t gates = level.checkpoints.size();
    if (gates < 2) throw RacingLineError("a racing line needs at least 2 checkpoints, the level has " +
                                         std::to_string(gates));
    const LevelGround ground(level);
    const Grid g = buildGrid(level, ground, cfg);
    const double half = 0.5 * car_width_m;
    const double keep = half + cfg.margin_m;  // clearance the car's centre needs, m
    const std::size_t n = g.clearance.size();
    std::vector<char> free_cell(n);
    float best_score = -1e9f;
    for (std::size_t i = 0; i < n; ++i) {
        free_cell[i] = g.clearance[i] >= keep;
        if (free_cell[i]) best_score = std::max(best_score, g.score[i]);
    }
    std::vector<float> cost(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double slow = std::max(0.0, static_cast<double>(best_score - g.score[i]));
        const double excess = std::max(0.0, static_cast<double>(g.clearance[i]) - keep);
        cost[i] = static_cast<float>((1.0 + 4.0 * slow) * (1.0 + 3.0 / (1.0 + excess)));
    }

    // Each gate's crossing cell: its free point of most clearance.
    std::vector<int> gate_cell(gates, -1);
    for (std::size_t k = 0; k < gates; ++k) {
        const LevelCheckpoint& c = level.checkpoints[k];
        const double len = (c.b - c.a).length();
        const int steps = std::max(1, static_cast<int>(std::ceil(len / (g.cell * 0.5))));
        double best = -1.0;
        for (int s = 0; s <= steps; ++s) {
            const Vec2 p = c.a + (c.b - c.a) * (static_cast<double>(s) / steps);
            int x, y;
            if (!g.locate(p, x, y)) continue;
            const int i = g.index(x, y);
            if (!free_cell[static_cast<std::size_t>(i)] || g.gate[static_cast<std::size_t>(i)] != static_cast<int>(k))
                continue;
            const double clear = g.clearance[static_cast<std::size_t>(i)];
            if (clear > best + 1e-6) {
                best = clear;
                gate_cell[k] = i;
            }
        }
        if (gate_cell[k] < 0)
            throw RacingLineError(checkpointName(k) + " has no point " + std::to_string(keep) +
                                  " m clear of walls and obstacles for a car " + std::to_string(car_width_m) +
                                  " m wide");
    }
    // A passage narrower than the margin asks for (at least 1.3 car widths:
    // its middle keeps the car kNarrowSide from either side) is raceable
    // single file: where no way is found at the margin, cells whose exact
    // distance to the walls and obstacles leaves that much may be used, at
    // a high cost (the way keeps to the margin wherever it can). Made only
    // when a way needs them (the exact distance is a brute-force look).
    std::vector<char> narrow_cell;
    std::vector<float> narrow_cost;
    auto makeNarrow = [&] {
        if (!narrow_cell.empty()) return;
        narrow_cell = free_cell;
        narrow_cost = cost;
        const double need = half + kNarrowSide;
        for (std::size_t i = 0; i < n; ++i) {
            // (The grid's clearance is short of the exact by less than a
            // cell's diagonal and a half: the exact one is looked at only there.)
            if (free_cell[i] || g.clearance[i] + 1.5 * 1.42 * g.cell < need) continue;
            const Vec2 p = g.centre(static_cast<int>(i));
            double exact = kInf;
            for (const LevelWall& w : level.walls) {
                for (std::size_t j = 0; j + 1 < w.points.size(); ++j)
                    exact = std::min(exact, distanceToSegment(p, w.points[j], w.points[j + 1]));
                if (w.loop && w.points.size() > 2) exact = std::min(exact, distanceToSegment(p, w.points.back(), w.points.front()));
            }
            for (const LevelObstacle& o : level.obstacles) exact = std::min(exact, distanceToShape(o.shape, p));
            if (exact >= need) {
                narrow_cell[i] = 1;
                narrow_cost[i] = static_cast<float>(cost[i] * kNarrowCost);
            }
        }
    };
    // The corridor's centre: gate to gate, closed.
    std::vector<Vec2> raw;
    std::vector<int> marks(gates);
    SearchScratch scratch;
    for (std::size_t k = 0; k < gates; ++k) {
        const std::size_t next = (k + 1) % gates;
        std::vector<int> path = findPath(g, free_cell, cost, gate_cell[k], gate_cell[next],
                                         static_cast<int>(k), static_cast<int>(next), scratch);
        if (path.empty()) {
            makeNarrow();
            path = findPath(g, narrow_cell, narrow_cost, gate_cell[k], gate_cell[next], static_cast<int>(k),
                            static_cast<int>(next), scratch);
        }
        if (path.empty())
            throw RacingLineError("no way for a car " + std::to_string(car_width_m) + " m wide from " +
                                  checkpointName(k) + " to " + checkpointName(next));
        marks[k] = static_cast<int>(raw.size());
        for (std::size_t i = 0; i + 1 < path.size(); ++i) raw.push_back(g.centre(path[i]));
    }
    std::vector<Vec2> c = resampleClosed(raw, cfg.station_m, marks);
    const std::size_t m = c.size();
    // Smooth the staircase of cells (a point only moves where it stays clear).
    for (int pass = 0; pass < 40; ++pass) {
        std::vector<Vec2> next = c;
        for (std::size_t i = 0; i < m; ++i) {
            const Vec2 p = (c[(i + m - 1) % m] + c[i] * 2.0 + c[(i + 1) % m]) * 0.25;
            if (g.clearanceAt(p) >= keep) next[i] = p;
        }
        c.swap(next);
    }
    std::vector<Vec2> nrm(m);
    for (std::size_t i = 0; i < m; ++i) {
        const Vec2 t = unit(c[(i + 1) % m] - c[(i + m - 1) % m]);
        nrm[i] = {-t.y, t.x};
    }

    // The corridor at each station: along its normal as far as the wall
    // clearance allows, no further than the centre of the corridor's own turn
    // on its inside (normals cross there), narrowed to the fastest surface
    // where that part leaves the car room, and to the gate at a checkpoint.
    std::vector<double> wall_lo(m), wall_hi(m), lo(m), hi(m);
    const double step = 0.25;
    // A point belongs to a station's corridor only while that station (or
    // one within kOwn of it) is the centre's nearest: where two parts of the
    // lap come close (a junction, a hairpin's legs) each keeps its own side.
    const std::vector<int> owner = nearestStation(g, c);
    const int kOwn = 5;
    auto usable = [&](std::size_t i, Vec2 p) {
        int x, y;
        if (!g.locate(p, x, y)) return false;
        const std::size_t j = static_cast<std::size_t>(g.index(x, y));
        if (g.clearance[j] < keep) return false;
        const int o = owner[j];
        if (o < 0) return false;
        int d = std::abs(o - static_cast<int>(i));
        d = std::min(d, static_cast<int>(m) - d);
        return d <= kOwn;
    };
    std::vector<double> sample_a;
    std::vector<float> sample_s;
    std::vector<float> best_score_at(m);  ///< the best speed score across each station
    // Where the corridor's centre bends tighter than the car turns (within
    // kTightReach stations either way), its outside is the whole road: a
    // line the car can steer round a hairpin needs the width the junction
    // reach would cut.
    std::vector<double> kc(m);
    for (std::size_t i = 0; i < m; ++i) kc[i] = curvatureThrough(c[(i + m - 2) % m], c[i], c[(i + 2) % m]);
    const double k_turn = cfg.min_turn_radius_m > 0.0 ? 1.0 / cfg.min_turn_radius_m : kInf;
    const int kTightReach = 10;      // stations either way of a tight bend whose outside is opened
    const int kTightRounds = 24;     // solves at most to push a line off a hairpin's inside
    const int kTightSpread = 3;      // stations either way of a too-tight one whose inside moves out
    const double kTightStep = 0.5;   // m the inside moves out by in a round
    auto around = [m](std::size_t i, int d) {  // the station d on from i, round the closed line
        return (i + m + static_cast<std::size_t>(static_cast<std::ptrdiff_t>(m) + d)) % m;
    };
    for (std::size_t i = 0; i < m; ++i) {
        bool out_lo = false, out_hi = false;  // (turning left, the outside is the right: lo)
        for (int d = -kTightReach; d <= kTightReach && k_turn < kInf; ++d) {
            const double kj = kc[around(i, d)];
            out_lo = out_lo || kj > k_turn;
            out_hi = out_hi || kj < -k_turn;
        }
        double a = 0.0;
        while (a + step <= cfg.max_half_width_m && usable(i, c[i] + nrm[i] * (a + step))) a += step;
        double b = 0.0;
        while (b + step <= cfg.max_half_width_m && usable(i, c[i] - nrm[i] * (b + step))) b += step;
        double h = a, l = -b;
        const double reach = std::max(0.0, g.clearanceAt(c[i]) - keep) + cfg.junction_reach_m;
        if (!out_hi) h = std::min(h, reach);
        if (!out_lo) l = std::max(l, -reach);
        const double k = kc[i];
        if (k > 1e-6) h = std::min(h, 0.8 / k);
        if (k < -1e-6) l = std::max(l, -0.8 / -k);
        wall_lo[i] = l;
        wall_hi[i] = h;
        // The surface across, where the tyres may be (half a width beyond).
        sample_a.clear();
        sample_s.clear();
        float best = -1e9f;
        for (double t = l - half; t <= h + half + 1e-9; t += 0.5) {
            const SurfaceDef& s = *ground.sample(c[i] + nrm[i] * t).surface;
            const float sc = static_cast<float>(surfaceSpeedScore(s.adhesion, s.rolling_resistance, s.sink_drag_per_mps));
            sample_a.push_back(t);
            sample_s.push_back(sc);
            best = std::max(best, sc);
        }
        best_score_at[i] = best;
        double fast_lo = l, fast_hi = h, widest = -1.0;
        bool narrowed = false;
        const float cut = best - static_cast<float>(cfg.surface_tolerance) * std::fabs(best);
        // Of the fast runs, the one that overlaps the last station's most
        // (so the corridor does not jump from one side of a puddle to the
        // other), else the widest.
        const double prev_lo = i > 0 ? lo[i - 1] : l, prev_hi = i > 0 ? hi[i - 1] : h;
        for (std::size_t j = 0; j < sample_a.size();) {
            if (sample_s[j] < cut) {
                ++j;
                continue;
            }
            std::size_t e = j;
            while (e + 1 < sample_a.size() && sample_s[e + 1] >= cut) ++e;
            const bool open_lo = j == 0, open_hi = e + 1 == sample_a.size();
            // The run's ends are within half a sample of the surface's edge.
            const double run_lo = open_lo ? l : std::max(l, sample_a[j] - 0.25 + half + 0.3);
            const double run_hi = open_hi ? h : std::min(h, sample_a[e] + 0.25 - half - 0.3);
            const double overlap = std::min(run_hi, prev_hi) - std::max(run_lo, prev_lo);
            const double merit = (overlap > 0.0 ? 1000.0 + overlap : 0.0) + (run_hi - run_lo);
            if (run_hi - run_lo >= cfg.min_fast_width_m && merit > widest) {
                widest = merit;
                fast_lo = run_lo;
                fast_hi = run_hi;
                narrowed = !(open_lo && open_hi);
            }
            j = e + 1;
        }
        lo[i] = narrowed ? fast_lo : l;
        hi[i] = narrowed ? fast_hi : h;
    }
    // Two corridors: narrowed to the fast surfaces, and the whole road (a
    // puddle across a bend may cost less than the kink round it: the
    // scorer judges). Both held to the gates.
    const std::vector<double> surf_lo = lo, surf_hi = hi;
    std::vector<std::vector<double>> los = {surf_lo, wall_lo}, his = {surf_hi, wall_hi};
    for (std::size_t v = 0; v < los.size(); ++v) {
        for (std::size_t k = 0; k < gates; ++k) {
            const std::size_t i = static_cast<std::size_t>(marks[k]);
            const LevelCheckpoint& cp = level.checkpoints[k];
            const double ga = dot(cp.a - c[i], nrm[i]), gb = dot(cp.b - c[i], nrm[i]);
            const double gl = std::max(los[v][i], std::min(ga, gb) + 0.5);
            const double gh = std::min(his[v][i], std::max(ga, gb) - 0.5);
            if (gl <= gh) {
                los[v][i] = gl;
                his[v][i] = gh;
            }
        }
        for (std::size_t i = 0; i < m; ++i)
            if (los[v][i] > his[v][i]) los[v][i] = his[v][i] = std::clamp(0.0, wall_lo[i], wall_hi[i]);
    }
    const bool surfaces_differ = los[0] != los[1] || his[0] != his[1];
    if (!surfaces_differ || !scorer) {
        los.resize(1);
        his.resize(1);
    }

    // One line for each corridor and length weight; the scorer keeps the best.
    RacingLine best_line;
    double best_line_score = kInf;
    const std::vector<double> weights = cfg.length_weights.empty() ? std::vector<double>{0.0} : cfg.length_weights;
    std::vector<double> warm;
    for (std::size_t variant = 0; variant < los.size(); ++variant) {
        for (std::size_t wi = 0; wi < weights.size(); ++wi) {
            const double lambda = weights[wi];
            const std::vector<double>& lo_v = los[variant];
            const std::vector<double>& hi_v = his[variant];
            RacingLine line;
            line.length_weight = lambda;
            line.surface_corridor = variant == 0;
            // Each weight starts from the last one's line in the same corridor.
            std::vector<double> alpha =
                minimumCurvatureOffsets(c, nrm, lo_v, hi_v, cfg.max_sweeps, &line.sweeps, lambda, wi > 0 ? &warm : nullptr);
            warm = alpha;
            // A bend tighter than the car turns: the discrete problem's second
            // differences grow with the spacing where the normals fan out
            // round a hairpin, so its optimum hugs the inside there. Push the
            // corridor's inside out at each such bend and solve again, until
            // the line turns no tighter than the car (or the road runs out).
            if (k_turn < kInf) {
                std::vector<double> lo_t = lo_v, hi_t = hi_v;
                for (int round = 0; round < kTightRounds; ++round) {
                    bool pushed = false;
                    const std::vector<double> kl = smoothedCurvature(c, nrm, alpha);
                    for (std::size_t i = 0; i < m; ++i) {
                        if (std::fabs(kl[i]) <= k_turn) continue;
                        for (int d = -kTightSpread; d <= kTightSpread; ++d) {
                            const std::size_t j = around(i, d);
                            if (kl[i] > 0.0 && hi_t[j] > lo_t[j]) {  // turning left: its inside is + (left)
                                hi_t[j] = std::max(lo_t[j], std::min(hi_t[j], alpha[j] - kTightStep));
                                pushed = true;
                            } else if (kl[i] < 0.0 && lo_t[j] < hi_t[j]) {
                                lo_t[j] = std::min(hi_t[j], std::max(lo_t[j], alpha[j] + kTightStep));
                                pushed = true;
                            }
                        }
                    }
                    if (!pushed) break;
                    int more = 0;
                    alpha = minimumCurvatureOffsets(c, nrm, lo_t, hi_t, cfg.max_sweeps, &more, lambda, &alpha);
                    line.sweeps += more;
                }
            }
            line.centre = c;
            line.points.resize(m);
            for (std::size_t i = 0; i < m; ++i) line.points[i] = c[i] + nrm[i] * alpha[i];
            line.tangents.resize(m);
            line.normals.resize(m);
            line.s_m.resize(m);
            line.curvature.resize(m);
            line.room_left_m.resize(m);
            line.room_right_m.resize(m);
            line.pass_left_m.resize(m);
            line.pass_right_m.resize(m);
            double s = 0.0;
            for (std::size_t i = 0; i < m; ++i) {
                const Vec2 t = unit(line.points[(i + 1) % m] - line.points[(i + m - 1) % m]);
                line.tangents[i] = t;
                line.normals[i] = {-t.y, t.x};
                line.s_m[i] = s;
                s += (line.points[(i + 1) % m] - line.points[i]).length();
                line.room_left_m[i] = std::max(0.0, wall_hi[i] - alpha[i]);
                line.room_right_m[i] = std::max(0.0, alpha[i] - wall_lo[i]);
                // Fit to pass on: out from the line while the ground under the
                // outer wheels scores within the tolerance of the station's best.
                const float pass_cut = best_score_at[i] - static_cast<float>(cfg.pass_tolerance) * std::fabs(best_score_at[i]);
                for (int side = -1; side <= 1; side += 2) {
                    const double room = side > 0 ? line.room_left_m[i] : line.room_right_m[i];
                    double ok = 0.0;
                    for (double d = 0.5; d <= room + 1e-9; d += 0.5) {
                        const SurfaceDef& under = *ground.sample(line.points[i] + nrm[i] * (side * (d + half))).surface;
                        if (surfaceSpeedScore(under.adhesion, under.rolling_resistance, under.sink_drag_per_mps) < pass_cut) break;
                        ok = d;
                    }
                    (side > 0 ? line.pass_left_m[i] : line.pass_right_m[i]) = std::min(ok, room);
                }
            }
            line.length_m = s;
            line.curvature = smoothedCurvature(c, nrm, alpha);
            // Every gate crossed? Look near where the corridor crossed it, then anywhere.
            line.gate_station.assign(gates, -1);
            for (std::size_t gk = 0; gk < gates; ++gk) {
                const LevelCheckpoint& cp = level.checkpoints[gk];
                auto crosses = [&](std::size_t i) {
                    return segmentsIntersect(line.points[i], line.points[(i + 1) % m], cp.a, cp.b);
                };
                const std::size_t at = static_cast<std::size_t>(marks[gk]);
                for (std::size_t d = 0; d < m && line.gate_station[gk] < 0; ++d) {
                    if (crosses((at + d) % m)) line.gate_station[gk] = static_cast<int>((at + d) % m);
                    else if (crosses((at + m - d % m) % m)) line.gate_station[gk] = static_cast<int>((at + m - d % m) % m);
                }
                if (line.gate_station[gk] < 0) ++line.gate_misses;
            }
            if (!scorer) {
                line.free_space = freeSpaceOf(g);
                return line;
            }
            // A line that misses a gate is never kept over one that does not.
            const double score = scorer(line) + 1e6 * line.gate_misses;
            if (score < best_line_score) {
                best_line_score = score;
                best_line = std::move(line);
            }
        }
    }
    best_line.free_space = freeSpaceOf(g);
    return best_line;
}

double FreeSpace::clearanceAt(Vec2 p) const {
    const int x = static_cast<int>(std::floor((p.x - origin.x) / cell_m));
    const int y = static_cast<int>(std::floor((p.y - origin.y) / cell_m));
    if (x < 0 || y < 0 || x >= w || y >= h) return 0.0;
    return clearance_m[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)];
}

}  // namespace traction
