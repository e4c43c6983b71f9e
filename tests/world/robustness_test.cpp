// Construction, collisions, walls, many vehicles and random input: the world
// keeps finite state and its mass bookkeeping.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "drive_helpers.hpp"

using namespace traction;
using namespace traction::test;

namespace {
bool finite(const VehicleState& s) {
    bool ok = std::isfinite(s.position.x) && std::isfinite(s.position.y) &&
              std::isfinite(s.velocity.x) && std::isfinite(s.velocity.y) &&
              std::isfinite(s.heading_rad) && std::isfinite(s.yaw_rate) &&
              std::isfinite(s.engine_rpm) && std::isfinite(s.local_accel.x);
    for (const auto& t : s.tyres)
        ok = ok && std::isfinite(t.load_n) && std::isfinite(t.force_n.x) &&
             std::isfinite(t.force_n.y) && std::isfinite(t.spin_rad_s) &&
             std::isfinite(t.slip_angle_rad);
    return ok;
}
}  // namespace

TEST(World, SpawnPoseAndRestState) {
    World w(uniform("asphalt"));
    const VehicleId id = w.addVehicle(bundled("buggy"), Pose{{10.0, 5.0}, physics::degToRad(90.0)});
    const VehicleState& s = w.state(id);
    EXPECT_NEAR(s.position.x, 10.0, 1e-4);
    EXPECT_NEAR(s.position.y, 5.0, 1e-4);
    EXPECT_NEAR(s.heading_rad, physics::degToRad(90.0), 1e-6);
    // Front tyres ahead (+y when facing north), left tyres to the west.
    EXPECT_NEAR(s.tyres[kFrontLeft].position.y, 5.0 + 1.371, 1e-4);
    EXPECT_NEAR(s.tyres[kFrontLeft].position.x, 10.0 - 0.815, 1e-4);
    EXPECT_EQ(w.state(id).gear, 1);
}

TEST(World, LoadsSumToTheWeightAndShiftUnderBraking) {
    Drive d(uniform("asphalt"));
    d.hold({}, 0.2);
    double sum = 0.0;
    for (const auto& t : d.s().tyres) sum += t.load_n;
    EXPECT_NEAR(sum, 2200.0 * 9.81, 1.0);
    ASSERT_TRUE(d.reach(80.0));
    DriverInput in;
    in.brake = 1.0;
    d.hold(in, 0.5);
    EXPECT_GT(d.s().tyres[kFrontLeft].load_n, d.s().tyres[kRearLeft].load_n + 1500.0);
}

TEST(World, SteeringRampsAndReturns) {
    Drive d(uniform("asphalt"));
    DriverInput in;
    in.steer = 1.0;  // full right
    d.hold(in, 0.1);
    EXPECT_LT(d.s().steer_rad, 0.0);
    EXPECT_GT(d.s().steer_rad, -physics::degToRad(15.0));  // still ramping (60°/s)
    d.hold(in, 0.5);
    EXPECT_NEAR(d.s().steer_rad, -physics::degToRad(15.0), 1e-9);
    d.hold({}, 0.5);
    EXPECT_NEAR(d.s().steer_rad, 0.0, 1e-9);
}

TEST(World, InputsAreClampedAndNaNIsIgnored) {
    Drive d(uniform("asphalt"));
    DriverInput in;
    in.throttle = 7.0;
    in.steer = -3.0;
    in.brake = std::nan("");
    d.input(in);
    EXPECT_EQ(d.world.input(d.id).throttle, 1.0);
    EXPECT_EQ(d.world.input(d.id).steer, -1.0);
    EXPECT_EQ(d.world.input(d.id).brake, 0.0);
}

TEST(World, TwoVehiclesThatCollideBothSurvive) {
    World w(uniform("asphalt"));
    auto buggy = bundled("buggy");
    const VehicleId a = w.addVehicle(buggy, Pose{{0.0, 0.0}, 0.0});
    const VehicleId b = w.addVehicle(buggy, Pose{{40.0, 0.3}, physics::kPi});
    DriverInput full;
    full.throttle = 1.0;
    w.setInput(a, full);
    w.setInput(b, full);
    double closest = 1e9;
    for (int i = 0; i < 60 * 6; ++i) {
        w.step();
        closest = std::min(closest, (w.state(a).position - w.state(b).position).length());
        ASSERT_TRUE(finite(w.state(a)));
        ASSERT_TRUE(finite(w.state(b)));
    }
    EXPECT_GT(closest, 3.5);   // the chassis collided instead of passing through
    EXPECT_LT(closest, 6.0);   // they did meet
}

TEST(World, VehicleDrivenIntoAWallStops) {
    World w(uniform("asphalt"));
    w.addWall({{30.0, -20.0}, {30.0, 20.0}}, false);
    const VehicleId id = w.addVehicle(bundled("buggy"), Pose{{0.0, 0.0}, 0.0});
    DriverInput full;
    full.throttle = 1.0;
    w.setInput(id, full);
    for (int i = 0; i < 60 * 8; ++i) w.step();
    EXPECT_LT(w.state(id).position.x, 30.0 - 2.0);  // the front bumper stays behind the wall
    EXPECT_LT(w.state(id).speed_mps, 2.0);
    EXPECT_TRUE(finite(w.state(id)));
}

TEST(World, RandomInputsKeepEveryStateFinite) {
    World w(uniform("snow"));
    w.addWall({{-60, -60}, {60, -60}, {60, 60}, {-60, 60}}, true);
    auto buggy = bundled("buggy");
    std::vector<VehicleId> ids;
    for (int i = 0; i < 4; ++i)
        ids.push_back(w.addVehicle(buggy, Pose{{-30.0 + 15.0 * i, 0.0}, 0.7 * i}));
    std::mt19937 rng(1234);
    std::uniform_real_distribution<double> u(-0.2, 1.2), s(-1.5, 1.5);
    for (int i = 0; i < 60 * 30; ++i) {
        if (i % 7 == 0)
            for (VehicleId id : ids) {
                DriverInput in;
                in.throttle = u(rng);
                in.brake = u(rng) > 0.8 ? 1.0 : 0.0;
                in.steer = s(rng);
                in.handbrake = u(rng) > 0.9 ? 1.0 : 0.0;
                in.reverse = u(rng) > 0.85;
                w.setInput(id, in);
            }
        w.step();
        for (VehicleId id : ids) ASSERT_TRUE(finite(w.state(id))) << "tick " << i;
    }
}

TEST(World, AddAndRemoveVehicles) {
    World w(uniform("asphalt"));
    auto buggy = bundled("buggy");
    const VehicleId a = w.addVehicle(buggy, Pose{});
    const VehicleId b = w.addVehicle(buggy, Pose{{10, 0}, 0});
    EXPECT_NE(a, b);
    EXPECT_EQ(w.vehicles().size(), 2u);
    EXPECT_TRUE(w.removeVehicle(a));
    EXPECT_FALSE(w.removeVehicle(a));
    EXPECT_THROW(w.state(a), std::out_of_range);
    w.step();
    EXPECT_EQ(w.vehicles(), std::vector<VehicleId>{b});
}

TEST(World, ADefinitionBuiltInCodeIsChecked) {
    World w(uniform("asphalt"));
    auto def = std::make_shared<VehicleDef>(loadVehicle("buggy"));
    def->transmission.gears.clear();
    try {
        w.addVehicle(def, Pose{});
        FAIL();
    } catch (const LoadError& e) {
        EXPECT_EQ(std::string(e.what()), "vehicle \"buggy\": /transmission/gears: needs at least one forward gear");
    }
    def->transmission.gears = {3.0};
    def->tyres.mass_kg = 600.0;
    EXPECT_THROW(w.addVehicle(def, Pose{}), LoadError);
    EXPECT_TRUE(w.vehicles().empty());
}

TEST(World, BadConfigIsRejected) {
    EXPECT_THROW(World(uniform("asphalt"), WorldConfig{0.0}), std::invalid_argument);
    EXPECT_THROW(World(uniform("asphalt"), WorldConfig{20.0}), std::invalid_argument);  // Box2D's 2 m/step cap
    EXPECT_THROW(World(uniform("asphalt"), WorldConfig{5000.0}), std::invalid_argument);
    EXPECT_THROW(World(std::shared_ptr<const Ground>()), std::invalid_argument);
    EXPECT_THROW(World(std::shared_ptr<const LevelDef>()), std::invalid_argument);
}
