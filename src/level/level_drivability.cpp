// drivabilityWarnings: checks of a valid level against the ways a designer
// makes it undrivable without making it invalid.
#include "traction/level_drivability.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "traction/level_driving_line.hpp"
#include "traction/level_geometry.hpp"
#include "traction/physics/constants.hpp"

namespace traction {

namespace {

// A spawn further than this from the driving line is judged by the first
// checkpoint instead, m.
constexpr double kSpawnNearLine = 30.0;
// Flood-fill grid: cells of this size, m, grown for big levels so the grid
// stays under kMaxCells.
constexpr double kFillCell = 0.5;
constexpr double kMaxCells = 2.0e6;

std::string at(const char* section, std::size_t i) { return std::string("/") + section + "/" + std::to_string(i); }

std::string fmt(const char* f, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, f, v);
    return buf;
}

double angleBetweenDeg(Vec2 a, Vec2 b) {
    const double la = a.length(), lb = b.length();
    if (la == 0.0 || lb == 0.0) return 0.0;
    const double c = std::clamp(dot(a, b) / (la * lb), -1.0, 1.0);
    return physics::radToDeg(std::acos(c));
}

// Each wall's segments, and each static obstacle's outline as segments.
std::vector<std::pair<Vec2, Vec2>> barriers(const LevelDef& level) {
    std::vector<std::pair<Vec2, Vec2>> out;
    for (const LevelWall& w : level.walls) {
        const std::size_t n = w.points.size();
        if (n < 2) continue;
        for (std::size_t i = 0; i + 1 < n + (w.loop && n > 2 ? 1 : 0); ++i) out.emplace_back(w.points[i], w.points[(i + 1) % n]);
    }
    return out;
}

double distanceToBarrier(const LevelDef& level, const std::vector<std::pair<Vec2, Vec2>>& segs, Vec2 p) {
    double best = 1e300;
    for (const auto& [a, b] : segs) best = std::min(best, distanceToSegment(p, a, b));
    for (const LevelObstacle& o : level.obstacles)
        if (o.mass_kg == 0.0) best = std::min(best, distanceToShape(o.shape, p));
    return best;
}

void spawnHeadings(const LevelDef& level, std::vector<LevelWarning>& out) {
    const std::vector<Vec2> path = drivingLinePath(level.driving_line, 1.0);
    for (std::size_t i = 0; i < level.spawns.size(); ++i) {
        const LevelSpawn& s = level.spawns[i];
        const Vec2 facing = directionFromDegrees(s.heading_deg);
        // Along the line where it passes the spawn …
        std::size_t nearest = 0;
        double nearest_d = 1e300;
        for (std::size_t k = 0; k < path.size(); ++k) {
            const double d = (path[k] - s.position).length();
            if (d < nearest_d) {
                nearest_d = d;
                nearest = k;
            }
        }
        if (path.size() >= 2 && nearest_d <= kSpawnNearLine) {
            const Vec2 along = path[(nearest + 1) % path.size()] - path[nearest];
            const double off = angleBetweenDeg(facing, along);
            if (off > 90.0)
                out.push_back({at("spawns", i) + "/heading_deg",
                               "faces " + fmt("%.0f", off) + "° away from the driving line's direction here; "
                               "a car starting here drives the lap backwards"});
            continue;
        }
        // … or towards the first checkpoint.
        if (level.checkpoints.empty()) continue;
        const Vec2 target = (level.checkpoints[0].a + level.checkpoints[0].b) * 0.5;
        const double off = angleBetweenDeg(facing, target - s.position);
        if (off > 90.0)
            out.push_back({at("spawns", i) + "/heading_deg",
                           "faces " + fmt("%.0f", off) + "° away from the first checkpoint"});
    }
}

// Where along the rounded line (m from its start) it first crosses each
// checkpoint, or −1.
std::vector<double> crossingsAlongLine(const LevelDef& level, const std::vector<Vec2>& path) {
    std::vector<double> where(level.checkpoints.size(), -1.0);
    double s = 0.0;
    for (std::size_t k = 0; k < path.size(); ++k) {
        const Vec2 p = path[k], q = path[(k + 1) % path.size()];
        for (std::size_t c = 0; c < level.checkpoints.size(); ++c)
            if (where[c] < 0.0 && segmentsIntersect(p, q, level.checkpoints[c].a, level.checkpoints[c].b)) where[c] = s;
        s += (q - p).length();
    }
    return where;
}

void lineOrder(const LevelDef& level, std::vector<LevelWarning>& out) {
    const std::vector<Vec2> path = drivingLinePath(level.driving_line, 1.0);
    if (path.size() < 3 || level.checkpoints.empty()) return;
    const std::vector<double> s = crossingsAlongLine(level, path);
    bool missed = false;
    for (std::size_t c = 0; c < s.size(); ++c)
        if (s[c] < 0.0) {
            out.push_back({"/driving_line/points", "does not cross checkpoint " + std::to_string(c + 1) +
                                                       " (/checkpoints/" + std::to_string(c) + ")"});
            missed = true;
        }
    if (missed || s.size() < 3) return;
    // In order, the crossings rise round the loop with one wrap; backwards,
    // they fall with one wrap.
    int rises = 0, falls = 0;
    std::size_t first_out = s.size();
    for (std::size_t c = 0; c < s.size(); ++c) {
        const double a = s[c], b = s[(c + 1) % s.size()];
        if (b > a) ++rises;
        else {
            ++falls;
            if (c + 1 < s.size() && first_out == s.size()) first_out = c + 1;
        }
    }
    if (falls <= 1) return;
    if (rises <= 1)
        out.push_back({"/driving_line/points", "runs against the checkpoint order: it meets the checkpoints last to first"});
    else
        out.push_back({"/driving_line/points", "meets the checkpoints out of order: checkpoint " +
                                                   std::to_string(first_out) + " comes before checkpoint " +
                                                   std::to_string(first_out - 1)});
}

void checkpointSpans(const LevelDef& level, const std::vector<std::pair<Vec2, Vec2>>& segs,
                     std::vector<LevelWarning>& out) {
    if (segs.empty()) return;
    for (std::size_t i = 0; i < level.checkpoints.size(); ++i) {
        const LevelCheckpoint& cp = level.checkpoints[i];
        const Vec2 mid = (cp.a + cp.b) * 0.5;
        for (int end = 0; end < 2; ++end) {
            const Vec2 e = end == 0 ? cp.a : cp.b;
            bool closed = distanceToBarrier(level, segs, e) <= kCarPassage;
            for (const auto& [a, b] : segs) closed = closed || segmentsIntersect(mid, e, a, b);
            if (!closed)
                out.push_back({at("checkpoints", i) + (end == 0 ? "/a" : "/b"),
                               "ends " + fmt("%.1f", distanceToBarrier(level, segs, e)) +
                                   " m from the nearest wall: a car can drive round the checkpoint"});
        }
    }
}

// Cells reachable from spawn 0 by a car, walls widened by half a passage.
class ReachGrid {
public:
    ReachGrid(const LevelDef& level, const std::vector<std::pair<Vec2, Vec2>>& segs) {
        Aabb box;
        for (const auto& [a, b] : segs) {
            box.add(a);
            box.add(b);
        }
        for (const LevelSpawn& s : level.spawns) box.add(s.position);
        for (const LevelCheckpoint& c : level.checkpoints) {
            box.add(c.a);
            box.add(c.b);
        }
        const double margin = 2.0 * kCarPassage;
        origin_ = box.min - Vec2{margin, margin};
        const double w = box.max.x - box.min.x + 2.0 * margin, h = box.max.y - box.min.y + 2.0 * margin;
        cell_ = std::max(kFillCell, std::sqrt(w * h / kMaxCells));
        if (!std::isfinite(cell_) || !(w * h / (cell_ * cell_) <= 2.0 * kMaxCells)) return;  // nothing to say
        cols_ = static_cast<int>(std::ceil(w / cell_)) + 1;
        rows_ = static_cast<int>(std::ceil(h / cell_)) + 1;
        state_.assign(static_cast<std::size_t>(cols_) * static_cast<std::size_t>(rows_), 0);
        const double r = 0.5 * kCarPassage;
        for (const auto& [a, b] : segs) block(a, b, r);
        for (const LevelObstacle& o : level.obstacles)
            if (o.mass_kg == 0.0) blockShape(o.shape, r);
        if (!level.spawns.empty()) fill(level.spawns[0].position);
    }

    bool usable() const { return !state_.empty(); }
    bool reached(Vec2 p) const {
        int cx = 0, cy = 0;
        return cellOf(p, cx, cy) && state_[index(cx, cy)] == kReached;
    }

private:
    static constexpr std::uint8_t kBlocked = 1, kReached = 2;
    Vec2 origin_;
    double cell_ = 1.0;
    int cols_ = 0, rows_ = 0;
    std::vector<std::uint8_t> state_;

    std::size_t index(int cx, int cy) const {
        return static_cast<std::size_t>(cy) * static_cast<std::size_t>(cols_) + static_cast<std::size_t>(cx);
    }
    Vec2 centre(int cx, int cy) const { return origin_ + Vec2{(cx + 0.5) * cell_, (cy + 0.5) * cell_}; }
    bool cellOf(Vec2 p, int& cx, int& cy) const {
        const double fx = std::floor((p.x - origin_.x) / cell_), fy = std::floor((p.y - origin_.y) / cell_);
        if (!(fx >= 0.0 && fy >= 0.0 && fx < cols_ && fy < rows_)) return false;
        cx = static_cast<int>(fx);
        cy = static_cast<int>(fy);
        return true;
    }
    template <typename Near>
    void blockBox(Aabb b, double r, Near near) {
        int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
        b.min = b.min - Vec2{r + cell_, r + cell_};
        b.max = b.max + Vec2{r + cell_, r + cell_};
        x0 = std::max(0, static_cast<int>(std::floor((b.min.x - origin_.x) / cell_)));
        y0 = std::max(0, static_cast<int>(std::floor((b.min.y - origin_.y) / cell_)));
        x1 = std::min(cols_ - 1, static_cast<int>(std::ceil((b.max.x - origin_.x) / cell_)));
        y1 = std::min(rows_ - 1, static_cast<int>(std::ceil((b.max.y - origin_.y) / cell_)));
        for (int cy = y0; cy <= y1; ++cy)
            for (int cx = x0; cx <= x1; ++cx)
                if (near(centre(cx, cy))) state_[index(cx, cy)] = kBlocked;
    }
    void block(Vec2 a, Vec2 b, double r) {
        Aabb box;
        box.add(a);
        box.add(b);
        blockBox(box, r, [&](Vec2 c) { return distanceToSegment(c, a, b) <= r; });
    }
    void blockShape(const LevelShape& s, double r) {
        blockBox(shapeBounds(s), r, [&](Vec2 c) { return distanceToShape(s, c) <= r; });
    }
    void fill(Vec2 from) {
        int cx = 0, cy = 0;
        if (!cellOf(from, cx, cy)) return;
        std::vector<std::size_t> stack;
        stack.reserve(4096);
        stack.push_back(index(cx, cy));
        state_[stack.back()] = kReached;  // the spawn's own cell, even beside a wall
        while (!stack.empty()) {
            const std::size_t i = stack.back();
            stack.pop_back();
            const int x = static_cast<int>(i % static_cast<std::size_t>(cols_));
            const int y = static_cast<int>(i / static_cast<std::size_t>(cols_));
            const int nx[4] = {x - 1, x + 1, x, x}, ny[4] = {y, y, y - 1, y + 1};
            for (int k = 0; k < 4; ++k) {
                if (nx[k] < 0 || ny[k] < 0 || nx[k] >= cols_ || ny[k] >= rows_) continue;
                const std::size_t j = index(nx[k], ny[k]);
                if (state_[j] != 0) continue;
                state_[j] = kReached;
                stack.push_back(j);
            }
        }
    }
};

void reachability(const LevelDef& level, const std::vector<std::pair<Vec2, Vec2>>& segs,
                  std::vector<LevelWarning>& out) {
    if (segs.empty() || level.spawns.empty()) return;
    const ReachGrid grid(level, segs);
    if (!grid.usable()) return;
    for (std::size_t i = 1; i < level.spawns.size(); ++i)
        if (!grid.reached(level.spawns[i].position))
            out.push_back({at("spawns", i) + "/position", "cannot be reached from spawn 0 without crossing a wall"});
    for (std::size_t i = 0; i < level.checkpoints.size(); ++i) {
        const LevelCheckpoint& cp = level.checkpoints[i];
        const double len = (cp.b - cp.a).length();
        const int steps = std::clamp(static_cast<int>(len / 0.25), 1, 4000);
        bool reached = false;
        for (int k = 0; k <= steps && !reached; ++k) reached = grid.reached(cp.a + (cp.b - cp.a) * (static_cast<double>(k) / steps));
        if (!reached)
            out.push_back({at("checkpoints", i), "cannot be reached from spawn 0 without crossing a wall"});
    }
}

// Copies and piles of static shapes: each wall segment and static obstacle
// is a shape of its own in Box2D, and shapes piled on one spot cost the
// square of their number when the World is built (they are fine to load:
// the World keeps them from pairing, docs/limits.md). A copy adds nothing;
// a pile is most likely a generator's or an importer's mistake.
constexpr std::size_t kPileOverlaps = 64;             // boxes one static shape may overlap before it is a pile
constexpr std::size_t kPileComparisons = 20'000'000;  // the sweep's budget (~20 ms)
constexpr std::size_t kCopyWarnings = 5;              // copy groups named one by one

// The key of a wall or static obstacle as the World tells copies apart
// (src/world/level_bodies.hpp): everything but where it is in the file.
std::vector<double> commonKey(const CollisionFilter& f, double friction, double restitution, double height_m) {
    return {static_cast<double>(f.category), static_cast<double>(f.mask), friction, restitution, height_m};
}

std::vector<double> wallKey(const LevelWall& w) {
    std::vector<double> k = commonKey(w.filter, w.friction, w.restitution, w.height_m);
    k.push_back(w.loop ? 1.0 : 0.0);
    for (const Vec2& p : w.points) k.push_back(p.x), k.push_back(p.y);
    return k;
}

std::vector<double> obstacleKey(const LevelObstacle& o) {
    const LevelShape& s = o.shape;
    std::vector<double> k = commonKey(obstacleFilter(o), o.friction, o.restitution, o.height_m);
    k.push_back(-1.0 - static_cast<double>(s.kind));  // never a wall's loop flag
    if (s.kind == ShapeKind::Polygon)
        for (const Vec2& p : s.points) k.push_back(p.x), k.push_back(p.y);
    else if (s.kind == ShapeKind::Circle) k.insert(k.end(), {s.center.x, s.center.y, s.radius});
    else k.insert(k.end(), {s.center.x, s.center.y, s.size.x, s.size.y, s.angle_deg});
    return k;
}

/// The walls, then the static obstacles, each either the first of its kind
/// or a copy of one before it (the World makes a copy's shape once).
struct StaticShapes {
    std::vector<std::string> where;
    std::vector<bool> copy;
    std::size_t walls = 0;
};

StaticShapes staticCopies(const LevelDef& level, std::vector<LevelWarning>& out) {
    StaticShapes shapes;
    std::vector<std::vector<double>> keys;
    for (std::size_t i = 0; i < level.walls.size(); ++i) {
        keys.push_back(wallKey(level.walls[i]));
        shapes.where.push_back(at("walls", i));
    }
    shapes.walls = keys.size();
    for (std::size_t i = 0; i < level.obstacles.size(); ++i)
        if (level.obstacles[i].mass_kg == 0.0) {
            keys.push_back(obstacleKey(level.obstacles[i]));
            shapes.where.push_back(at("obstacles", i));
        }
    shapes.copy.assign(keys.size(), false);
    std::vector<std::size_t> order(keys.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return keys[a] < keys[b]; });
    std::vector<std::pair<std::size_t, std::size_t>> groups;  // (first in file order, copies)
    for (std::size_t i = 0; i < order.size();) {
        std::size_t j = i + 1;
        while (j < order.size() && keys[order[j]] == keys[order[i]]) shapes.copy[order[j++]] = true;
        if (j - i > 1) groups.emplace_back(order[i], j - i - 1);
        i = j;
    }
    std::sort(groups.begin(), groups.end());
    std::size_t copies = 0;
    for (std::size_t g = 0; g < groups.size(); ++g) {
        copies += groups[g].second;
        if (g < kCopyWarnings)
            out.push_back({shapes.where[groups[g].first],
                           std::to_string(groups[g].second) + (groups[g].second == 1 ? " copy" : " copies") +
                               " of it follow in the level (the same " +
                               (groups[g].first < shapes.walls ? "points" : "shape") +
                               "): a copy stops nothing more, and the World makes its shape once"});
    }
    if (groups.size() > kCopyWarnings)
        out.push_back({"/", std::to_string(groups.size() - kCopyWarnings) +
                                " more walls or static obstacles have copies (" + std::to_string(copies) +
                                " copies in all)"});
    return shapes;
}

void staticPiles(const LevelDef& level, const StaticShapes& shapes, std::vector<LevelWarning>& out) {
    // Every static shape's box (a wall's segments one by one, as Box2D has
    // them; copies left out, as the World leaves them out), swept along x:
    // how many boxes each overlaps, within a budget.
    struct Piece {
        Aabb box;
        std::size_t shape;  // in StaticShapes' order
    };
    std::vector<Piece> pieces;
    std::size_t s = 0;
    for (std::size_t i = 0; i < level.walls.size(); ++i, ++s) {
        if (shapes.copy[s]) continue;
        const LevelWall& w = level.walls[i];
        const std::size_t n = w.points.size(), segments = w.loop ? n : n - 1;
        for (std::size_t k = 0; k < segments && n >= 2; ++k) {
            Aabb b;
            b.add(w.points[k]);
            b.add(w.points[(k + 1) % n]);
            pieces.push_back({b, s});
        }
    }
    for (std::size_t i = 0; i < level.obstacles.size(); ++i)
        if (level.obstacles[i].mass_kg == 0.0 && !shapes.copy[s++])
            pieces.push_back({shapeBounds(level.obstacles[i].shape), s - 1});
    std::sort(pieces.begin(), pieces.end(), [](const Piece& a, const Piece& b) { return a.box.min.x < b.box.min.x; });
    std::vector<std::size_t> overlaps(pieces.size(), 0);
    std::size_t budget = kPileComparisons;
    for (std::size_t i = 0; i < pieces.size() && budget > 0; ++i)
        for (std::size_t j = i + 1; j < pieces.size() && pieces[j].box.min.x <= pieces[i].box.max.x && budget > 0;
             ++j, --budget)
            if (pieces[i].box.overlaps(pieces[j].box)) ++overlaps[i], ++overlaps[j];
    std::size_t worst = 0;
    for (std::size_t i = 1; i < pieces.size(); ++i)
        if (overlaps[i] > overlaps[worst] || (overlaps[i] == overlaps[worst] && pieces[i].shape < pieces[worst].shape))
            worst = i;
    if (!pieces.empty() && overlaps[worst] > kPileOverlaps)
        out.push_back({shapes.where[pieces[worst].shape],
                       "its box overlaps " + std::to_string(overlaps[worst]) +
                           " other static shapes' boxes (a pile on one spot): each is one more contact for a car "
                           "that drives into them, and Box2D looks through a car's contacts for each new one"});
}

}  // namespace

std::vector<LevelWarning> drivabilityWarnings(const LevelDef& level) {
    std::vector<LevelWarning> out;
    const auto segs = barriers(level);
    spawnHeadings(level, out);
    lineOrder(level, out);
    checkpointSpans(level, segs, out);
    reachability(level, segs, out);
    staticPiles(level, staticCopies(level, out), out);
    return out;
}

}  // namespace traction
