// The limits of docs/limits.md, each at its edge: the generated reproducers
// (a 100,000-point polygon, 10,000 cars), the world extent, the float gap
// between wall points, prop sizes and masses, counts, replay limits.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <regex>
#include <string>

#include "../time_budget.hpp"
#include "load_errors.hpp"
#include "traction/level_ground.hpp"
#include "traction/level_io.hpp"
#include "traction/limits.hpp"
#include "traction/replay.hpp"

using namespace traction;

namespace {

using test::levelError;

// A 100 m walled square with a spawn in the middle, plus `members`.
std::string level(const std::string& members) {
    return R"({"format": "traction-level", "version": 1,
               "walls": [{"points": [[0, 0], [100, 0], [100, 100], [0, 100]], "loop": true}],
               "spawns": [{"position": [50, 50]}])" +
           (members.empty() ? "" : ", " + members) + "}";
}

std::string replay(const std::string& cars, const std::string& ticks = "60", const std::string& hz = "60") {
    return R"({"format": "traction-replay", "version": 1, "level": "city", "tick_hz": )" + hz +
           R"(, "ticks": )" + ticks + R"(, "cars": )" + cars + "}";
}

std::string replayError(const std::string& text, const ReplayLimits& limits = {}) {
    return test::loadErrorOf([&] { loadReplayText(text, "r.json", "", limits); });
}

}  // namespace

TEST(Limits, HundredThousandPointPolygonLoadsInSeconds) {
    // The audit's generated reproducer: one circular region of 100,000 points
    // took 27-36 s to validate (every pair of edges).
    std::string points;
    const int n = 100000;
    char buf[64];
    for (int i = 0; i < n; ++i) {
        const double a = 2.0 * 3.14159265358979323846 * i / n;
        std::snprintf(buf, sizeof buf, "%s[%.9f, %.9f]", i ? ", " : "", 50.0 + 40.0 * std::cos(a),
                      50.0 + 40.0 * std::sin(a));
        points += buf;
    }
    const auto t0 = std::chrono::steady_clock::now();
    const LevelDef lv = loadLevelText(level(R"("regions": [{"surface": "ice", "polygon": [)" + points + "]}]"), "big.json");
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(lv.regions.at(0).shape.points.size(), 100000u);
    EXPECT_LT(s, test::timeBudget(10.0));
    // One point more than a polygon may have.
    points += ", [50, 50.5]";
    EXPECT_EQ(levelError(level(R"("regions": [{"surface": "ice", "polygon": [)" + points + "]}]")),
              "bad.json: /regions/0/polygon: has 100001 points; a polygon may have at most 100000");
}

TEST(Limits, TenThousandCarsAreRefusedAtOnce) {
    // The other generated reproducer: 10,000 cars on one spawn took 4 GB and
    // then crashed in Box2D's allocator.
    std::string cars = "[";
    for (int i = 0; i < 10000; ++i) cars += std::string(i ? ", " : "") + R"({"vehicle": "buggy"})";
    cars += "]";
    const auto t0 = std::chrono::steady_clock::now();
    EXPECT_EQ(replayError(replay(cars)),
              "r.json: /cars: has 10000 cars; a replay may have at most 256 (traction run --max-cars raises it)");
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), test::timeBudget(5.0));
    // A caller with a reason raises the limit.
    ReplayLimits more;
    more.max_cars = 3;
    EXPECT_NO_THROW(loadReplayText(replay(R"([{"vehicle": "buggy"}, {"vehicle": "buggy", "spawn": 1}, {"vehicle": "buggy", "spawn": 2}])"), "r.json", "", more));
    more.max_cars = 2;
    EXPECT_EQ(replayError(replay(R"([{"vehicle": "buggy"}, {"vehicle": "buggy"}, {"vehicle": "buggy"}])"), more),
              "r.json: /cars: has 3 cars; a replay may have at most 2 (traction run --max-cars raises it)");
}

TEST(Limits, TicksAndTickRate) {
    EXPECT_EQ(replayError(replay(R"([{"vehicle": "buggy"}])", "216001")),
              "r.json: /ticks: 216001 ticks at 60 Hz is 3600.016666666667 s; a replay may run at most 3600 s "
              "(216000 ticks; traction run --max-seconds raises it)");
    EXPECT_NO_THROW(loadReplayText(replay(R"([{"vehicle": "buggy"}])", "216000"), "r.json", ""));
    EXPECT_EQ(replayError(replay(R"([{"vehicle": "buggy"}])", "18446744073709551615")),
              // Read as a double, never wrapped (2^64 - 1 rounds to 2^64).
              "r.json: /ticks: 1.8446744073709552e+19 ticks at 60 Hz is 3.0744573456182586e+17 s; a replay may run at "
              "most 3600 s (216000 ticks; traction run --max-seconds raises it)");
    EXPECT_EQ(replayError(replay(R"([{"vehicle": "buggy"}])", "60", "2000.5")),
              "r.json: /tick_hz: must be within [30, 2000], got 2000.5");
}

TEST(Limits, WorldExtent) {
    EXPECT_EQ(levelError(level(R"("checkpoints": [{"a": [10, 10], "b": [10, 10001]}])")),
              "bad.json: /checkpoints/0/b/1: must be within [-10000, 10000], got 10001");
    EXPECT_EQ(levelError(level(R"("regions": [{"surface": "ice", "circle": {"center": [-1e7, 0], "radius": 1}}])")),
              "bad.json: /regions/0/circle/center/0: must be within [-10000, 10000], got -10000000");
    EXPECT_EQ(levelError(level(R"("regions": [{"surface": "ice", "circle": {"center": [0, 0], "radius": 1e300}}])")),
              "bad.json: /regions/0/circle/radius: must be <= 20000, got 1e+300");
    EXPECT_EQ(levelError(level(R"("obstacles": [{"rect": {"center": [20, 20], "size": [1, 1], "angle_deg": 1e30}}])")),
              "bad.json: /obstacles/0/rect/angle_deg: must be within [-360, 360], got 1e+30");
}

TEST(Limits, WallPointsApartInFloats) {
    // 9000.0005 and 9000.0106 are 0.0101 m apart as doubles, but floats step
    // by 0.00098 m there and make them 9000.00098 and 9000.01074: 0.0098 m,
    // closer than Box2D's chains take.
    EXPECT_EQ(levelError(R"({"format": "traction-level", "version": 1, "spawns": [{"position": [50, 50]}],
                             "walls": [{"points": [[9000.0005, 5], [9000.0106, 5], [9000.5, 5]]}]})"),
              "bad.json: /walls/0/points/1: is within 0.01 m of the point before it [9000.0005, 5] in Box2D's floats");
    EXPECT_NO_THROW(loadLevelText(R"({"format": "traction-level", "version": 1, "spawns": [{"position": [50, 50]}],
                                      "walls": [{"points": [[9000.0005, 5], [9000.0116, 5]]}]})", "ok.json"));
}

TEST(Limits, PropSizesAndMasses) {
    EXPECT_EQ(levelError(level(R"("obstacles": [{"circle": {"center": [20, 20], "radius": 0.01}, "mass": 5}])")),
              "bad.json: /obstacles/0/circle/radius: must be within [0.05, 20000], got 0.01");
    EXPECT_EQ(levelError(level(R"("obstacles": [{"circle": {"center": [20, 20], "radius": 0.3}, "mass": 1e-30}])")),
              "bad.json: /obstacles/0/mass: a dynamic prop (mass > 0) must weigh within [0.1, 100000] kg, got 1e-30");
    EXPECT_EQ(levelError(level(R"("obstacles": [{"circle": {"center": [20, 20], "radius": 0.3}, "mass": 1e300}])")),
              "bad.json: /obstacles/0/mass: a dynamic prop (mass > 0) must weigh within [0.1, 100000] kg, got 1e+300");
    EXPECT_EQ(levelError(level(R"("obstacles": [{"circle": {"center": [20, 20], "radius": 0.3}, "friction": 1e30}])")),
              "bad.json: /obstacles/0/friction: must be within [0, 10], got 1e+30");
    EXPECT_NO_THROW(loadLevelText(level(R"("obstacles": [{"circle": {"center": [20, 20], "radius": 0.05}, "mass": 0.1}])"), "ok.json"));
}

TEST(Limits, Counts) {
    std::string spawns = R"("spawns": [)";
    for (int i = 0; i < 257; ++i) spawns += std::string(i ? ", " : "") + R"({"position": [50, 50]})";
    spawns += "]";
    EXPECT_EQ(levelError(R"({"format": "traction-level", "version": 1, )" + spawns + "}"),
              "bad.json: /spawns: has 257 spawns; a level may have at most 256");
}

namespace {

// A circle of n points round (50, 50), as a region's JSON.
std::string circleRegion(int n, double radius) {
    std::string points;
    char buf[64];
    for (int i = 0; i < n; ++i) {
        const double a = 2.0 * 3.14159265358979323846 * i / n;
        std::snprintf(buf, sizeof buf, "%s[%.9f, %.9f]", i ? ", " : "", 50.0 + radius * std::cos(a),
                      50.0 + radius * std::sin(a));
        points += buf;
    }
    return R"({"surface": "ice", "polygon": [)" + points + "]}";
}

}  // namespace

TEST(Limits, OneSurfaceSampleTestsAtMost200000Points) {
    // The per-tick budget of the ground (issue 24): where regions' outlines
    // share a cell of the ground's grid, a wheel there tests them all, every
    // tick. Two 100,000-point circles on top of each other are the limit.
    const LevelDef two = loadLevelText(
        level(R"("regions": [)" + circleRegion(100000, 40.0) + ", " + circleRegion(100000, 40.01) + "]"), "two.json");
    EXPECT_EQ(LevelGround(two).gridStats().max_sample_points, limits::kMaxSamplePoints);
    // Three of 70,000 are 210,000 in the cells their outlines share.
    const std::string three = level(R"("regions": [)" + circleRegion(70000, 40.0) + ", " +
                                    circleRegion(70000, 40.01) + ", " + circleRegion(70000, 40.02) + "]");
    const auto t0 = std::chrono::steady_clock::now();
    const std::string error = levelError(three);
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), test::timeBudget(10.0));
    const std::regex expected(
        R"(bad\.json: /regions/[0-2]: overlaps other regions where one surface sample \(a wheel, each tick\) )"
        R"(would test 210000 polygon points, near \[[0-9.]+, [0-9.]+\]; a level may make one sample test at most )"
        R"(200000 \(simplify or split the regions that overlap there\))");
    EXPECT_TRUE(std::regex_match(error, expected)) << error;
}
