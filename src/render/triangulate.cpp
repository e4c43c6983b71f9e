#include "traction/render/triangulate.hpp"

#include <algorithm>
#include <numeric>

#include "traction/level_geometry.hpp"

namespace traction::render {

namespace {

// p inside or on the counter-clockwise triangle a, b, c.
bool inTriangle(Vec2 p, Vec2 a, Vec2 b, Vec2 c) {
    return cross(b - a, p - a) >= 0.0 && cross(c - b, p - b) >= 0.0 && cross(a - c, p - c) >= 0.0;
}

}  // namespace

std::vector<std::array<std::size_t, 3>> triangulate(const std::vector<Vec2>& points) {
    std::vector<std::array<std::size_t, 3>> out;
    const std::size_t n = points.size();
    if (n < 3) return out;
    out.reserve(n - 2);
    // Work counter-clockwise, so a convex corner turns left (cross > 0).
    std::vector<std::size_t> ring(n);
    std::iota(ring.begin(), ring.end(), std::size_t{0});
    if (polygonSignedArea(points) < 0.0) std::reverse(ring.begin(), ring.end());

    auto corner = [&](std::size_t k) {
        const std::size_t m = ring.size();
        return std::array<std::size_t, 3>{ring[(k + m - 1) % m], ring[k], ring[(k + 1) % m]};
    };
    auto turn = [&](const std::array<std::size_t, 3>& t) {
        return cross(points[t[1]] - points[t[0]], points[t[2]] - points[t[0]]);
    };
    // An ear: a convex corner whose triangle holds no other reflex (or flat)
    // corner of what is left; cutting it off leaves a simple polygon.
    auto isEar = [&](std::size_t k) {
        const auto t = corner(k);
        const double c = turn(t);
        if (c < 0.0) return false;
        if (c == 0.0) return true;  // flat: no area, always safe to drop
        const Vec2 a = points[t[0]], b = points[t[1]], d = points[t[2]];
        const std::size_t m = ring.size();
        for (std::size_t j = 0; j < m; ++j) {
            const std::size_t v = ring[j];
            if (v == t[0] || v == t[1] || v == t[2]) continue;
            const Vec2 p = points[v];
            if (p == a || p == b || p == d) continue;
            if (turn(corner(j)) > 0.0) continue;  // only reflex corners can poke in
            if (inTriangle(p, a, b, d)) return false;
        }
        return true;
    };

    std::size_t k = 0;
    while (ring.size() > 3) {
        const std::size_t m = ring.size();
        std::size_t tried = 0;
        while (tried < m && !isEar(k % m)) {
            ++k;
            ++tried;
        }
        if (tried == m) {
            // No ear: the polygon was not simple (or rounding). Cut the most
            // convex corner so the loop still ends with n − 2 triangles.
            std::size_t best = 0;
            for (std::size_t j = 1; j < m; ++j)
                if (turn(corner(j)) > turn(corner(best))) best = j;
            k = best;
        }
        k %= m;
        out.push_back(corner(k));
        ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(k));
        if (k > 0) --k;  // the corner before the cut may be an ear now
    }
    out.push_back({ring[0], ring[1], ring[2]});
    return out;
}

}  // namespace traction::render
