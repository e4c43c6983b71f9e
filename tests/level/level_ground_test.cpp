// The painted ground: paint order, a point in each region, concave polygons
// and rotated rects at and near their edges, a car straddling two regions,
// slopes, and the grid agreeing with a plain top-down scan everywhere.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <string>

#include "traction/level_geometry.hpp"
#include "traction/level_ground.hpp"
#include "traction/level_io.hpp"

using namespace traction;

namespace {

std::string dataFile(const std::string& name) {
    return std::string(TRACTION_LEVEL_TEST_DATA_DIR) + "/" + name;
}

const std::string& nameAt(const LevelGround& g, Vec2 p) { return g.sample(p).surface->name; }

// A level of one surface table and the given regions, built in code.
LevelDef levelWith(std::vector<LevelRegion> regions, const std::string& default_surface = "grass") {
    LevelDef level;
    level.surfaces = builtinSurfaces();
    level.default_surface = level.findSurface(default_surface);
    level.regions = std::move(regions);
    level.spawns.push_back({});
    return level;
}

LevelRegion region(const LevelDef& surfaces_from, const std::string& surface, LevelShape shape) {
    LevelRegion r;
    r.surface = surfaces_from.findSurface(surface);
    r.shape = std::move(shape);
    return r;
}

LevelShape polygon(std::vector<Vec2> pts) {
    LevelShape s;
    s.kind = ShapeKind::Polygon;
    s.points = std::move(pts);
    return s;
}

LevelShape circle(Vec2 c, double r) {
    LevelShape s;
    s.kind = ShapeKind::Circle;
    s.center = c;
    s.radius = r;
    return s;
}

LevelShape rect(Vec2 c, Vec2 size, double angle_deg) {
    LevelShape s;
    s.kind = ShapeKind::Rect;
    s.center = c;
    s.size = size;
    s.angle_deg = angle_deg;
    return s;
}

// The buggy's four contact patches (docs/physics.md: b_front 1.371 m, b_rear
// 1.486 m, track 1.63 m) for a car at `c` facing `heading_deg`.
std::vector<Vec2> wheels(Vec2 c, double heading_deg) {
    const Vec2 f = directionFromDegrees(heading_deg);
    const Vec2 l{-f.y, f.x};
    return {c + f * 1.371 + l * 0.815, c + f * 1.371 - l * 0.815, c - f * 1.486 + l * 0.815,
            c - f * 1.486 - l * 0.815};
}

}  // namespace

TEST(LevelGround, LaterRegionPaintsOverEarlier) {
    const LevelDef level = loadLevelFile(dataFile("paint_order.json"));
    const LevelGround g(level);
    // The ice circle (region 1) is over the asphalt square's corner (region 0).
    EXPECT_EQ(nameAt(g, {95, 95}), "ice");
    EXPECT_EQ(g.sample({95, 95}).region, 1);
    EXPECT_EQ(nameAt(g, {100, 100}), "ice");  // centre, also the square's corner
    EXPECT_EQ(nameAt(g, {70, 70}), "asphalt");
    EXPECT_EQ(nameAt(g, {110, 110}), "ice");    // the circle outside the square
    EXPECT_EQ(nameAt(g, {118, 118}), "grass");  // outside both (|d| = 25.5 m)
    EXPECT_EQ(g.sample({118, 118}).region, -1);

    // The same two shapes the other way round: the square now wins.
    LevelDef swapped = level;
    std::swap(swapped.regions[0], swapped.regions[1]);
    const LevelGround h(swapped);
    EXPECT_EQ(nameAt(h, {95, 95}), "asphalt");
    EXPECT_EQ(nameAt(h, {110, 110}), "ice");
}

TEST(LevelGround, APointInEachRegionReportsItsSurface) {
    const LevelGround g(loadLevelFile(dataFile("paint_order.json")));
    struct Probe {
        Vec2 p;
        const char* surface;
        int region;
    };
    for (const Probe& pr : {Probe{{20, 20}, "asphalt", 0}, Probe{{105, 105}, "ice", 1},
                            Probe{{180, 10}, "gravel", 2}, Probe{{200, 40}, "gravel", 2},
                            Probe{{250, 50}, "mud", 3}, Probe{{160, 45}, "wet_asphalt", 4},
                            Probe{{160, 30}, "gravel", 2}, Probe{{180, 40}, "grass", -1},
                            Probe{{-1, -1}, "grass", -1}, Probe{{1e6, 0}, "grass", -1}}) {
        const GroundSample s = g.sample(pr.p);
        EXPECT_EQ(s.surface->name, pr.surface) << pr.p.x << ", " << pr.p.y;
        EXPECT_EQ(s.region, pr.region) << pr.p.x << ", " << pr.p.y;
        EXPECT_EQ(s.grade_rad, 0.0);
    }
}

TEST(LevelGround, ConcavePolygonAtAndNearItsEdges) {
    // The U of paint_order.json: x 150..210, y 0..60, notch x 170..190 above y 20.
    const LevelGround g(loadLevelFile(dataFile("paint_order.json")));
    const double e = 1e-3;  // a millimetre
    // Exactly on the edges and corners: inside (boundaries belong to the region).
    for (Vec2 p : {Vec2{210, 30}, Vec2{180, 0}, Vec2{190, 40}, Vec2{180, 20}, Vec2{170, 20},
                   Vec2{190, 20}, Vec2{200, 60}, Vec2{210, 0}})
        EXPECT_EQ(nameAt(g, p), "gravel") << p.x << ", " << p.y;
    // A millimetre outside the outer edges and inside the notch.
    for (Vec2 p : {Vec2{210 + e, 30}, Vec2{180, -e}, Vec2{190 - e, 40}, Vec2{180, 20 + e},
                   Vec2{200, 60 + e}, Vec2{170 + e, 59}})
        EXPECT_EQ(nameAt(g, p), "grass") << p.x << ", " << p.y;
    // A millimetre inside.
    for (Vec2 p : {Vec2{210 - e, 30}, Vec2{180, e}, Vec2{190 + e, 40}, Vec2{180, 20 - e},
                   Vec2{200, 60 - e}, Vec2{170 - e, 35}})
        EXPECT_EQ(nameAt(g, p), "gravel") << p.x << ", " << p.y;
}

TEST(LevelGround, RotatedRectAtAndNearItsEdges) {
    // 40 m × 10 m of mud at (250, 50), turned 30° counter-clockwise.
    const LevelGround g(loadLevelFile(dataFile("paint_order.json")));
    const Vec2 c{250, 50};
    const Vec2 u = directionFromDegrees(30);
    const Vec2 v{-u.y, u.x};
    const double e = 1e-6;
    for (double s : {-1.0, 1.0}) {
        // Along its length: the ends are 20 m out along u, the sides 5 m along v.
        EXPECT_EQ(nameAt(g, c + u * (s * (20 - e))), "mud");
        EXPECT_EQ(nameAt(g, c + u * (s * (20 + e))), "grass");
        EXPECT_EQ(nameAt(g, c + v * (s * (5 - e))), "mud");
        EXPECT_EQ(nameAt(g, c + v * (s * (5 + e))), "grass");
        // Near the corners.
        EXPECT_EQ(nameAt(g, c + u * (s * (20 - e)) + v * (5 - e)), "mud");
        EXPECT_EQ(nameAt(g, c + u * (s * (20 - e)) + v * (5 + e)), "grass");
    }
    // Its axis-aligned bounding box corner is well outside it.
    EXPECT_EQ(nameAt(g, {250 + 19, 50 + 9}), "grass");
    EXPECT_EQ(nameAt(g, {250 + 17, 50 + 9}), "mud");  // 17 m along x, 9 m up: inside
}

TEST(LevelGround, RectTurnedByQuarterTurnsHasExactSides) {
    const LevelDef base = levelWith({});
    LevelDef level = levelWith({region(base, "ice", rect({10, 10}, {8, 2}, 90))});
    const LevelGround g(level);
    EXPECT_EQ(nameAt(g, {11, 14}), "ice");   // corner exactly
    EXPECT_EQ(nameAt(g, {11.000001, 10}), "grass");
    EXPECT_EQ(nameAt(g, {10, 14.000001}), "grass");
}

TEST(LevelGround, CarStraddlingTwoRegionsGetsTwoSurfaces) {
    const LevelGround g(loadLevelFile(dataFile("paint_order.json")));
    auto surfacesUnder = [&](Vec2 c, double heading) {
        std::vector<std::string> names;
        for (Vec2 w : wheels(c, heading)) names.push_back(nameAt(g, w));
        return names;
    };
    // Nose over the square's east edge: front wheels on grass, rear on asphalt.
    EXPECT_EQ(surfacesUnder({100, 50}, 0), (std::vector<std::string>{"grass", "grass", "asphalt", "asphalt"}));
    // Along the south edge: left wheels on asphalt, right wheels on grass.
    EXPECT_EQ(surfacesUnder({50, 0}, 0), (std::vector<std::string>{"asphalt", "grass", "asphalt", "grass"}));
    // Diagonally across the ice circle's rim, facing out of it.
    const Vec2 rim = Vec2{100, 100} + directionFromDegrees(45) * 20;
    const auto names = surfacesUnder(rim, 45);
    EXPECT_EQ(names[0], "grass");
    EXPECT_EQ(names[3], "ice");
    EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), 2u);
}

TEST(LevelGround, SlopeCarriesGradeAndDownhill) {
    const LevelGround g(loadLevelFile(dataFile("issue_example.json")));
    const GroundSample s = g.sample({20, 30});  // the sloped asphalt strip
    EXPECT_EQ(s.surface->name, "asphalt");
    EXPECT_EQ(s.region, 3);
    EXPECT_NEAR(s.grade_rad, 6.0 * 3.14159265358979 / 180.0, 1e-12);
    EXPECT_EQ(s.downhill, (Vec2{0, -1}));  // 270°: south
    EXPECT_EQ(g.sample({100, 6}).grade_rad, 0.0);
    EXPECT_EQ(g.sample({100, 6}).surface->name, "asphalt");
    EXPECT_EQ(g.sample({200, 100}).surface->name, "snow");  // default
    // The level's added surface is what a sample points at.
    const int slush = 11;
    EXPECT_EQ(g.surfaces()[slush].name, "slush");
}

TEST(LevelGround, EmptyLevelAndOddPointsGiveTheDefault) {
    const LevelGround g(levelWith({}, "ice"));
    EXPECT_EQ(nameAt(g, {0, 0}), "ice");
    EXPECT_EQ(nameAt(g, {-1e9, 3e9}), "ice");
    const LevelGround h(loadLevelFile(dataFile("paint_order.json")));
    EXPECT_EQ(nameAt(h, {std::nan(""), 10}), "grass");
    EXPECT_EQ(nameAt(h, {1e300, -1e300}), "grass");
}

TEST(LevelGround, BadIndicesAreRejected) {
    LevelDef level = levelWith({});
    level.default_surface = 99;
    EXPECT_THROW(LevelGround{level}, std::invalid_argument);
    LevelDef bad = levelWith({});
    bad.regions.push_back(region(bad, "ice", circle({0, 0}, 1)));
    bad.regions[0].surface = -1;
    EXPECT_THROW(LevelGround{bad}, std::invalid_argument);
}

namespace {

// A star-shaped (often concave) polygon round c with n points.
LevelShape randomStar(std::mt19937& rng, Vec2 c, double size, int n) {
    std::uniform_real_distribution<double> radius(0.3 * size, size);
    std::vector<Vec2> pts;
    for (int i = 0; i < n; ++i) {
        const double a = 2.0 * 3.14159265358979 * i / n;
        pts.push_back(c + Vec2{std::cos(a), std::sin(a)} * radius(rng));
    }
    return polygon(pts);
}

LevelDef randomLevel(unsigned seed, int n, double extent) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> pos(0.0, extent), size(2.0, 30.0), angle(-180.0, 180.0);
    std::uniform_int_distribution<int> kind(0, 2), corners(3, 12);
    LevelDef level = levelWith({});
    std::uniform_int_distribution<int> surface(0, static_cast<int>(level.surfaces.size()) - 1);
    for (int i = 0; i < n; ++i) {
        LevelRegion r;
        r.surface = surface(rng);
        const Vec2 c{pos(rng), pos(rng)};
        switch (kind(rng)) {
            case 0: r.shape = randomStar(rng, c, size(rng), corners(rng)); break;
            case 1: r.shape = circle(c, size(rng)); break;
            default: r.shape = rect(c, {size(rng), size(rng)}, angle(rng)); break;
        }
        level.regions.push_back(r);
    }
    validateLevel(level, "random");
    return level;
}

}  // namespace

TEST(LevelGround, GridAgreesWithTopDownScanOnRandomLevels) {
    for (unsigned seed : {1u, 2u, 3u}) {
        for (int n : {1, 10, 300}) {
            const LevelDef level = randomLevel(seed, n, 200.0);
            const LevelGround g(level);
            std::mt19937 rng(seed * 7919u);
            std::uniform_real_distribution<double> pos(-20.0, 220.0);
            for (int k = 0; k < 20000; ++k) {
                const Vec2 p{pos(rng), pos(rng)};
                const GroundSample a = g.sample(p), b = g.sampleWithoutIndex(p);
                ASSERT_EQ(a.region, b.region) << "seed " << seed << " n " << n << " at " << p.x << ", " << p.y;
                ASSERT_EQ(a.surface, b.surface);
            }
            // Exactly on every corner and edge midpoint, where rounding would show.
            for (const LevelRegion& r : level.regions) {
                const std::vector<Vec2> outline = shapeOutline(r.shape);
                for (std::size_t i = 0; i < outline.size(); ++i) {
                    const Vec2 mid = (outline[i] + outline[(i + 1) % outline.size()]) * 0.5;
                    for (Vec2 p : {outline[i], mid})
                        ASSERT_EQ(g.sample(p).region, g.sampleWithoutIndex(p).region) << p.x << ", " << p.y;
                }
                if (r.shape.kind == ShapeKind::Circle)
                    for (int d = 0; d < 360; d += 15) {
                        const Vec2 p = r.shape.center + directionFromDegrees(d) * r.shape.radius;
                        ASSERT_EQ(g.sample(p).region, g.sampleWithoutIndex(p).region);
                    }
            }
        }
    }
}

TEST(LevelGround, GridListsStayShort) {
    // At a density where regions overlap a few deep, most cells need no test.
    const LevelDef level = randomLevel(5, 2000, 800.0);
    const LevelGround g(level);
    const auto stats = g.gridStats();
    const double cells = static_cast<double>(stats.columns) * stats.rows;
    EXPECT_GT(static_cast<double>(stats.direct_cells) / cells, 0.5);
    EXPECT_LT(static_cast<double>(stats.listed_entries) / cells, 2.0);
}
