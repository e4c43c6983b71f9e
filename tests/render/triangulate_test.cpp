// Ear clipping: n − 2 counter-clockwise triangles that cover the polygon
// exactly (their areas add up to its area, each lies inside it).
#include <gtest/gtest.h>

#include <cmath>

#include "render_test_util.hpp"
#include "traction/level_geometry.hpp"
#include "traction/render/triangulate.hpp"

namespace traction::render {
namespace {

double triArea(const std::vector<Vec2>& p, const std::array<std::size_t, 3>& t) {
    return 0.5 * cross(p[t[1]] - p[t[0]], p[t[2]] - p[t[0]]);
}

void expectCovers(const std::vector<Vec2>& poly) {
    const auto tris = triangulate(poly);
    ASSERT_EQ(tris.size(), poly.size() - 2);
    double sum = 0.0;
    for (const auto& t : tris) {
        const double a = triArea(poly, t);
        EXPECT_GE(a, -1e-12);  // counter-clockwise (or flat)
        sum += a;
        if (a > 1e-9) {
            const Vec2 c = (poly[t[0]] + poly[t[1]] + poly[t[2]]) * (1.0 / 3.0);
            EXPECT_TRUE(pointInPolygon(poly, c)) << "triangle centroid (" << c.x << ", " << c.y << ") outside";
        }
    }
    const double area = std::fabs(polygonSignedArea(poly));
    EXPECT_NEAR(sum, area, 1e-9 * std::max(1.0, area));
}

TEST(Triangulate, ConvexAndConcaveEitherWinding) {
    expectCovers({{0, 0}, {4, 0}, {4, 3}, {0, 3}});
    std::vector<Vec2> u = {{0, 0}, {5, 0}, {5, 5}, {4, 5}, {4, 1}, {1, 1}, {1, 5}, {0, 5}};
    expectCovers(u);
    std::reverse(u.begin(), u.end());
    expectCovers(u);
    // A star: every other corner reflex.
    std::vector<Vec2> star;
    for (int i = 0; i < 14; ++i) {
        const double a = 2.0 * 3.141592653589793 * i / 14.0, r = i % 2 ? 2.0 : 5.0;
        star.push_back({r * std::cos(a), r * std::sin(a)});
    }
    expectCovers(star);
    // A comb with deep teeth.
    std::vector<Vec2> comb = {{0, 0}, {10, 0}, {10, 6}};
    for (int i = 4; i >= 0; --i) {
        comb.push_back({2.0 * i + 1.5, 6});
        comb.push_back({2.0 * i + 1.5, 1});
        comb.push_back({2.0 * i + 0.5, 1});
        comb.push_back({2.0 * i + 0.5, 6});
    }
    comb.push_back({0, 6});
    expectCovers(comb);
}

TEST(Triangulate, CollinearCornersAndTinyInput) {
    expectCovers({{0, 0}, {1, 0}, {2, 0}, {2, 2}, {1, 2}, {0, 2}});
    EXPECT_TRUE(triangulate({{0, 0}, {1, 0}}).empty());
    EXPECT_EQ(triangulate({{0, 0}, {1, 0}, {0, 1}}).size(), 1u);
}

TEST(Triangulate, EveryPolygonOfTheBundledLevels) {
    for (const std::string& name : bundledLevelNames()) {
        const LevelDef level = loadLevel(name);
        for (const LevelRegion& r : level.regions)
            if (r.shape.kind == ShapeKind::Polygon) {
                SCOPED_TRACE(name + " region " + r.name);
                expectCovers(r.shape.points);
            }
    }
}

}  // namespace
}  // namespace traction::render
