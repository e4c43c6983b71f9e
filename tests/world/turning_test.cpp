// Turning: the low-speed circle, the skid pad's limit, handbrake slides and
// split-μ braking.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "drive_helpers.hpp"
#include "traction/physics/turning.hpp"

using namespace traction;
using namespace traction::test;

namespace {

// Holds the speed near `target` with the throttle (a simple P controller),
// gentler on slippery ground as a driver would be (`grip`: μ_road / 0.85).
DriverInput cruise(const Drive& d, double target_mps, double steer, double grip = 1.0) {
    DriverInput in;
    in.steer = steer;
    in.throttle = std::clamp((0.15 + 0.3 * (target_mps - d.s().speed_mps)) * grip, 0.0, 1.0);
    return in;
}

// Asphalt for x < x0; beyond it ice on the left (y >= 0), asphalt on the right.
class SplitAhead final : public Ground {
public:
    explicit SplitAhead(double x0) : x0_(x0), asphalt_(builtinSurface("asphalt")), ice_(builtinSurface("ice")) {}
    GroundSample sample(Vec2 p) const override {
        GroundSample s;
        const bool ice = p.x >= x0_ && p.y >= 0.0;
        s.surface = ice ? &ice_ : &asphalt_;
        s.region = ice ? 1 : 0;
        return s;
    }

private:
    double x0_;
    SurfaceDef asphalt_, ice_;
};

}  // namespace

TEST(Turning, LowSpeedCircleHasRadiusWheelbaseOverSinDelta) {
    Drive d(uniform("asphalt"));
    // Full left lock (15°) at 3 m/s; measure the path's extent after settling.
    double min_x = 1e9, max_x = -1e9, min_y = 1e9, max_y = -1e9;
    for (int i = 0; i < 60 * 40; ++i) {
        d.input(cruise(d, 3.0, -1.0));
        d.world.step();
        if (d.time() < 15.0) continue;
        const Vec2 p = d.s().position;
        min_x = std::min(min_x, p.x), max_x = std::max(max_x, p.x);
        min_y = std::min(min_y, p.y), max_y = std::max(max_y, p.y);
    }
    const double radius = 0.25 * ((max_x - min_x) + (max_y - min_y));
    const double expected = physics::turnRadius(2.857, physics::degToRad(15.0));  // 11.04 m
    EXPECT_NEAR(radius, expected, 0.03 * expected);
    EXPECT_GT(d.s().yaw_rate, 0.0);  // left turn: counter-clockwise
    EXPECT_NEAR(d.s().yaw_rate, physics::lowSpeedYawRate(d.s().speed_mps, 2.857, physics::degToRad(15.0)),
                0.05 * d.s().yaw_rate);
}

class SkidPad : public ::testing::TestWithParam<const char*> {};

TEST_P(SkidPad, LateralAccelerationTopsOutNearTheBudget) {
    const char* surface = GetParam();
    Drive d(uniform(surface));
    // Full lock, speed rising slowly: the measured lateral acceleration
    // climbs to the tyres' limit, then the car slides wide.
    double best = 0.0, window = 0.0;
    int n = 0;
    for (int i = 0; i < 60 * 80; ++i) {
        d.input(cruise(d, 1.0 + 0.25 * d.time(), -1.0, builtinSurface(surface).adhesion / 0.85));
        d.world.step();
        window += std::fabs(d.s().local_accel.y);
        if (++n == 30) {  // half-second averages
            best = std::max(best, window / n);
            window = 0.0;
            n = 0;
        }
    }
    const double limit = 1.2 * builtinSurface(surface).adhesion * 9.81;
    RecordProperty("peak_lateral_mps2", std::to_string(best));
    std::printf("skid pad %s: peak %.2f m/s², budget %.2f\n", surface, best, limit);
    EXPECT_GT(best, 0.8 * limit) << surface;
    EXPECT_LT(best, 1.05 * limit) << surface;
}

INSTANTIATE_TEST_SUITE_P(Surfaces, SkidPad, ::testing::Values("asphalt", "ice"));

TEST(Turning, HandbrakeTurnMakesTheRearSlide) {
    Drive d(uniform("asphalt"));
    ASSERT_TRUE(d.reach(60.0));
    DriverInput in;
    in.steer = -0.6;
    in.handbrake = 1.0;
    double max_slip = 0.0;
    bool rear_slid = false;
    for (int i = 0; i < 60; ++i) {
        d.input(in);
        d.world.step();
        const auto& s = d.s();
        max_slip = std::max(max_slip, std::fabs(physics::bodySideSlip(s.local_velocity.x, s.local_velocity.y)));
        rear_slid = rear_slid || s.tyres[kRearLeft].sliding || s.tyres[kRearRight].sliding;
    }
    EXPECT_TRUE(rear_slid);
    EXPECT_GT(physics::radToDeg(max_slip), 10.0);  // the tail steps out
    // The same steering without the handbrake stays tidy.
    Drive calm(uniform("asphalt"));
    ASSERT_TRUE(calm.reach(60.0));
    in.handbrake = 0.0;
    double calm_slip = 0.0;
    for (int i = 0; i < 60; ++i) {
        calm.input(in);
        calm.world.step();
        const auto& s = calm.s();
        calm_slip = std::max(calm_slip, std::fabs(physics::bodySideSlip(s.local_velocity.x, s.local_velocity.y)));
    }
    EXPECT_LT(physics::radToDeg(calm_slip), 0.5 * physics::radToDeg(max_slip));
}

TEST(Turning, SplitMuBrakingYawsTowardTheGrip) {
    auto ground = std::make_shared<SplitAhead>(200.0);
    Drive d(ground);
    ASSERT_TRUE(d.reach(80.0));
    DriverInput cruise_in;
    cruise_in.throttle = 0.3;
    d.until(cruise_in, [&] { return d.s().position.x > 210.0; }, 30.0);
    ASSERT_EQ(d.s().tyres[kFrontLeft].surface->name, "ice");
    ASSERT_EQ(d.s().tyres[kFrontRight].surface->name, "asphalt");
    const double h0 = d.s().heading_rad;
    DriverInput brake;
    brake.brake = 1.0;
    d.until(brake, [&] { return d.s().speed_mps < 1.0; }, 30.0);
    // More braking force on the right pulls the nose right (clockwise).
    EXPECT_LT(physics::radToDeg(d.s().heading_rad - h0), -5.0);
}

TEST(Turning, ACompactCarDoesNotRingAtLowSpeed) {
    // A yaw inertia well below the box's (the stop-this-tick forces would
    // correct its yaw three times over): the yaw rate on a slow circle must
    // settle, not alternate tick by tick.
    auto def = std::make_shared<VehicleDef>(loadVehicle("buggy"));
    def->body.yaw_inertia_kgm2 = 1500.0;
    Drive d(uniform("asphalt"), def);
    double lo = 1e9, hi = -1e9;
    for (int i = 0; i < 60 * 20; ++i) {
        d.input(cruise(d, 1.8, -1.0));
        d.world.step();
        if (d.time() > 15.0) {
            lo = std::min(lo, d.s().yaw_rate);
            hi = std::max(hi, d.s().yaw_rate);
        }
    }
    EXPECT_GT(lo, 0.0);
    EXPECT_LT(hi - lo, 0.05 * hi);
}
