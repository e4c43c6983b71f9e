// The lap overlay's rules without a window: which sample is the top speed and
// which the slowest corner, what counts as braking and sliding, the colours.
#include <gtest/gtest.h>

#include "lap_trace.hpp"

using namespace traction;
using namespace traction::editor;

namespace {
std::vector<LapSample> profile(const std::vector<double>& speeds) {
    std::vector<LapSample> out;
    for (std::size_t i = 0; i < speeds.size(); ++i) out.push_back({{static_cast<double>(i), 0.0}, speeds[i]});
    return out;
}
}  // namespace

TEST(LapTrace, TheSlowestCornerIsNotTheStartNorAGearChange) {
    // A standing start, a 1 m/s dip at a gear change, a corner down to 12 m/s,
    // the top speed of 30 m/s, a corner down to 15 m/s, the finish.
    const auto s = profile({0, 4, 8, 14, 16, 15, 18, 22, 16, 12, 17, 25, 30, 24, 15, 20, 26});
    const LapMarks m = lapMarks(s);
    EXPECT_EQ(m.top, 12);
    EXPECT_EQ(m.slowest, 9);
    // Speeding up all the way: no corner at all.
    EXPECT_EQ(lapMarks(profile({0, 5, 10, 15, 20, 25})).slowest, -1);
    EXPECT_EQ(lapMarks(profile({1, 2})).top, -1);
}

TEST(LapTrace, SamplesKeepBrakingAndSlidingAndThinTheRest) {
    VehicleState st;
    st.speed_mps = 20;
    DriverInput in;
    in.brake = 0.5;
    EXPECT_TRUE(lapSample(st, in).braking);
    EXPECT_FALSE(lapSample(st, in).sliding);
    st.tyres[2].slip_angle_rad = 0.2;
    EXPECT_TRUE(lapSample(st, {}).sliding);
    st.speed_mps = 1;  // at walking pace nothing slides
    EXPECT_FALSE(lapSample(st, {}).sliding);
    LapTrace t;
    addSample(t, {{0, 0}, 10});
    addSample(t, {{0.2, 0}, 10});         // too near: dropped
    addSample(t, {{0.3, 0}, 10, true});   // braking: kept
    addSample(t, {{0.9, 0}, 10});
    ASSERT_EQ(t.samples.size(), 3u);
    EXPECT_TRUE(t.samples[1].braking);
}

TEST(LapTrace, TheSpeedRampRunsBlueToRed) {
    EXPECT_EQ(speedColour(0, 30).rgb(), (Rgb{40, 90, 255}));
    EXPECT_EQ(speedColour(30, 30).rgb(), (Rgb{255, 40, 30}));
    EXPECT_EQ(speedColour(10, 30).rgb(), (Rgb{40, 220, 80}));
    EXPECT_EQ(speedColour(99, 30).rgb(), (Rgb{255, 40, 30}));  // clamped
}
