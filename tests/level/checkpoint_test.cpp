// Checkpoints: the crossing test and the tracker's order and laps.
#include <gtest/gtest.h>

#include <cmath>

#include "traction/level_checkpoints.hpp"

using namespace traction;

TEST(LevelCheckpoints, CrossingTest) {
    const Vec2 a{0, 0}, b{0, 10};  // a gate on the y axis
    EXPECT_TRUE(crossesSegment({-1, 5}, {1, 5}, a, b));
    EXPECT_TRUE(crossesSegment({1, 5}, {-1, 5}, a, b));     // either direction
    EXPECT_FALSE(crossesSegment({-2, 5}, {-1, 5}, a, b));   // short of it
    EXPECT_FALSE(crossesSegment({-1, 11}, {1, 11}, a, b));  // beyond its end
    EXPECT_TRUE(crossesSegment({-1, 9}, {1, 11}, a, b));    // through it near the end, at (0, 10)
    EXPECT_FALSE(crossesSegment({-1, 5}, {-1, 5}, a, b));   // not moving
    EXPECT_FALSE(crossesSegment({0, -5}, {0, -1}, a, b));   // along its line
}

TEST(LevelCheckpoints, StoppingOnTheLineCountsOnce) {
    const Vec2 a{0, 0}, b{0, 10};
    EXPECT_TRUE(crossesSegment({-1, 5}, {0, 5}, a, b));  // ends on it: crossed
    EXPECT_FALSE(crossesSegment({0, 5}, {1, 5}, a, b));  // leaves it: not again
    EXPECT_FALSE(crossesSegment({0, 5}, {0, 5}, a, b));
}

namespace {

// A square track 100 m on a side round (0, 0)..(100, 100), gates across each side.
std::vector<LevelCheckpoint> squareGates() {
    return {{{50, -10}, {50, 10}}, {{90, 50}, {110, 50}}, {{50, 90}, {50, 110}}, {{-10, 50}, {10, 50}}};
}

// One lap of the square, counter-clockwise from (0, 0), in 1 m steps.
std::vector<Vec2> lapPath() {
    std::vector<Vec2> path;
    const Vec2 corners[] = {{0, 0}, {100, 0}, {100, 100}, {0, 100}};
    for (int side = 0; side < 4; ++side) {
        const Vec2 from = corners[side], to = corners[(side + 1) % 4];
        for (int k = 0; k < 100; ++k) path.push_back(from + (to - from) * (k / 100.0));
    }
    return path;
}

}  // namespace

TEST(LevelCheckpoints, TrackerReportsInOrderAndCountsLaps) {
    CheckpointTracker t(squareGates());
    std::vector<Vec2> path = lapPath();
    const std::vector<Vec2> lap = path;
    path.insert(path.end(), lap.begin(), lap.end());
    path.push_back({0, 0});
    std::vector<CheckpointEvent> events;
    for (std::size_t i = 1; i < path.size(); ++i)
        if (auto e = t.update(path[i - 1], path[i])) events.push_back(*e);
    ASSERT_EQ(events.size(), 8u);
    for (std::size_t i = 0; i < events.size(); ++i) {
        EXPECT_EQ(events[i].checkpoint, static_cast<int>(i % 4));
        EXPECT_EQ(events[i].lap_completed, i % 4 == 3);
        EXPECT_EQ(events[i].laps, static_cast<int>((i + 1) / 4));
    }
    EXPECT_EQ(t.lapsCompleted(), 2);
    EXPECT_EQ(t.nextCheckpoint(), 0);
    t.reset();
    EXPECT_EQ(t.lapsCompleted(), 0);
}

TEST(LevelCheckpoints, OutOfOrderCrossingsAreIgnored) {
    CheckpointTracker t(squareGates());
    // Through gate 1 first: nothing, gate 0 is next.
    EXPECT_FALSE(t.update({95, 49}, {95, 51}).has_value());
    EXPECT_EQ(t.nextCheckpoint(), 0);
    // Gate 0, then gate 0 again backwards: only the first counts.
    auto e = t.update({49, 0}, {51, 0});
    ASSERT_TRUE(e.has_value());
    EXPECT_EQ(e->checkpoint, 0);
    EXPECT_FALSE(t.update({51, 0}, {49, 0}).has_value());
    EXPECT_EQ(t.nextCheckpoint(), 1);
    // Gate 2 skipped ahead: ignored.
    EXPECT_FALSE(t.update({50, 95}, {50, 105}).has_value());
    EXPECT_EQ(t.nextCheckpoint(), 1);
}

TEST(LevelCheckpoints, SingleGateIsALapEachTime) {
    CheckpointTracker t(std::vector<LevelCheckpoint>{{{0, -5}, {0, 5}}});
    for (int lap = 1; lap <= 3; ++lap) {
        EXPECT_FALSE(t.update({1, 0}, {2, 0}).has_value());
        auto e = t.update({-1, 0}, {1, 0});
        ASSERT_TRUE(e.has_value());
        EXPECT_TRUE(e->lap_completed);
        EXPECT_EQ(e->laps, lap);
    }
}

TEST(LevelCheckpoints, NoCheckpointsNoEvents) {
    CheckpointTracker t(std::vector<LevelCheckpoint>{});
    EXPECT_FALSE(t.update({0, 0}, {100, 100}).has_value());
}
