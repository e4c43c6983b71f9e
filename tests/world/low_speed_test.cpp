// Low speed: the thesis divides by the forward speed; we must not jitter or creep.
#include <gtest/gtest.h>

#include "drive_helpers.hpp"

using namespace traction;
using namespace traction::test;

TEST(LowSpeed, ParkedCarWithNoInputStaysPut) {
    for (const char* s : {"asphalt", "ice"}) {
        Drive d(uniform(s));
        d.hold({}, 10.0);
        EXPECT_LT(d.s().position.length(), 0.01) << s;
        EXPECT_LT(std::fabs(d.s().heading_rad), 1e-4) << s;
    }
}

TEST(LowSpeed, CarThatStoppedDoesNotCreepOrJitter) {
    Drive d(uniform("asphalt"));
    ASSERT_TRUE(d.reach(20.0));
    d.stoppingDistance();
    d.hold({}, 1.0);  // let it settle
    const Vec2 p = d.s().position;
    double max_speed = 0.0;
    for (int i = 0; i < 600; ++i) {
        d.world.step();
        max_speed = std::max(max_speed, d.s().speed_mps);
    }
    EXPECT_LT((d.s().position - p).length(), 0.01);
    EXPECT_LT(max_speed, 0.01);
}

TEST(LowSpeed, HandbrakeHoldsOnASlope) {
    // A 6° slope falling toward +x (along the car) and toward +y (across it).
    for (Vec2 downhill : {Vec2{1.0, 0.0}, Vec2{-1.0, 0.0}, Vec2{0.0, 1.0}}) {
        Drive d(uniform("asphalt", 6.0, downhill));
        DriverInput in;
        in.handbrake = 1.0;
        d.hold(in, 10.0);
        EXPECT_LT(d.s().position.length(), 0.01) << downhill.x << "," << downhill.y;
    }
}

TEST(LowSpeed, WithoutHandbrakeTheSlopeRollsTheCar) {
    Drive d(uniform("asphalt", 6.0, {1.0, 0.0}));
    d.hold({}, 5.0);
    EXPECT_GT(d.s().position.x, 5.0);  // rolls downhill along its wheels
    EXPECT_LT(std::fabs(d.s().position.y), 0.05);
}

TEST(LowSpeed, IceIsTooSlipperyToHoldASteepSlope) {
    // Budget 1.2·0.1 = 0.12 < tan 15° = 0.27: the car slides even braked.
    Drive d(uniform("ice", 15.0, {1.0, 0.0}));
    DriverInput in;
    in.brake = 1.0;
    d.hold(in, 5.0);
    EXPECT_GT(d.s().position.x, 1.0);
}
