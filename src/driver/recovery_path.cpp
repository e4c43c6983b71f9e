#include "recovery_path.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace traction::driver_detail {

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr double kPi = 3.14159265358979323846;
// The search's tunings, each with its unit and why.
constexpr double kStep = 1.1;           // m of each move (more than a bin's side: a move leaves its bin)
constexpr double kBin = 1.0;            // m, a pose bin's side
constexpr int kHeadings = 72;           // heading bins (5°: a 0.75 m move at full lock turns ~4°)
constexpr double kTurnSlack = 1.0;      // the search's turning radius over full lock's (the car tracks it)
constexpr double kReverseCost = 2.0;    // a metre in reverse costs this many forward
constexpr double kSteerChangeCost = 0.15;  // m a change of lock costs (a way that does not saw at the wheel)
constexpr double kMargin = 0.05;        // m of clearance kept beyond the car's outline
constexpr double kGoalReach = 1.0;      // m from the line that counts as on it
constexpr double kGoalHeading = 0.4;    // rad off the line's way that counts as along it
constexpr double kHeuristicWeight = 2.0;  // weighted A*: a little longer at worst, far fewer poses opened
constexpr int kMaxExpanded = 40000;     // poses opened, at most (~1 ms each thousand)
constexpr std::size_t kBins = 1u << 17;  // the visited table's size (open addressing)

double wrap(double a) {
    while (a > kPi) a -= 2.0 * kPi;
    while (a < -kPi) a += 2.0 * kPi;
    return a;
}

}  // namespace

PathMove planRecoveryPath(const RacingLine& line, const PathCar& car, Vec2 position, double heading_rad,
                          int moving, PathScratch& sc) {
    PathMove out;
    const FreeSpace& fs = line.free_space;
    if (fs.empty() || line.size() < 3) return out;
    const double cell = fs.cell_m;
    // The window: kPathWindow either way of the car, within the grid.
    const int x0 = std::max(0, static_cast<int>(std::floor((position.x - kPathWindow - fs.origin.x) / cell)));
    const int y0 = std::max(0, static_cast<int>(std::floor((position.y - kPathWindow - fs.origin.y) / cell)));
    const int x1 = std::min(fs.w - 1, static_cast<int>(std::floor((position.x + kPathWindow - fs.origin.x) / cell)));
    const int y1 = std::min(fs.h - 1, static_cast<int>(std::floor((position.y + kPathWindow - fs.origin.y) / cell)));
    if (x1 < x0 || y1 < y0) return out;
    const int ww = x1 - x0 + 1, wh = y1 - y0 + 1;
    const std::size_t wn = static_cast<std::size_t>(ww) * static_cast<std::size_t>(wh);
    auto clearance = [&](int wx, int wy) {
        return fs.clearance_m[static_cast<std::size_t>(wy + y0) * static_cast<std::size_t>(fs.w) +
                              static_cast<std::size_t>(wx + x0)];
    };
    auto windowCell = [&](Vec2 p, int& wx, int& wy) {
        wx = static_cast<int>(std::floor((p.x - fs.origin.x) / cell)) - x0;
        wy = static_cast<int>(std::floor((p.y - fs.origin.y) / cell)) - y0;
        return wx >= 0 && wy >= 0 && wx < ww && wy < wh;
    };
    // The car's outline as three circles along it (nose, middle, tail).
    const double half_w = 0.5 * car.width_m;
    const double spread = std::max(0.0, 0.5 * car.length_m - half_w);
    const double radius = std::sqrt(half_w * half_w + 0.25 * spread * spread);
    const double offsets[3] = {-spread, 0.0, spread};
    // The clearance at a point, m: the cells' values interpolated between
    // their centres (a pose moved a few centimetres sees a few centimetres'
    // change, not a cell's step).
    auto clearanceNear = [&](double x, double y) {
        const double fx = (x - fs.origin.x) / cell - 0.5 - x0, fy = (y - fs.origin.y) / cell - 0.5 - y0;
        const int ix = static_cast<int>(std::floor(fx)), iy = static_cast<int>(std::floor(fy));
        if (ix < 0 || iy < 0 || ix + 1 >= ww || iy + 1 >= wh) return -1e9;
        const double tx = fx - ix, ty = fy - iy;
        const double a = clearance(ix, iy), b = clearance(ix + 1, iy), c = clearance(ix, iy + 1), d = clearance(ix + 1, iy + 1);
        return (a * (1.0 - tx) + b * tx) * (1.0 - ty) + (c * (1.0 - tx) + d * tx) * ty;
    };
    // The clearance the outline has at a pose, beyond its circles (− overlapping), m.
    auto poseMargin = [&](double x, double y, double th) {
        const double c = std::cos(th), s = std::sin(th);
        double worst = 1e9;
        for (double o : offsets) worst = std::min(worst, clearanceNear(x + c * o, y + s * o) - radius);
        return worst;
    };

    // 1. The distance to the line round the walls: Dijkstra from the line's
    //    cells (each with its station) over the cells the car's middle fits in.
    sc.field.assign(wn, kInf);
    sc.label.assign(wn, -1);
    sc.open.clear();
    auto heapPush = [&](float f, std::int32_t i) {
        sc.open.emplace_back(f, i);
        std::push_heap(sc.open.begin(), sc.open.end(), std::greater<>());
    };
    auto heapPop = [&] {
        std::pop_heap(sc.open.begin(), sc.open.end(), std::greater<>());
        const auto top = sc.open.back();
        sc.open.pop_back();
        return top;
    };
    const std::size_t n = line.size();
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2 a = line.points[i], b = line.points[(i + 1) % n];
        const int steps = std::max(1, static_cast<int>(std::ceil((b - a).length() / (0.5 * cell))));
        for (int k = 0; k < steps; ++k) {
            int wx, wy;
            if (!windowCell(a + (b - a) * (static_cast<double>(k) / steps), wx, wy)) continue;
            const std::size_t j = static_cast<std::size_t>(wy) * static_cast<std::size_t>(ww) + static_cast<std::size_t>(wx);
            if (sc.field[j] == 0.0f || clearance(wx, wy) < radius) continue;
            sc.field[j] = 0.0f;
            sc.label[j] = static_cast<int>(k * 2 < steps ? i : (i + 1) % n);
            heapPush(0.0f, static_cast<std::int32_t>(j));
        }
    }
    const int dx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
    const int dy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
    auto passable = [&](int wx, int wy) { return clearance(wx, wy) >= radius; };
    while (!sc.open.empty()) {
        const auto [f, i] = heapPop();
        if (f > sc.field[static_cast<std::size_t>(i)]) continue;
        const int x = i % ww, y = i / ww;
        for (int k = 0; k < 8; ++k) {
            const int nx = x + dx[k], ny = y + dy[k];
            if (nx < 0 || ny < 0 || nx >= ww || ny >= wh || !passable(nx, ny)) continue;
            if (k >= 4 && (!passable(nx, y) || !passable(x, ny))) continue;
            const std::size_t j = static_cast<std::size_t>(ny) * static_cast<std::size_t>(ww) + static_cast<std::size_t>(nx);
            const float nf = f + static_cast<float>((k >= 4 ? 1.41421356 : 1.0) * cell);
            if (nf < sc.field[j]) {
                sc.field[j] = nf;
                sc.label[j] = sc.label[static_cast<std::size_t>(i)];
                heapPush(nf, static_cast<std::int32_t>(j));
            }
        }
    }
    auto fieldAt = [&](double x, double y, int* label) {
        int wx, wy;
        if (!windowCell({x, y}, wx, wy)) return kInf;
        const std::size_t j = static_cast<std::size_t>(wy) * static_cast<std::size_t>(ww) + static_cast<std::size_t>(wx);
        if (label) *label = sc.label[j];
        return sc.field[j];
    };
    // What is left to go from a pose: round the walls to the line, and the
    // turn to face along it there (half of the full-lock arc it takes: it
    // can turn on the way).
    const double kappa = std::tan(car.max_steer_rad) / (car.wheelbase_m * kTurnSlack);
    auto toGo = [&](double x, double y, double th) -> float {
        int label = -1;
        const float f = fieldAt(x, y, &label);
        if (std::isinf(f) || label < 0) return kInf;
        const Vec2 t = line.tangents[static_cast<std::size_t>(label)];
        return f + static_cast<float>(0.5 / kappa * std::fabs(wrap(th - std::atan2(t.y, t.x))));
    };
    auto atGoal = [&](double x, double y, double th) {
        int label = -1;
        const float f = fieldAt(x, y, &label);
        if (!(f <= kGoalReach) || label < 0) return false;
        const Vec2 t = line.tangents[static_cast<std::size_t>(label)];
        return std::fabs(wrap(th - std::atan2(t.y, t.x))) < kGoalHeading;
    };
    if (atGoal(position.x, position.y, heading_rad)) {
        out.found = out.at_line = true;
        return out;
    }

    // 2. Hybrid A* over the car's poses: six moves from each (forward or in
    //    reverse, full lock either way or straight), the way the distance
    //    field says is shortest first.
    if (sc.keys.size() != kBins) {
        sc.keys.assign(kBins, 0);
        sc.best.assign(kBins, kInf);
        sc.stamp.assign(kBins, 0);
    }
    if (++sc.generation == 0) {  // (the stamps wrapped round: clear them once)
        std::fill(sc.stamp.begin(), sc.stamp.end(), 0u);
        sc.generation = 1;
    }
    // A pose's bin: its cell in the window, its heading's bin, its direction.
    auto binKey = [&](double x, double y, double th, int dir) -> std::uint64_t {
        const auto bx = static_cast<std::uint64_t>(std::max(0.0, std::floor((x - position.x + kPathWindow) / kBin)));
        const auto by = static_cast<std::uint64_t>(std::max(0.0, std::floor((y - position.y + kPathWindow) / kBin)));
        const double t = wrap(th) + kPi;
        const auto bh = static_cast<std::uint64_t>(std::min(kHeadings - 1, static_cast<int>(t / (2.0 * kPi) * kHeadings)));
        return ((((by << 12) | bx) * kHeadings + bh) << 1) | (dir > 0 ? 1u : 0u);
    };
    // The cost a bin was reached at (kInf: not yet), and a slot for it.
    auto slot = [&](std::uint64_t key) -> float& {
        std::size_t h = static_cast<std::size_t>((key * 0x9e3779b97f4a7c15ull) >> 47) & (kBins - 1);
        for (std::size_t probe = 0; probe < kBins; ++probe, h = (h + 1) & (kBins - 1)) {
            if (sc.stamp[h] != sc.generation) {
                sc.stamp[h] = sc.generation;
                sc.keys[h] = key;
                sc.best[h] = kInf;
                return sc.best[h];
            }
            if (sc.keys[h] == key) return sc.best[h];
        }
        return sc.best[0];  // (never: the table holds more than the search opens)
    };
    // Started against a wall (its outline already inside the margin): the
    // first metres may keep as close as it is, no closer.
    const double start_margin = poseMargin(position.x, position.y, heading_rad);
    sc.nodes.clear();
    sc.open.clear();
    sc.nodes.push_back({static_cast<float>(position.x), static_cast<float>(position.y), static_cast<float>(heading_rad),
                        0.0f, -1, static_cast<std::int8_t>(moving > 0 ? 1 : moving < 0 ? -1 : 0), 0});
    {
        // (Its middle's own cell may be too near a wall for the field; the
        // nearest cell within 2 m that has one stands in for it.)
        float h0 = toGo(position.x, position.y, heading_rad);
        for (double r = cell; std::isinf(h0) && r <= 2.0; r += cell)
            for (int k = 0; k < 16; ++k) {
                const double a = k * (kPi / 8.0);
                const float h = toGo(position.x + r * std::cos(a), position.y + r * std::sin(a), heading_rad);
                if (!std::isinf(h)) h0 = std::min(h0, h + static_cast<float>(r));
            }
        if (std::isinf(h0)) return out;  // (no way to the line from here within the window)
        heapPush(static_cast<float>(kHeuristicWeight) * h0, 0);
    }
    std::int32_t goal = -1;
    int expanded = 0;
    while (!sc.open.empty() && expanded < kMaxExpanded) {
        const auto [f, ni] = heapPop();
        const PathScratch::Node node = sc.nodes[static_cast<std::size_t>(ni)];
        if (node.parent >= 0) {
            float& seen = slot(binKey(node.x, node.y, node.heading, node.direction));
            if (node.g > seen + 1e-4f) continue;  // reached more cheaply since
        }
        ++expanded;
        if (node.parent >= 0 && atGoal(node.x, node.y, node.heading)) {
            goal = ni;
            break;
        }
        for (int dir = 1; dir >= -1; dir -= 2) {
            for (int steer = -1; steer <= 1; ++steer) {
                const double s = dir * kStep;
                const double k = steer * kappa * (dir > 0 ? car.forward_turn_gain : 1.0);
                const double th0 = node.heading;
                const double th1 = th0 + k * s;
                double x1n, y1n;
                if (steer == 0) {
                    x1n = node.x + s * std::cos(th0);
                    y1n = node.y + s * std::sin(th0);
                } else {
                    x1n = node.x + (std::sin(th1) - std::sin(th0)) / k;
                    y1n = node.y - (std::cos(th1) - std::cos(th0)) / k;
                }
                double g = node.g + kStep * (dir > 0 ? 1.0 : kReverseCost);
                if (node.direction != 0 && node.direction != dir) g += car.switch_cost_m;
                if (node.parent >= 0 && node.steer != steer) g += kSteerChangeCost;
                // Clear of the walls along the move (its middle and its end).
                // (Started closer than that: no closer than it is for the
                // first metres, then away at half a metre a metre.)
                const double allowed = std::min(kMargin, start_margin - 0.05 + 0.5 * std::max(0.0, g - 1.5));
                const double thm = th0 + 0.5 * k * s;
                const double xm = 0.5 * (node.x + x1n), ym = 0.5 * (node.y + y1n);
                if (poseMargin(xm, ym, thm) < allowed || poseMargin(x1n, y1n, th1) < allowed) continue;
                const float h = toGo(x1n, y1n, th1);
                if (std::isinf(h)) continue;
                float& seen = slot(binKey(x1n, y1n, th1, dir));
                if (static_cast<float>(g) >= seen) continue;
                seen = static_cast<float>(g);
                sc.nodes.push_back({static_cast<float>(x1n), static_cast<float>(y1n), static_cast<float>(wrap(th1)),
                                    static_cast<float>(g), ni, static_cast<std::int8_t>(dir),
                                    static_cast<std::int8_t>(steer)});
                heapPush(static_cast<float>(g + kHeuristicWeight * h), static_cast<std::int32_t>(sc.nodes.size() - 1));
            }
        }
    }
    out.expanded = expanded;
    if (goal < 0) return out;
    // Back from the goal to the first move.
    std::int32_t first = goal;
    int moves = 0, changes = 0;
    for (std::int32_t i = goal; sc.nodes[static_cast<std::size_t>(i)].parent >= 0; i = sc.nodes[static_cast<std::size_t>(i)].parent) {
        ++moves;
        const std::int32_t p = sc.nodes[static_cast<std::size_t>(i)].parent;
        if (sc.nodes[static_cast<std::size_t>(p)].parent >= 0 &&
            sc.nodes[static_cast<std::size_t>(p)].direction != sc.nodes[static_cast<std::size_t>(i)].direction)
            ++changes;
        first = i;
    }
    const PathScratch::Node& move = sc.nodes[static_cast<std::size_t>(first)];
    out.found = true;
    out.direction = move.direction;
    out.steer = move.steer;
    out.legs = changes + 1;
    out.length_m = moves * kStep;
    // How far the first leg goes: the moves from the first on in its direction.
    int leg_moves = 0;
    for (std::int32_t i = goal; sc.nodes[static_cast<std::size_t>(i)].parent >= 0; i = sc.nodes[static_cast<std::size_t>(i)].parent) {
        leg_moves = sc.nodes[static_cast<std::size_t>(i)].direction == move.direction ? leg_moves + 1 : 0;
    }
    out.first_leg_m = leg_moves * kStep;
    return out;
}

}  // namespace traction::driver_detail
