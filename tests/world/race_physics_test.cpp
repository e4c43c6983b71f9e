// Issue 20: physics that holds up in a race. Cars that meet at any closing
// speed collide (no pass-through at 60 Hz), and the same kind of outcome at
// 60 and 240 Hz.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "drive_helpers.hpp"
#include "traction/level_io.hpp"

namespace traction {
namespace {

using physics::kmhToMps;
using physics::mpsToKmh;
using test::bundled;
using test::uniform;

struct HeadOn {
    bool collided = false;     ///< a car-car contact event was reported
    bool swapped = false;      ///< A ended ahead of B along x: they passed through
    double speed_after_kmh = 0.0;  ///< the faster car's speed 1 s after the meeting point
    double energy_kept = 0.0;  ///< translational kinetic energy after / before
};

// Two cars head-on along x, `offset_m` apart sideways, each at `kmh`.
HeadOn headOn(const char* vehicle, double kmh, double offset_m, double hz) {
    World world(uniform("asphalt"), WorldConfig{hz});
    const double v = kmhToMps(kmh);
    // 1 s apart at the closing speed: they meet at x = 0 after 0.5 s.
    const auto a = world.addVehicle(bundled(vehicle), Pose{{-v * 0.5, 0.0}, 0.0});
    const auto b = world.addVehicle(bundled(vehicle), Pose{{v * 0.5, offset_m}, physics::kPi});
    world.resetVehicle(a, Pose{{-v * 0.5, 0.0}, 0.0}, Vec2{v, 0.0});
    world.resetVehicle(b, Pose{{v * 0.5, offset_m}, physics::kPi}, Vec2{-v, 0.0});
    const double mass = world.definition(a).body.mass_kg;
    const double e0 = 2.0 * 0.5 * mass * v * v;
    HeadOn out;
    const auto ticks = static_cast<int>(std::lround(1.5 * hz));
    for (int i = 0; i < ticks; ++i) {
        world.step();
        for (const ContactEvent& c : world.contacts())
            if (c.a.kind == BodyKind::Vehicle && c.b.kind == BodyKind::Vehicle) out.collided = true;
    }
    const VehicleState& sa = world.state(a);
    const VehicleState& sb = world.state(b);
    out.swapped = sa.position.x > sb.position.x;
    out.speed_after_kmh = mpsToKmh(std::max(sa.speed_mps, sb.speed_mps));
    out.energy_kept = 0.5 * mass * (sa.speed_mps * sa.speed_mps + sb.speed_mps * sb.speed_mps) / e0;
    return out;
}

TEST(CarToCar, HeadOnAtAnyClosingSpeedCollidesAt60Hz) {
    // The case: two Boxster S at 200 km/h each, 1.0 m apart sideways,
    // passed through each other at 60 Hz and drove on at 113 km/h.
    for (double kmh : {100.0, 150.0, 200.0, 300.0}) {
        for (double offset : {0.0, 1.0, 1.4}) {
            const HeadOn h = headOn("boxster_s", kmh, offset, 60.0);
            std::printf("boxster_s head-on %3.0f km/h each, offset %.1f m at 60 Hz: collided %d, swapped %d, "
                        "fastest after %.1f km/h, energy kept %.2f\n",
                        kmh, offset, h.collided, h.swapped, h.speed_after_kmh, h.energy_kept);
            EXPECT_TRUE(h.collided) << kmh << " km/h, offset " << offset;
            // Through each other: past each other with the speed kept. (A
            // glancing hit at 1.4 m turns both, and since issue 34 their
            // wheels, still spinning, may carry them past each other
            // slowly: 21-41 km/h of 200-300.)
            EXPECT_FALSE(h.swapped && h.speed_after_kmh > 0.5 * kmh) << kmh << " km/h, offset " << offset;
            // Equal masses meeting head-on: most of the energy goes (the chassis
            // restitution is 0.1); a pass-through keeps most of it.
            EXPECT_LT(h.energy_kept, 0.5) << kmh << " km/h, offset " << offset;
        }
    }
}

TEST(CarToCar, HeadOnGivesTheSameKindOfOutcomeAt60And240Hz) {
    for (double offset : {0.0, 1.0}) {
        const HeadOn slow = headOn("boxster_s", 200.0, offset, 60.0);
        const HeadOn fast = headOn("boxster_s", 200.0, offset, 240.0);
        std::printf("offset %.1f m: energy kept %.2f at 60 Hz, %.2f at 240 Hz; fastest after %.1f / %.1f km/h\n",
                    offset, slow.energy_kept, fast.energy_kept, slow.speed_after_kmh, fast.speed_after_kmh);
        EXPECT_EQ(slow.collided, fast.collided);
        EXPECT_EQ(slow.swapped, fast.swapped);
        EXPECT_NEAR(slow.energy_kept, fast.energy_kept, 0.15);
        EXPECT_NEAR(slow.speed_after_kmh, fast.speed_after_kmh, 25.0);
    }
}

TEST(CarToCar, AFastCarDoesNotPassThroughAThinWall) {
    // A wall 5 cm thick (a chain has no thickness at all) across the road: a
    // car at 300 km/h moves 1.39 m a tick at 60 Hz.
    World world(uniform("asphalt"), WorldConfig{60.0});
    const auto id = world.addVehicle(bundled("boxster_s"), Pose{{-30.0, 0.0}, 0.0});
    world.resetVehicle(id, Pose{{-30.0, 0.0}, 0.0}, Vec2{kmhToMps(300.0), 0.0});
    world.addStaticBox({0.0, 0.0}, {0.05, 20.0}, 0.0);
    for (int i = 0; i < 90; ++i) world.step();
    EXPECT_LT(world.state(id).position.x, 0.0);
}

// ---- mud you can drive out of -------------------------------------------------

TEST(Mud, EveryBundledCarLaunchesFromRestInMud) {
    // Mud's rolling resistance was 0.20 of the weight on all four wheels,
    // more than a driven axle pulls on it (about 0.17): the buggy crept 0.5 m
    // in 20 s, the Boxster S none. Now every car gets going at full throttle.
    for (const char* name : {"buggy", "buggy_v8", "boxster_s"}) {
        test::Drive d(uniform("mud"), name);
        DriverInput in;
        in.throttle = 1.0;
        d.hold(in, 10.0);
        const double x = d.s().position.x;
        std::printf("%s from rest in mud, full throttle: %.1f m in 10 s, %.1f km/h\n", name, x, d.kmh());
        EXPECT_GT(x, 30.0) << name;
        EXPECT_GT(d.kmh(), 15.0) << name;
        // And in reverse.
        test::Drive r(uniform("mud"), name);
        in.reverse = true;
        r.hold(in, 10.0);
        std::printf("%s from rest in mud, reverse: %.1f m in 10 s\n", name, -r.s().position.x);
        EXPECT_LT(r.s().position.x, -10.0) << name;
    }
}

TEST(Mud, ACarStoppedInOffroadsMudPitDrivesOut) {
    auto level = std::make_shared<const LevelDef>(loadLevel("offroad"));
    for (const char* name : {"buggy", "boxster_s"}) {
        World world(level);
        // At rest in the middle of "mud pit on the line" (radius 7 m), facing
        // along the line (west).
        const Vec2 centre{250.0, 235.0};
        const auto id = world.addVehicle(bundled(name), Pose{centre, physics::kPi});
        ASSERT_EQ(world.surfaceAt(centre).surface->name, "mud");
        DriverInput in;
        in.throttle = 1.0;
        world.setInput(id, in);
        double out_after = -1.0;
        for (int i = 0; i < 20 * 60 && out_after < 0.0; ++i) {
            world.step();
            if ((world.state(id).position - centre).length() > 9.0) out_after = static_cast<double>(world.tick()) / 60.0;
        }
        std::printf("%s out of offroad's mud pit after %.2f s\n", name, out_after);
        EXPECT_GT(out_after, 0.0) << name;
        EXPECT_LT(out_after, 8.0) << name;
    }
}

TEST(Mud, ACarStoppedAnywhereOnABundledLevelDrivesOn) {
    // At rest in the middle of every painted region of every bundled level
    // (mud, grass, gravel, snow, ice, powder, slush, puddles, slopes), in at
    // least one of four headings (a wall may stand ahead), full throttle or
    // a feathered 0.4 or 0.2 (the buggy has no traction control: on the snow
    // level's powder its wheels spin unless the throttle is barely open)
    // takes it more than 5 m in 10 s.
    for (const char* name : {"city", "offroad", "snow"}) {
        auto level = std::make_shared<const LevelDef>(loadLevel(name));
        World probe(level);
        for (std::size_t index = 0; index < level->regions.size(); ++index) {
            const LevelRegion& region = level->regions[index];
            const LevelShape& sh = region.shape;
            // A point of the region as painted (not under a later one), 3 m
            // clear of walls and obstacles: its centre, or for a polygon (a
            // ring round an infield has its vertex mean in the hole) a point
            // a little inside from a corner.
            std::vector<Vec2> candidates{sh.center};
            if (sh.kind == ShapeKind::Polygon) {
                Vec2 mean;
                for (const Vec2& p : sh.points) mean = mean + p * (1.0 / static_cast<double>(sh.points.size()));
                candidates = {mean};
                for (const Vec2& p : sh.points)
                    for (double t : {0.05, 0.15, 0.3}) candidates.push_back(p + (mean - p) * t);
            }
            bool found = false;
            Vec2 centre;
            for (const Vec2& c : candidates) {
                if (probe.surfaceAt(c).region != static_cast<int>(index) || !probe.bodiesNear(c, 3.0).empty()) continue;
                centre = c;
                found = true;
                break;
            }
            if (!found) continue;  // covered by later regions or hemmed in: nowhere to stand
            double best = 0.0;
            for (int k = 0; k < 12 && best <= 5.0; ++k) {
                World world(level);
                const auto id = world.addVehicle(bundled("buggy"), Pose{centre, 0.5 * physics::kPi * (k % 4)});
                DriverInput in;
                in.throttle = k < 4 ? 1.0 : (k < 8 ? 0.4 : 0.2);
                world.setInput(id, in);
                for (int i = 0; i < 10 * 60; ++i) world.step();
                best = std::max(best, (world.state(id).position - centre).length());
            }
            EXPECT_GT(best, 5.0) << name << ": " << region.name << " on "
                                 << level->surfaces[static_cast<std::size_t>(region.surface)].name;
        }
    }
}

// ---- slopes: load transfer from the ground forces ------------------------------

TEST(Slopes, LoadsAtRestFacingUpAFifteenDegreeSlope) {
    // Slope gravity acts at the centre of mass; the tyres hold the car at the
    // ground, h below it: the downhill (rear) axle carries m·g·sinθ·h/L more.
    for (double grade : {6.0, 15.0}) {
        test::Drive d(uniform("asphalt", grade, Vec2{-1.0, 0.0}), "buggy");  // facing +x: uphill
        DriverInput in;
        in.brake = 1.0;
        d.hold(in, 2.0);
        const auto& b = d.world.definition(d.id).body;
        const double th = physics::degToRad(grade);
        const double w = b.mass_kg * physics::kGravity;
        const double L = b.wheelbase();
        const double front = w * (b.cg_to_rear_axle_m * std::cos(th) - b.cg_height_m * std::sin(th)) / L;
        const double rear = w * (b.cg_to_front_axle_m * std::cos(th) + b.cg_height_m * std::sin(th)) / L;
        const auto& t = d.s().tyres;
        const double f = t[kFrontLeft].load_n + t[kFrontRight].load_n;
        const double r = t[kRearLeft].load_n + t[kRearRight].load_n;
        std::printf("buggy held facing up %.0f deg: front %.0f N (expected %.0f), rear %.0f N (expected %.0f)\n",
                    grade, f, front, r, rear);
        EXPECT_LT(d.s().speed_mps, 0.05);
        EXPECT_NEAR(f, front, 0.03 * front);
        EXPECT_NEAR(r, rear, 0.03 * rear);
    }
}

TEST(Slopes, LoadsWhileBrakingDownASlope) {
    // Facing and rolling downhill on 6°, braking: the ground's braking force
    // both decelerates the car and holds it against gravity, so the front
    // gains h·(m·a + m·g·sinθ)/L.
    const double grade = 6.0;
    test::Drive d(uniform("asphalt", grade, Vec2{1.0, 0.0}), "buggy");  // facing +x: downhill
    d.launchAt(60.0);
    DriverInput in;
    in.brake = 0.5;
    d.hold(in, 0.5);  // the filter settles
    const double v0 = d.s().speed_mps;
    d.hold(in, 0.5);
    const double decel = (v0 - d.s().speed_mps) / 0.5;
    const auto& b = d.world.definition(d.id).body;
    const double th = physics::degToRad(grade);
    const double m = b.mass_kg;
    const double L = b.wheelbase();
    const double ground = m * (decel + physics::kGravity * std::sin(th));
    // Drag decelerates too but is not a ground force (it acts near the
    // centre of mass's height): take it out, at the mean speed.
    const double v_mean = 0.5 * (v0 + d.s().speed_mps);
    const double drag = 0.5 * b.air_density_kg_m3 * b.drag_coefficient_front * b.frontal_area_m2 * v_mean * v_mean;
    const double front = (m * physics::kGravity * std::cos(th) * b.cg_to_rear_axle_m + b.cg_height_m * (ground - drag)) / L;
    const auto& t = d.s().tyres;
    const double f = t[kFrontLeft].load_n + t[kFrontRight].load_n;
    std::printf("buggy braking down 6 deg at %.1f m/s2: front %.0f N (expected %.0f)\n", decel, f, front);
    EXPECT_GT(decel, 2.0);
    EXPECT_NEAR(f, front, 0.03 * front);
}

// ---- the drivetrain: never on the limiter, never past it ------------------------

namespace {
// Full throttle at `steer` from `kmh` for `seconds`: the share of ticks the
// engine spends at the limiter (within 2 % of the redline) and its peak rpm.
struct LimiterUse {
    double share = 0.0;
    double peak_rpm = 0.0;
    double redline = 0.0;
    double end_kmh = 0.0;
};
LimiterUse cornerAtFullThrottle(const char* name, const char* surface, double kmh, double steer, double seconds,
                                double hz) {
    test::Drive d(uniform(surface), name, hz);
    d.launchAt(kmh);
    DriverInput in;
    in.throttle = 1.0;
    in.steer = steer;
    d.input(in);
    LimiterUse u;
    u.redline = d.world.definition(d.id).engine.redline_rpm;
    const auto n = static_cast<long>(std::lround(seconds * hz));
    long at_limit = 0;
    for (long i = 0; i < n; ++i) {
        d.world.step();
        at_limit += d.s().engine_rpm >= 0.98 * u.redline ? 1 : 0;
        u.peak_rpm = std::max(u.peak_rpm, d.s().engine_rpm);
    }
    u.share = static_cast<double>(at_limit) / static_cast<double>(n);
    u.end_kmh = d.kmh();
    return u;
}
}  // namespace

TEST(Drivetrain, FullThrottleAtHalfLockIsRarelyOnTheLimiter) {
    // The open differential spins the unloaded inner rear; the automatic
    // used to wait for the road speed to reach its shift point and sat on
    // the limiter 100 % of the time, the car slowing from 88 to 76 km/h.
    for (double hz : {60.0, 240.0}) {
        const LimiterUse u = cornerAtFullThrottle("buggy", "asphalt", 88.0, 0.5, 8.0, hz);
        std::printf("buggy, full throttle at half lock from 88 km/h, %.0f Hz: %.1f %% of ticks at the limiter, "
                    "peak %.0f rpm, %.1f km/h after 8 s\n",
                    hz, 100.0 * u.share, u.peak_rpm, u.end_kmh);
        EXPECT_LE(u.share, 0.10) << hz;
        EXPECT_LE(u.peak_rpm, 1.01 * u.redline) << hz;
    }
}

TEST(Drivetrain, RpmStaysWithinOnePercentOfTheRedlineAtEveryTickRate) {
    // Where it overshot by up to 2.3 % at 60 Hz: the V8's power-on drift
    // (full throttle at full lock from 60 km/h after a handbrake flick) and
    // the buggy spinning its wheels in mud; and a launch on ice.
    struct Case {
        const char* vehicle;
        const char* surface;
        double kmh, steer, handbrake_s;
    };
    for (const Case& c : {Case{"buggy_v8", "asphalt", 60.0, -1.0, 0.3}, Case{"buggy", "mud", 0.0, 0.0, 0.0},
                          Case{"buggy", "ice", 0.0, 0.0, 0.0}, Case{"buggy_v8", "wet_asphalt", 40.0, 1.0, 0.3}}) {
        for (double hz : {60.0, 120.0, 240.0, 480.0}) {
            test::Drive d(uniform(c.surface), c.vehicle, hz);
            if (c.kmh > 0.0) d.launchAt(c.kmh);
            const double redline = d.world.definition(d.id).engine.redline_rpm;
            DriverInput in;
            in.throttle = 1.0;
            in.steer = c.steer;
            in.handbrake = c.handbrake_s > 0.0 ? 1.0 : 0.0;
            double peak = 0.0;
            const auto flick = static_cast<long>(std::lround(c.handbrake_s * hz));
            const auto n = static_cast<long>(std::lround(8.0 * hz));
            for (long i = 0; i < n; ++i) {
                if (i == flick) in.handbrake = 0.0;
                d.input(in);
                d.world.step();
                peak = std::max(peak, d.s().engine_rpm);
            }
            EXPECT_LE(peak, 1.01 * redline) << c.vehicle << " on " << c.surface << " at " << hz << " Hz";
            if (hz == 60.0 || peak > 1.01 * redline)
                std::printf("%s on %s at %.0f Hz: peak %.0f rpm (%.2f %% over the redline)\n", c.vehicle,
                            c.surface, hz, peak, 100.0 * (peak / redline - 1.0));
        }
    }
}

TEST(Drivetrain, ReverseIsLimitedByItsRatioAndItsRevLimit) {
    // It reached 72 km/h (the redline through 3.2 x 4.06); reverse's rev
    // limit is half the redline.
    test::Drive d(uniform("asphalt"), "buggy");
    DriverInput in;
    in.throttle = 1.0;
    in.reverse = true;
    d.hold(in, 20.0);
    const auto& t = d.world.definition(d.id).transmission;
    const double limit = d.world.definition(d.id).engine.redline_rpm * t.reverse_limit_share;
    const double expected = physics::mpsToKmh(limit * 2.0 * physics::kPi / 60.0 / (t.reverse_ratio * t.final_drive) *
                                              d.world.definition(d.id).tyres.radius_m);
    std::printf("buggy in reverse: %.1f km/h (the rev limit gives %.1f)\n", d.kmh(), expected);
    EXPECT_LT(d.s().local_velocity.x, 0.0);
    EXPECT_NEAR(d.kmh(), expected, 0.03 * expected);
    EXPECT_LE(d.s().engine_rpm, 1.01 * limit);
}

// ---- differentials, drive split, brakes, arcade data ------------------------------

namespace {
std::shared_ptr<VehicleDef> buggyWith(DifferentialType type, double locking = 0.0) {
    auto v = std::make_shared<VehicleDef>(loadVehicle("buggy"));
    v->differential.type = type;
    v->differential.locking_ratio = locking;
    return v;
}
// Left wheels on ice, right on asphalt (the car at the origin facing +x).
std::shared_ptr<const Ground> splitSides() {
    return std::make_shared<HalfPlaneGround>(Vec2{0.0, 0.0}, Vec2{0.0, 1.0}, builtinSurface("ice"),
                                             builtinSurface("asphalt"));
}
}  // namespace

TEST(Differentials, OnSplitMuALimitedSlipOrLockedAxlePullsAwayWhereAnOpenOneSpins) {
    // An open differential gives the wheel on ice as much torque as it can
    // take, and the one on asphalt no more: the car crawls. (After 1.5 s:
    // later the one-sided thrust of a locked axle yaws the car onto the ice
    // unless its driver counter-steers, as it would a real one.)
    double dist[3] = {};
    const DifferentialType types[3] = {DifferentialType::Open, DifferentialType::LimitedSlip,
                                       DifferentialType::Locked};
    for (int k = 0; k < 3; ++k) {
        test::Drive d(splitSides(), buggyWith(types[k], 0.5));
        DriverInput in;
        in.throttle = 1.0;
        d.hold(in, 1.5);
        dist[k] = d.kmh();
        std::printf("split mu launch, %s differential: %.2f m in 1.5 s, %.1f km/h\n", toString(types[k]),
                    d.s().position.x, d.kmh());
    }
    // Speeds after 1.5 s (the open one's asphalt wheel still gets half the
    // torque in this model: docs/physics.md, what is open).
    EXPECT_GT(dist[1], 1.25 * dist[0]);
    EXPECT_GT(dist[2], dist[1] * 0.95);
}

TEST(Differentials, ALimitedSlipKeepsTheInnerWheelFromSpinningOutOfACorner) {
    double inner_slip[2] = {};
    for (int k = 0; k < 2; ++k) {
        test::Drive d(uniform("asphalt"), buggyWith(k == 0 ? DifferentialType::Open : DifferentialType::LimitedSlip, 0.6));
        d.launchAt(30.0);
        DriverInput in;
        in.throttle = 1.0;
        in.steer = -1.0;  // full left: the left rear is the inner
        double worst = 0.0;
        for (int i = 0; i < 120; ++i) {
            d.input(in);
            d.world.step();
            const TyreState& t = d.s().tyres[kRearLeft];
            worst = std::max(worst, t.spin_rad_s * 0.38 - d.s().local_velocity.x);
        }
        inner_slip[k] = worst;
    }
    std::printf("inner rear slip out of a full-lock corner at full throttle: open %.1f m/s, limited slip %.1f m/s\n",
                inner_slip[0], inner_slip[1]);
    EXPECT_LT(inner_slip[1], inner_slip[0]);
}

TEST(Differentials, AllWheelDriveSplitsTheDriveByItsFrontShare) {
    auto v = std::make_shared<VehicleDef>(loadVehicle("buggy"));
    v->drive = DriveLayout::All;
    v->differential.front_share = 0.3;
    // The drive's share: the forces under throttle less those coasting at the
    // same speed (rolling resistance and engine braking out).
    double front[2] = {}, rear[2] = {};
    for (int k = 0; k < 2; ++k) {
        test::Drive d(uniform("asphalt"), v);
        d.launchAt(40.0);
        DriverInput in;
        in.throttle = k == 0 ? 0.3 : 0.0;
        d.hold(in, 0.2);
        const auto& t = d.s().tyres;
        front[k] = t[kFrontLeft].force_n.x + t[kFrontRight].force_n.x;
        rear[k] = t[kRearLeft].force_n.x + t[kRearRight].force_n.x;
    }
    const double f = front[0] - front[1], r = rear[0] - rear[1];
    std::printf("all-wheel drive, front share 0.3: front %.0f N, rear %.0f N of drive\n", f, r);
    EXPECT_NEAR(f / (f + r), 0.3, 0.03);
}

TEST(Brakes, AFixedBiasGivesTheFrontItsShare) {
    auto v = std::make_shared<VehicleDef>(loadVehicle("buggy"));
    v->brakes.front_bias = 0.7;
    test::Drive d(uniform("asphalt"), v);
    d.launchAt(60.0);
    DriverInput in;
    in.brake = 0.3;
    d.hold(in, 0.3);
    const auto& t = d.s().tyres;
    const double front = t[kFrontLeft].force_n.x + t[kFrontRight].force_n.x;
    const double rear = t[kRearLeft].force_n.x + t[kRearRight].force_n.x;
    std::printf("brake bias 0.7: front %.0f N, rear %.0f N\n", front, rear);
    EXPECT_NEAR(front / (front + rear), 0.7, 0.03);
}

TEST(Brakes, AbsSelectLowBrakesTheRearAxleAtItsLowerGrip) {
    // Left wheels on ice, right on asphalt, from 80 km/h with ABS. Select-low:
    // both rear wheels get what the one on ice can take, so the rear keeps its
    // lateral grip and the car can be held straight with the steering (as
    // UN ECE R13's split-mu test lets the driver do).
    auto v = std::make_shared<VehicleDef>(loadVehicle("buggy"));
    v->assists.abs = true;
    test::Drive d(splitSides(), v);
    d.launchAt(80.0);
    DriverInput in;
    in.brake = 1.0;
    d.hold(in, 0.25);
    const auto& t = d.s().tyres;
    ASSERT_EQ(t[kRearLeft].surface->name, "ice");
    ASSERT_EQ(t[kRearRight].surface->name, "asphalt");
    std::printf("split mu with ABS, rear brake forces: ice side %.0f N, asphalt side %.0f N; front %.0f / %.0f N\n",
                t[kRearLeft].force_n.x, t[kRearRight].force_n.x, t[kFrontLeft].force_n.x, t[kFrontRight].force_n.x);
    EXPECT_NEAR(t[kRearRight].force_n.x, t[kRearLeft].force_n.x, 0.1 * std::fabs(t[kRearLeft].force_n.x) + 50.0);
    // A driver counter-steering against the heading stops it straight.
    double worst = 0.0;
    while (d.s().speed_mps > 0.3 && d.time() < 30.0) {
        in.steer = std::clamp(3.0 * d.s().heading_rad, -1.0, 1.0);
        d.input(in);
        d.world.step();
        worst = std::max(worst, std::fabs(physics::radToDeg(d.s().heading_rad)));
    }
    std::printf("split mu stop from 80 km/h with ABS, driver holding the heading: at most %.1f deg off, %.1f m\n",
                worst, d.s().position.x);
    EXPECT_LT(worst, 10.0);
}

TEST(ArcadeData, GripScaleScalesWhatTheGroundGives) {
    auto v = std::make_shared<VehicleDef>(loadVehicle("buggy"));
    test::Drive plain(uniform("ice"), "buggy");
    plain.launchAt(50.0);
    const double x1 = plain.stoppingDistance();
    v->tyres.grip_scale = 2.0;
    test::Drive grippy(uniform("ice"), v);
    grippy.launchAt(50.0);
    const double x2 = grippy.stoppingDistance();
    std::printf("stop from 50 km/h on ice: %.1f m, with grip_scale 2: %.1f m\n", x1, x2);
    EXPECT_NEAR(x2 / x1, 0.5, 0.05);
}

TEST(ArcadeData, SpeedSensitiveSteeringHalvesTheLockAtItsSpeed) {
    auto v = std::make_shared<VehicleDef>(loadVehicle("buggy"));
    v->steering.lock_halved_at_kmh = 100.0;
    test::Drive d(uniform("asphalt"), v);
    d.launchAt(100.0);
    DriverInput in;
    in.steer = -1.0;
    d.hold(in, 0.3);  // 15 deg at 60 deg/s: 0.25 s to the (halved) lock
    const double steer = physics::radToDeg(d.s().steer_rad);
    std::printf("full left at %.0f km/h with the lock halved at 100 km/h: %.2f deg\n", d.kmh(), steer);
    const double expected = 15.0 / (1.0 + d.kmh() / 100.0);
    EXPECT_NEAR(steer, expected, 0.6);
}

// ---- the drift car: arcade handling as data ----------------------------------

namespace {
// Into a left-hand drift from `kmh`: a flick (full left and the handbrake
// for 0.3 s), then full throttle steering `steer` into the corner. Returns
// the longest time the body slip stays between 20 and 40 degrees, s.
double driftHold(const std::shared_ptr<const VehicleDef>& car, double kmh, double steer, double seconds,
                 double hz = 60.0, bool print = false) {
    test::Drive d(uniform("asphalt"), car, hz);
    d.launchAt(kmh);
    DriverInput in;
    in.steer = -1.0;
    in.handbrake = 1.0;
    in.throttle = 1.0;
    d.hold(in, 0.3);
    in.handbrake = 0.0;
    in.steer = steer;
    d.input(in);
    double run = 0.0, best = 0.0;
    const auto n = static_cast<long>(std::lround(seconds * hz));
    for (long i = 0; i < n; ++i) {
        d.world.step();
        const Vec2 v = d.s().local_velocity;
        const double slip = std::fabs(physics::radToDeg(std::atan2(v.y, v.x)));
        run = slip >= 20.0 && slip <= 40.0 && d.s().speed_mps > 5.0 ? run + d.world.dt() : 0.0;
        best = std::max(best, run);
        if (print && i % static_cast<long>(hz / 2) == 0)
            std::printf("  t %.1f s: slip %.1f deg, %.1f km/h, yaw %.2f rad/s, gear %d, %.0f rpm, steer %.1f deg\n",
                        d.time(), slip, d.kmh(), d.s().yaw_rate, d.s().gear, d.s().engine_rpm,
                        physics::radToDeg(d.s().steer_rad));
    }
    return best;
}
}  // namespace

TEST(DriftCar, HoldsADriftOnAsphaltUnderThrottle) {
    auto drift = bundled("drift");
    const double held = driftHold(drift, 70.0, -0.8, 8.0, 60.0, true);
    std::printf("drift car: body slip held within 20-40 deg for %.1f s of 8\n", held);
    EXPECT_GE(held, 5.0);
    // The same at 240 Hz.
    const double fast = driftHold(drift, 70.0, -0.8, 8.0, 240.0);
    std::printf("drift car at 240 Hz: %.1f s\n", fast);
    EXPECT_GE(fast, 5.0);
}

TEST(StabilityControl, CatchesAHandbrakeFlickThatSpinsTheCarWithout) {
    // A lift-off and handbrake flick at 90 km/h, then the wheel straight:
    // without stability control the V8 buggy spins; with it the body slip
    // stays far smaller.
    double peak[2] = {};
    for (int k = 0; k < 2; ++k) {
        auto v = std::make_shared<VehicleDef>(loadVehicle("buggy_v8"));
        v->assists.stability_control = k == 1;
        test::Drive d(uniform("asphalt"), v);
        d.launchAt(90.0);
        DriverInput in;
        in.steer = -1.0;
        in.handbrake = 1.0;
        d.hold(in, 0.4);
        in.handbrake = 0.0;
        in.steer = 0.0;
        in.throttle = 0.5;
        d.input(in);
        for (int i = 0; i < 180; ++i) {
            d.world.step();
            const Vec2 lv = d.s().local_velocity;
            if (d.s().speed_mps > 3.0) peak[k] = std::max(peak[k], std::fabs(physics::radToDeg(std::atan2(lv.y, lv.x))));
        }
    }
    std::printf("handbrake flick at 90 km/h: peak body slip %.0f deg without stability control, %.0f deg with\n",
                peak[0], peak[1]);
    EXPECT_LT(peak[1], 0.6 * peak[0]);
}

TEST(DriftCar, TheThesisCarsHaveNoneOfItsAssists) {
    for (const char* name : {"buggy", "buggy_v8", "boxster_s"}) {
        const VehicleDef v = loadVehicle(name);
        EXPECT_EQ(v.assists.counter_steer, 0.0) << name;
        EXPECT_EQ(v.assists.drift_assist, 0.0) << name;
        EXPECT_FALSE(v.assists.stability_control) << name;
        EXPECT_EQ(v.tyres.grip_scale, 1.0) << name;
        EXPECT_EQ(v.differential.type, DifferentialType::Open) << name;
    }
    // Without its assists the drift car does not hold the slide this way.
    auto bare = std::make_shared<VehicleDef>(loadVehicle("drift"));
    bare->assists.counter_steer = 0.0;
    bare->assists.drift_assist = 0.0;
    const double held = driftHold(bare, 70.0, -0.8, 8.0);
    std::printf("drift car without its assists: %.1f s within 20-40 deg\n", held);
    EXPECT_LT(held, 5.0);
}

}  // namespace
}  // namespace traction

namespace traction {
namespace {

// The slipstream in the World: a car 6 m behind another, both coasting from
// 120 km/h on asphalt, keeps more speed than the one in front (less drag) and
// than a car alone; beside the leader (5 m to the side) it gets nothing.
double coastBehind(double behind_m, double side_m, bool leader) {
    World world(test::uniform("asphalt"), WorldConfig{60.0});
    const double v = physics::kmhToMps(120.0);
    const auto def = test::bundled("buggy");  // (held: a reference into a temporary dangles)
    if (leader) {
        const auto l = world.addVehicle(test::bundled("buggy"), Pose{{0.0, 0.0}, 0.0});
        world.resetVehicle(l, Pose{{0.0, 0.0}, 0.0}, Vec2{v, 0.0});
    }
    const Vec2 at{-(behind_m + def->body.length_m), side_m};
    const auto f = world.addVehicle(test::bundled("buggy"), Pose{at, 0.0});
    world.resetVehicle(f, Pose{at, 0.0}, Vec2{v, 0.0});
    for (int i = 0; i < 180; ++i) world.step();
    return world.state(f).speed_mps;
}

}  // namespace

TEST(Slipstream, ACarInAnothersWakeKeepsMoreSpeed) {
    const double alone = coastBehind(6.0, 0.0, false);
    const double behind = coastBehind(6.0, 0.0, true);
    const double beside = coastBehind(6.0, 5.0, true);
    std::printf("coasting 3 s from 120 km/h: alone %.3f m/s, 6 m behind %.3f, 6 m behind and 5 m aside %.3f\n", alone,
                behind, beside);
    EXPECT_GT(behind, alone + 0.2);
    EXPECT_NEAR(beside, alone, 1e-5);
    // No wake in the data: no slipstream.
    World world(test::uniform("asphalt"), WorldConfig{60.0});
    auto still = std::make_shared<VehicleDef>(*test::bundled("buggy"));
    still->body.wake_length_m = 0.0;
    const double v = physics::kmhToMps(120.0);
    const auto l = world.addVehicle(still, Pose{{0.0, 0.0}, 0.0});
    const auto f = world.addVehicle(test::bundled("buggy"), Pose{{-10.8, 0.0}, 0.0});
    world.resetVehicle(l, Pose{{0.0, 0.0}, 0.0}, Vec2{v, 0.0});
    world.resetVehicle(f, Pose{{-10.8, 0.0}, 0.0}, Vec2{v, 0.0});
    for (int i = 0; i < 180; ++i) world.step();
    EXPECT_NEAR(world.state(f).speed_mps, alone, 1e-5);  // (another body in the Box2D world: a float apart)
}

}  // namespace traction
