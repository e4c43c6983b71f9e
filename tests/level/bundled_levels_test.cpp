// The three bundled levels: they load and validate, and their checkpoint loop
// is one the buggy can drive: the driving line keeps 7 m from every wall and
// obstacle (a track at least 14 m wide), its corners have a radius of at
// least 20 m, it crosses every checkpoint in order, each checkpoint spans the
// track from wall to wall, and the spawns sit on the line facing along it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <ostream>
#include <set>

#include "traction/level_checkpoints.hpp"
#include "traction/level_driving_line.hpp"
#include "traction/level_geometry.hpp"
#include "traction/level_ground.hpp"
#include "traction/level_io.hpp"

using namespace traction;

namespace {

constexpr double kHalfTrack = 7.0;        // m: tracks at least 14 m wide
constexpr double kMinCornerRadius = 20.0;  // m: the buggy turns in 11 m at full lock

struct Bundled {
    const char* name;
    std::vector<const char*> surfaces_on_line;  // must appear under the driving line
    bool has_slope;
};

// Names the parameter in test output and ctest names ("…/city # GetParam() = city").
void PrintTo(const Bundled& b, std::ostream* os) { *os << b.name; }

const std::vector<Bundled>& bundled() {
    static const std::vector<Bundled> levels = {
        {"city", {"asphalt", "concrete", "wet_asphalt", "wet_concrete"}, false},
        {"offroad", {"dirt", "gravel", "mud"}, true},
        {"snow", {"snow", "ice", "asphalt"}, false},
    };
    return levels;
}

double distanceToWalls(const LevelDef& l, Vec2 p) {
    double d = 1e300;
    for (const LevelWall& w : l.walls) {
        const std::size_t n = w.points.size();
        for (std::size_t i = 0; i + 1 < n + (w.loop ? 1 : 0); ++i)
            d = std::min(d, distanceToSegment(p, w.points[i], w.points[(i + 1) % n]));
    }
    return d;
}

int loopsAround(const LevelDef& l, Vec2 p) {
    int n = 0;
    for (const LevelWall& w : l.walls)
        if (w.loop && pointInPolygon(w.points, p)) ++n;
    return n;
}

// Index of the path point nearest p.
std::size_t nearest(const std::vector<Vec2>& path, Vec2 p) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < path.size(); ++i)
        if ((path[i] - p).length() < (path[best] - p).length()) best = i;
    return best;
}

class BundledLevel : public ::testing::TestWithParam<Bundled> {
protected:
    void SetUp() override { level = loadLevel(GetParam().name); }
    LevelDef level;
};

}  // namespace

TEST_P(BundledLevel, LoadsWithWallsSpawnsCheckpointsAndALine) {
    EXPECT_FALSE(level.name.empty());
    EXPECT_GE(level.spawns.size(), 2u);
    EXPECT_GE(level.checkpoints.size(), 4u);
    EXPECT_GE(level.driving_line.points.size(), 4u);
    int loops = 0;
    for (const LevelWall& w : level.walls) loops += w.loop ? 1 : 0;
    EXPECT_GE(loops, 2) << "an outer loop plus at least one interior block";
    // 200–400 m across.
    Aabb box;
    for (const LevelWall& w : level.walls)
        for (Vec2 p : w.points) box.add(p);
    for (double extent : {box.max.x - box.min.x, box.max.y - box.min.y}) {
        EXPECT_GE(extent, 200.0);
        EXPECT_LE(extent, 400.0);
    }
    bool sloped = false;
    for (const LevelRegion& r : level.regions) sloped = sloped || r.has_slope;
    EXPECT_EQ(sloped, GetParam().has_slope);
}

TEST_P(BundledLevel, DrivingLineLeavesRoomForTheBuggy) {
    EXPECT_GE(level.driving_line.corner_radius, kMinCornerRadius);
    double clearance = 1e300;
    for (Vec2 p : drivingLinePath(level.driving_line, 0.25)) {
        clearance = std::min(clearance, distanceToWalls(level, p));
        for (const LevelObstacle& o : level.obstacles) clearance = std::min(clearance, distanceToShape(o.shape, p));
        ASSERT_EQ(loopsAround(level, p) % 2, 1) << "line leaves the play area at " << p.x << ", " << p.y;
    }
    EXPECT_GE(clearance, kHalfTrack);
}

TEST_P(BundledLevel, FollowingTheLineFromTheGridCompletesALapInOrder) {
    const std::vector<Vec2> path = drivingLinePath(level.driving_line, 0.5);
    for (const LevelSpawn& spawn : level.spawns) {
        CheckpointTracker tracker(level.checkpoints);
        // From the spawn onto the line, then once round and a little more.
        const std::size_t start = nearest(path, spawn.position);
        std::vector<CheckpointEvent> events;
        Vec2 at = spawn.position;
        for (std::size_t k = 0; k <= path.size() + 20; ++k) {
            const Vec2 next = path[(start + k) % path.size()];
            if (auto e = tracker.update(at, next)) events.push_back(*e);
            at = next;
        }
        ASSERT_EQ(events.size(), level.checkpoints.size());
        for (std::size_t i = 0; i < events.size(); ++i) EXPECT_EQ(events[i].checkpoint, static_cast<int>(i));
        EXPECT_TRUE(events.back().lap_completed);
    }
}

TEST_P(BundledLevel, SpawnsSitOnTheLineFacingAlongIt) {
    const std::vector<Vec2> path = drivingLinePath(level.driving_line, 0.5);
    for (const LevelSpawn& spawn : level.spawns) {
        const std::size_t i = nearest(path, spawn.position);
        EXPECT_LE((path[i] - spawn.position).length(), kHalfTrack - 2.0);
        const Vec2 along = path[(i + 1) % path.size()] - path[i];
        const Vec2 facing = directionFromDegrees(spawn.heading_deg);
        EXPECT_GT(dot(facing, along) / along.length(), std::cos(15.0 * 3.14159265358979 / 180.0));
        // Clear of the first checkpoint and facing it: it is ahead, the finish (last) behind.
        const LevelCheckpoint& first = level.checkpoints.front();
        EXPECT_GT(dot((first.a + first.b) * 0.5 - spawn.position, facing), 0.0);
    }
}

TEST_P(BundledLevel, CheckpointsSpanTheTrackFromWallToWall) {
    const std::vector<Vec2> path = drivingLinePath(level.driving_line, 0.25);
    for (std::size_t c = 0; c < level.checkpoints.size(); ++c) {
        const LevelCheckpoint& cp = level.checkpoints[c];
        int crossings = 0;
        for (std::size_t i = 0; i < path.size(); ++i)
            if (crossesSegment(path[i], path[(i + 1) % path.size()], cp.a, cp.b)) ++crossings;
        EXPECT_EQ(crossings, 1) << "checkpoint " << c;
        EXPECT_GE((cp.b - cp.a).length(), 2.0 * kHalfTrack) << "checkpoint " << c;
        EXPECT_LE(distanceToWalls(level, cp.a), 1.0) << "checkpoint " << c << " end a";
        EXPECT_LE(distanceToWalls(level, cp.b), 1.0) << "checkpoint " << c << " end b";
    }
}

TEST_P(BundledLevel, SurfacesTheMapIsAbout) {
    const LevelGround ground(level);
    std::set<std::string> seen;
    for (Vec2 p : drivingLinePath(level.driving_line, 0.5)) seen.insert(ground.sample(p).surface->name);
    for (const char* s : GetParam().surfaces_on_line) EXPECT_TRUE(seen.count(s)) << s;
}

TEST_P(BundledLevel, ObstaclesAreInPlay) {
    for (std::size_t i = 0; i < level.obstacles.size(); ++i)
        EXPECT_EQ(loopsAround(level, level.obstacles[i].shape.center) % 2, 1) << "obstacle " << i;
}

TEST_P(BundledLevel, GridAgreesWithTopDownScan) {
    const LevelGround g(level);
    Aabb box;
    for (const LevelWall& w : level.walls)
        for (Vec2 p : w.points) box.add(p);
    for (double x = box.min.x - 5; x <= box.max.x + 5; x += 0.7)
        for (double y = box.min.y - 5; y <= box.max.y + 5; y += 0.7)
            ASSERT_EQ(g.sample({x, y}).region, g.sampleWithoutIndex({x, y}).region) << x << ", " << y;
}

INSTANTIATE_TEST_SUITE_P(Levels, BundledLevel, ::testing::ValuesIn(bundled()),
                         [](const ::testing::TestParamInfo<Bundled>& p) { return std::string(p.param.name); });
