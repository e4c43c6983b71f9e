// The World calls a game embeds beyond driving (issue 11): contact and
// surface-change events, queries, game-side forces and resets, runtime
// surfaces and definitions, the stage hook, interpolation and rollback.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "drive_helpers.hpp"
#include "traction/level_io.hpp"
#include "traction/physics/constants.hpp"
#include "traction/world.hpp"

namespace traction {
namespace {

using test::bundled;
using test::uniform;

// A walled 100 m square: mud east of x = 20, a barrel (a 20 kg prop) at
// (0, 20), spawns facing east and west.
const char* kArena = R"({
  "format": "traction-level", "version": 1, "name": "Arena",
  "default_surface": "asphalt",
  "regions": [{"name": "mud east", "surface": "mud", "polygon": [[20, -50], [50, -50], [50, 50], [20, 50]]}],
  "walls": [{"points": [[-50, -50], [50, -50], [50, 50], [-50, 50]], "loop": true}],
  "obstacles": [{"circle": {"center": [0, 20], "radius": 0.4}, "mass": 20}],
  "spawns": [{"position": [-30, 0], "heading_deg": 0}, {"position": [30, 0], "heading_deg": 180}]
})";

std::shared_ptr<const LevelDef> arena() {
    return std::make_shared<const LevelDef>(parseLevelText(kArena, "arena.json"));
}

void steps(World& w, int n) {
    for (int i = 0; i < n; ++i) w.step();
}

DriverInput throttle(double t, double steer = 0.0) {
    DriverInput in;
    in.throttle = t;
    in.steer = steer;
    return in;
}

TEST(Contacts, ACarHittingAWallIsOneEventWithItsSpeedAndNormal) {
    World w(arena());
    const VehicleId car = w.addVehicle(test::manualBuggy(), Pose{{-45.0, 0.0}, physics::kPi});
    w.resetVehicle(car, Pose{{-45.0, 0.0}, physics::kPi}, Vec2{-12.0, 0.0});
    w.setInput(car, test::coast());
    std::vector<ContactEvent> seen;
    for (int i = 0; i < 120; ++i) {
        w.step();
        for (const ContactEvent& e : w.contacts()) seen.push_back(e);
    }
    ASSERT_EQ(seen.size(), 1u) << "one impact, not one a tick while touching";
    const ContactEvent& e = seen[0];
    EXPECT_EQ(e.a.kind, BodyKind::Vehicle);
    EXPECT_EQ(e.a.id, car);
    EXPECT_EQ(e.b.kind, BodyKind::Wall);
    EXPECT_EQ(e.b.id, 0u);
    EXPECT_NEAR(e.point.x, -50.0, 0.2);
    EXPECT_NEAR(e.normal.x, -1.0, 1e-3) << "from the car towards the wall";
    EXPECT_NEAR(e.approach_speed_mps, 12.0, 1.0);  // coasting 3 m
    EXPECT_GT(e.impulse_ns, 1000.0);
    EXPECT_GT(e.tick, 0u);
}

TEST(Contacts, TwoCarsMeetingAreOneVehicleEvent) {
    World w(arena());
    const VehicleId a = w.addVehicle(test::manualBuggy(), Pose{{-6.0, 0.0}, 0.0});
    const VehicleId b = w.addVehicle(test::manualBuggy(), Pose{{6.0, 0.0}, physics::kPi});
    w.resetVehicle(a, Pose{{-6.0, 0.0}, 0.0}, Vec2{5.0, 0.0});
    w.resetVehicle(b, Pose{{6.0, 0.0}, physics::kPi}, Vec2{-5.0, 0.0});
    w.setInput(a, test::coast());
    w.setInput(b, test::coast());
    std::vector<ContactEvent> seen;
    for (int i = 0; i < 90; ++i) {
        w.step();
        for (const ContactEvent& e : w.contacts()) seen.push_back(e);
    }
    ASSERT_EQ(seen.size(), 1u);
    EXPECT_EQ(seen[0].a.kind, BodyKind::Vehicle);
    EXPECT_EQ(seen[0].b.kind, BodyKind::Vehicle);
    EXPECT_NE(seen[0].a.id, seen[0].b.id);
    EXPECT_NEAR(seen[0].approach_speed_mps, 10.0, 1.0);
    (void)a, (void)b;
}

TEST(Contacts, APropReportsTheCarThenTheWall) {
    World w(arena());
    const VehicleId car = w.addVehicle(bundled("buggy"), Pose{{0.0, 12.0}, physics::kPi / 2});
    w.resetVehicle(car, Pose{{0.0, 12.0}, physics::kPi / 2}, Vec2{0.0, 15.0});
    std::vector<ContactEvent> seen;
    for (int i = 0; i < 400; ++i) {
        w.step();
        for (const ContactEvent& e : w.contacts()) seen.push_back(e);
    }
    ASSERT_GE(seen.size(), 2u);
    EXPECT_EQ(seen[0].a.kind, BodyKind::Vehicle);
    EXPECT_EQ(seen[0].b.kind, BodyKind::Prop);
    bool prop_wall = false;
    for (const ContactEvent& e : seen)
        prop_wall = prop_wall || (e.a.kind == BodyKind::Prop && e.b.kind == BodyKind::Wall);
    EXPECT_TRUE(prop_wall) << "the barrel, knocked north, hits the north wall";
}

TEST(SurfaceEvents, FrontTyresThenRearOnToTheMud) {
    World w(arena());
    const VehicleId car = w.addVehicle(bundled("buggy"), Pose{{15.0, 0.0}, 0.0});
    w.resetVehicle(car, Pose{{15.0, 0.0}, 0.0}, Vec2{10.0, 0.0});
    std::vector<SurfaceEvent> seen;
    for (int i = 0; i < 60; ++i) {
        w.step();
        for (const SurfaceEvent& e : w.surfaceChanges()) seen.push_back(e);
    }
    ASSERT_EQ(seen.size(), 4u);
    for (const SurfaceEvent& e : seen) {
        EXPECT_EQ(e.vehicle, car);
        EXPECT_EQ(e.from->name, "asphalt");
        EXPECT_EQ(e.to->name, "mud");
        EXPECT_EQ(e.region_from, -1);
        EXPECT_EQ(e.region_to, 0);
    }
    EXPECT_LT(seen[0].tyre, 2);  // a front tyre first
    EXPECT_LT(seen[1].tyre, 2);
    EXPECT_GE(seen[2].tyre, 2);
    EXPECT_LT(seen[1].tick, seen[2].tick);
}

TEST(Queries, ARayMeetsTheWallTheCarAndNothing) {
    World w(arena());
    const VehicleId car = w.addVehicle(bundled("buggy"), Pose{{0.0, 0.0}, 0.0});
    const auto wall = w.rayCast({0.0, -30.0}, {0.0, -60.0});
    ASSERT_TRUE(wall);
    EXPECT_EQ(wall->body.kind, BodyKind::Wall);
    EXPECT_NEAR(wall->point.y, -50.0, 1e-4);
    EXPECT_NEAR(wall->normal.y, 1.0, 1e-6) << "facing the ray";
    EXPECT_NEAR(wall->fraction, 20.0 / 30.0, 1e-5);
    const auto hit = w.rayCast({-20.0, 0.0}, {20.0, 0.0});
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->body, (BodyRef{BodyKind::Vehicle, car}));
    EXPECT_LT(hit->point.x, -1.0);  // the car's rear face, nearer than its centre
    EXPECT_FALSE(w.rayCast({-10.0, 10.0}, {10.0, 10.0}));
    EXPECT_THROW(w.rayCast({NAN, 0.0}, {1.0, 0.0}), std::invalid_argument);
}

TEST(Queries, CarsAndPropsInABoxAndNearAPoint) {
    World w(arena());
    const VehicleId a = w.addVehicle(bundled("buggy"), w.spawnPose(0));
    const VehicleId b = w.addVehicle(bundled("buggy"), w.spawnPose(1));
    EXPECT_EQ(w.bodiesIn(Aabb{{-40.0, -5.0}, {-20.0, 5.0}}), (std::vector<BodyRef>{{BodyKind::Vehicle, a}}));
    EXPECT_EQ(w.bodiesNear({0.0, 0.0}, 25.0), (std::vector<BodyRef>{{BodyKind::Prop, 0}}));
    EXPECT_EQ(w.bodiesNear({0.0, 0.0}, 40.0).size(), 3u);
    (void)b;
}

TEST(Queries, SurfaceAtFollowsSetSurfaceAndReset) {
    World w(arena());
    EXPECT_EQ(w.surfaceAt({30.0, 0.0}).surface->name, "mud");
    EXPECT_EQ(w.surfaceAt({0.0, 0.0}).region, -1);
    SurfaceDef wet = builtinSurface("wet_asphalt");
    w.setSurface("asphalt", wet);
    const GroundSample g = w.surfaceAt({0.0, 0.0});
    EXPECT_EQ(g.surface->name, "asphalt") << "the name stays";
    EXPECT_EQ(g.surface->adhesion, wet.adhesion);
    w.resetSurface("asphalt");
    EXPECT_EQ(w.surfaceAt({0.0, 0.0}).surface->adhesion, builtinSurface("asphalt").adhesion);
    try {
        w.setSurface("lava", wet);
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_EQ(std::string(e.what()), "World::setSurface: the level has no surface \"lava\"");
    }
    SurfaceDef bad = wet;
    bad.adhesion = -1.0;
    EXPECT_THROW(w.setSurface("asphalt", bad), std::invalid_argument);
    World plain(uniform("asphalt"));
    EXPECT_THROW(plain.setSurface("asphalt", wet), std::invalid_argument);
}

// Rain: the same stop from 20 m/s is longer once asphalt grips as wet asphalt.
double stopDistance(bool rain) {
    World w(arena());
    const VehicleId car = w.addVehicle(bundled("buggy"), Pose{{-45.0, 0.0}, 0.0});
    if (rain) w.setSurface("asphalt", builtinSurface("wet_asphalt"));
    w.resetVehicle(car, Pose{{-45.0, 0.0}, 0.0}, Vec2{20.0, 0.0});
    DriverInput in;
    in.brake = 1.0;
    w.setInput(car, in);
    for (int i = 0; i < 600 && w.state(car).speed_mps > 0.05; ++i) w.step();
    return w.state(car).position.x + 45.0;
}

TEST(RuntimeTuning, RainLengthensTheStop) {
    const double dry = stopDistance(false), wet = stopDistance(true);
    EXPECT_GT(dry, 15.0);
    EXPECT_GT(wet, 1.2 * dry);
}

TEST(Forces, AnImpulseGivesTheCarItsMomentum) {
    World w(uniform("ice"));
    const VehicleId car = w.addVehicle(bundled("buggy"), Pose{});
    const double m = w.definition(car).body.mass_kg;
    w.applyImpulse(car, Vec2{0.0, 5.0 * m});
    w.step();
    EXPECT_NEAR(w.state(car).velocity.y, 5.0, 0.25);
    EXPECT_NEAR(w.state(car).velocity.x, 0.0, 0.05);
    EXPECT_THROW(w.applyImpulse(car, Vec2{INFINITY, 0.0}), std::invalid_argument);
    EXPECT_THROW(w.applyImpulse(car, Vec2{2e7, 0.0}), std::invalid_argument);
}

TEST(Forces, AForceAtTheNoseTurnsTheCarForOneTick) {
    World w(uniform("ice"));
    const VehicleId car = w.addVehicle(bundled("buggy"), Pose{});
    // Leftward at the nose: the car yaws left (counter-clockwise).
    w.applyForce(car, Vec2{0.0, 20000.0}, Vec2{2.0, 0.0});
    w.step();
    const double yaw = w.state(car).yaw_rate;
    EXPECT_GT(yaw, 0.05);
    w.step();
    EXPECT_NEAR(w.state(car).yaw_rate, yaw, 0.3 * yaw) << "for that tick only: no more push";
}

TEST(Resets, AResetWithAVelocityRollsOn) {
    World w(uniform("asphalt"));
    const VehicleId car = w.addVehicle(bundled("buggy"), Pose{});
    w.resetVehicle(car, Pose{{10.0, 0.0}, physics::kPi / 2}, Vec2{0.0, 20.0}, 0.0);
    EXPECT_NEAR(w.state(car).velocity.y, 20.0, 1e-5);
    EXPECT_NEAR(w.state(car).tyres[0].spin_rad_s * w.definition(car).tyres.radius_m, 20.0, 1e-3);
    steps(w, 60);
    // Coasting: drag and rolling resistance only, not locked wheels.
    EXPECT_GT(w.state(car).speed_mps, 18.5);
    EXPECT_NEAR(w.state(car).position.x, 10.0, 0.05);
    EXPECT_THROW(w.resetVehicle(car, Pose{}, Vec2{600.0, 0.0}), std::invalid_argument);
}

TEST(Interpolation, BetweenThePreviousAndTheCurrentPose) {
    World w(uniform("asphalt"));
    const VehicleId car = w.addVehicle(bundled("buggy"), Pose{});
    w.resetVehicle(car, Pose{{0.0, 0.0}, physics::kPi - 0.01}, Vec2{-20.0, 0.0}, 3.0);
    EXPECT_EQ(w.interpolatedPose(car, 0.5).position, w.state(car).position) << "no step yet";
    w.step();
    const Pose before = w.previousPose(car), now{w.state(car).position, w.state(car).heading_rad};
    EXPECT_EQ(w.interpolatedPose(car, 0.0).position, before.position);
    EXPECT_EQ(w.interpolatedPose(car, 1.0).position, now.position);
    const Pose mid = w.interpolatedPose(car, 0.5);
    EXPECT_NEAR(mid.position.x, 0.5 * (before.position.x + now.position.x), 1e-12);
    // Across ±π the short way: half the turn of this tick, not half a circle.
    const double turn = std::remainder(now.heading_rad - before.heading_rad, 2.0 * physics::kPi);
    EXPECT_NEAR(std::fabs(turn), 3.0 / 60.0, 0.01);
    EXPECT_NEAR(mid.heading_rad, before.heading_rad + 0.5 * turn, 1e-12);
}

TEST(RuntimeTuning, AStrongerEngineOnALiveCar) {
    auto base = bundled("buggy");
    auto strong = std::make_shared<VehicleDef>(*base);
    for (auto& p : strong->engine.torque_curve) p.torque_nm *= 2.0;
    auto run = [&](bool tuned) {
        World w(uniform("asphalt"));
        const VehicleId car = w.addVehicle(base, Pose{});
        w.setInput(car, throttle(1.0));
        steps(w, 60);
        const Vec2 p = w.state(car).position;
        if (tuned) w.setVehicleDefinition(car, strong);
        EXPECT_EQ(w.state(car).position, p) << "not reset";
        steps(w, 60);
        return w.state(car).speed_mps;
    };
    EXPECT_GT(run(true), run(false) + 1.0);
}

TEST(RuntimeTuning, AHeavierLongerCarKeepsItsMotion) {
    World w(uniform("asphalt"));
    const VehicleId car = w.addVehicle(bundled("buggy"), Pose{});
    w.setInput(car, throttle(0.5, 0.3));
    steps(w, 90);
    const VehicleState before = w.state(car);
    auto heavy = std::make_shared<VehicleDef>(w.definition(car));
    heavy->body.mass_kg *= 1.5;
    heavy->body.cg_to_front_axle_m += 0.2;
    heavy->transmission.gears.resize(1);
    w.setVehicleDefinition(car, heavy);
    EXPECT_EQ(w.state(car).gear, before.gear);
    EXPECT_LE(w.definition(car).transmission.gears.size(), 1u);
    steps(w, 1);
    EXPECT_NEAR(w.state(car).speed_mps, before.speed_mps, 0.5);
    EXPECT_FALSE(w.held(car));
    steps(w, 120);
    EXPECT_FALSE(w.held(car));
    EXPECT_EQ(w.state(car).gear, 1);
    const VehicleState& s = w.state(car);
    const double wheelbase = (s.tyres[0].position - s.tyres[2].position).length();
    EXPECT_NEAR(wheelbase, heavy->body.wheelbase(), 0.02);
    auto bad = std::make_shared<VehicleDef>(*heavy);
    bad->body.mass_kg = NAN;
    EXPECT_THROW(w.setVehicleDefinition(car, bad), LoadError);
    EXPECT_EQ(w.definition(car).body.mass_kg, heavy->body.mass_kg);
}

TEST(StageHook, NoGripNoGo) {
    World w(uniform("asphalt"));
    const VehicleId car = w.addVehicle(bundled("buggy"), Pose{});
    int calls = 0;
    double torque = 0.0;
    w.setStageHook([&](VehicleId id, const VehicleState&, const DriverInput& in, StageControl& c) {
        ++calls;
        EXPECT_EQ(id, car);
        EXPECT_EQ(in.throttle, 1.0);
        torque = std::max(torque, c.drive_torque_nm);
        c.grip_scale.fill(0.0);
    });
    w.setInput(car, throttle(1.0));
    steps(w, 60);
    EXPECT_EQ(calls, 60);
    EXPECT_GT(torque, 100.0) << "the drivetrain's torque, for the hook to change";
    EXPECT_LT(w.state(car).speed_mps, 0.5);
    w.setStageHook(nullptr);
    steps(w, 60);
    EXPECT_EQ(calls, 60);
    EXPECT_GT(w.state(car).speed_mps, 3.0);
}

TEST(StageHook, ADeadEngineCoasts) {
    World w(uniform("asphalt"));
    const VehicleId car = w.addVehicle(bundled("buggy"), Pose{});
    w.setStageHook([](VehicleId, const VehicleState&, const DriverInput&, StageControl& c) { c.drive_torque_nm = 0.0; });
    w.setInput(car, throttle(1.0));
    steps(w, 60);
    EXPECT_LT(w.state(car).speed_mps, 0.1);
}

TEST(StageHook, ANonFiniteValueHoldsTheCar) {
    World w(uniform("asphalt"));
    const VehicleId a = w.addVehicle(bundled("buggy"), Pose{});
    const VehicleId b = w.addVehicle(bundled("buggy"), Pose{{0.0, 10.0}, 0.0});
    w.setStageHook([&](VehicleId id, const VehicleState&, const DriverInput&, StageControl& c) {
        if (id == a) c.brake_scale[1] = NAN;
    });
    w.setInput(a, throttle(1.0));
    w.setInput(b, throttle(1.0));
    w.step();
    EXPECT_TRUE(w.held(a));
    EXPECT_FALSE(w.held(b));
    ASSERT_EQ(w.events().size(), 1u);
    EXPECT_EQ(w.events()[0].kind, WorldEvent::Kind::Held);
    EXPECT_EQ(w.events()[0].vehicle, a);
    steps(w, 30);
    EXPECT_GT(w.state(b).speed_mps, 2.0);
}

// Rollback: three cars shoving against a wall and each other, a prop in the
// way; saved while contacts are active.
struct Scrum {
    World w{arena()};
    std::vector<VehicleId> cars;
    Scrum() {
        cars.push_back(w.addVehicle(bundled("buggy"), Pose{{-40.0, 0.0}, physics::kPi}));
        cars.push_back(w.addVehicle(bundled("buggy"), Pose{{-34.0, 0.5}, physics::kPi}));
        cars.push_back(w.addVehicle(bundled("buggy"), Pose{{-0.3, -12.0}, physics::kPi / 2}));
        for (VehicleId c : cars) w.setInput(c, throttle(1.0, 0.2));
        w.setInput(cars[2], throttle(1.0));
    }
    /// Steps n ticks; the hashes of each and the contacts seen.
    std::vector<std::uint64_t> run(int n, std::vector<ContactEvent>* contacts = nullptr) {
        std::vector<std::uint64_t> h;
        for (int i = 0; i < n; ++i) {
            if (i == 30) w.setInput(cars[1], throttle(0.7, -0.5));
            w.step();
            h.push_back(w.stateHash());
            if (contacts)
                for (const ContactEvent& e : w.contacts()) contacts->push_back(e);
        }
        return h;
    }
};

TEST(Rollback, RestoringAndSteppingGivesTheSameRunBitForBit) {
    Scrum s;
    std::vector<ContactEvent> before;
    s.run(150, &before);
    ASSERT_GE(before.size(), 2u) << "cars against the wall and each other at the save";
    EXPECT_LT(s.w.state(s.cars[0]).position.x, -47.0);
    const WorldSnapshot snap = s.w.saveState();
    EXPECT_EQ(snap.tick(), 150u);
    std::vector<ContactEvent> first_contacts;
    const auto first = s.run(200, &first_contacts);
    bool prop = false;
    for (const ContactEvent& e : first_contacts) prop = prop || e.b.kind == BodyKind::Prop;
    EXPECT_TRUE(prop) << "impacts happen after the save, the barrel among them";
    for (int again = 0; again < 2; ++again) {
        s.w.restoreState(snap);
        EXPECT_EQ(s.w.tick(), 150u);
        std::vector<ContactEvent> contacts;
        const auto second = s.run(200, &contacts);
        EXPECT_EQ(second, first);
        ASSERT_EQ(contacts.size(), first_contacts.size());
        for (std::size_t i = 0; i < contacts.size(); ++i) {
            EXPECT_EQ(contacts[i].tick, first_contacts[i].tick);
            EXPECT_EQ(contacts[i].a, first_contacts[i].a);
            EXPECT_EQ(contacts[i].b, first_contacts[i].b);
            EXPECT_EQ(contacts[i].impulse_ns, first_contacts[i].impulse_ns);
        }
    }
}

TEST(Rollback, TwoWorldsThatSaveAtTheSameTicksAgree) {
    Scrum a, b;
    a.run(100);
    b.run(100);
    a.w.saveState();
    b.w.saveState();
    EXPECT_EQ(a.run(100), b.run(100));
}

TEST(Rollback, VehiclesWallsAndSurfacesGoBackToTheSave) {
    World w(arena());
    const VehicleId a = w.addVehicle(bundled("buggy"), w.spawnPose(0));
    const VehicleId b = w.addVehicle(bundled("buggy"), w.spawnPose(1));
    w.setRecording(true);
    w.setInput(a, throttle(1.0));
    steps(w, 30);
    const WorldSnapshot snap = w.saveState();
    const std::uint64_t h = w.stateHash();
    const std::size_t tape = w.recordedInputs(a).size();
    w.removeVehicle(b);
    const VehicleId c = w.addVehicle(bundled("buggy"), Pose{{0.0, -20.0}, 0.0});
    w.addStaticBox({0.0, -30.0}, {2.0, 2.0}, 0.0);
    w.setSurface("asphalt", builtinSurface("ice"));
    w.setInput(a, throttle(0.0));
    steps(w, 30);
    w.restoreState(snap);
    EXPECT_EQ(w.stateHash(), h);
    EXPECT_EQ(w.vehicles(), (std::vector<VehicleId>{a, b}));
    EXPECT_THROW(w.state(c), std::out_of_range);
    EXPECT_FALSE(w.rayCast({0.0, -25.0}, {0.0, -35.0}).has_value()) << "the added box is gone";
    EXPECT_EQ(w.surfaceAt({0.0, 0.0}).surface->adhesion, builtinSurface("asphalt").adhesion);
    EXPECT_EQ(w.input(a).throttle, 1.0);
    EXPECT_EQ(w.recordedInputs(a).size(), tape);
    // The snapshot's next id comes back with it: c's id is handed out again.
    EXPECT_EQ(w.addVehicle(bundled("buggy"), Pose{{0.0, -20.0}, 0.0}), c);
}

TEST(Rollback, OnlyItsOwnWorldsSnapshots) {
    World w(arena()), other(arena());
    const WorldSnapshot snap = other.saveState();
    try {
        w.restoreState(snap);
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_EQ(std::string(e.what()), "World::restoreState: the snapshot is of another World");
    }
    EXPECT_THROW(w.restoreState(WorldSnapshot{}), std::invalid_argument);
}

TEST(Rollback, ANewContactAfterARestoreIsReportedButAContinuingOneIsNot) {
    World w(arena());
    const VehicleId car = w.addVehicle(bundled("buggy"), Pose{{47.0, 0.0}, 0.0});
    w.setInput(car, throttle(0.3));
    steps(w, 60);  // pressed against the east wall
    w.saveState();
    steps(w, 30);
    EXPECT_TRUE(w.contacts().empty());
    std::size_t seen = 0;
    w.setInput(car, throttle(0.0));
    w.resetVehicle(car, Pose{{40.0, 0.0}, 0.0}, Vec2{10.0, 0.0});
    for (int i = 0; i < 60; ++i) {
        w.step();
        seen += w.contacts().size();
    }
    EXPECT_EQ(seen, 1u);
}

}  // namespace
}  // namespace traction
