// The World API v2's finer contracts, each found by a review (issue 11):
// references that survive saving and retuning, contacts that continue across
// a rebuild (asleep too), one event per impact on a chain's corner, a changed
// surface that moves no tyre, ids after a restore, a retuned manual's shift
// request, the state right after a retune, a ray too short for floats.
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "drive_helpers.hpp"
#include "traction/level_io.hpp"
#include "traction/physics/constants.hpp"
#include "traction/world.hpp"

namespace traction {
namespace {

using test::bundled;
using test::uniform;

const char* kBox = R"({
  "format": "traction-level", "version": 1, "name": "Box", "default_surface": "asphalt",
  "walls": [{"points": [[-50, -50], [50, -50], [50, 50], [-50, 50]], "loop": true}],
  "spawns": [{"position": [-30, 0], "heading_deg": 0}, {"position": [30, 0], "heading_deg": 180}]
})";

std::shared_ptr<const LevelDef> box() { return std::make_shared<const LevelDef>(parseLevelText(kBox, "box.json")); }

DriverInput throttle(double t) {
    DriverInput in;
    in.throttle = t;
    return in;
}

// A car parked 3 mm into the west wall falls asleep there; after 30 ticks it
// is nudged along the wall. The count of impacts it reports.
int nudgedAlongTheWall(bool save) {
    World w(box());
    auto def = bundled("buggy");
    const double front = 0.5 * (def->body.cg_to_front_axle_m - def->body.cg_to_rear_axle_m) + 0.5 * def->body.length_m;
    // 3 mm into the wall's skin, on purpose: resting against it from the first step.
    const VehicleId car = w.addVehicle(def, Pose{{-50.0 + front - 0.003, 0.0}, physics::kPi}, World::Placement::Overlap);
    int seen = 0;
    for (int i = 0; i < 120; ++i) w.step();
    if (save) w.saveState();
    for (int i = 0; i < 30; ++i) w.step();
    w.applyImpulse(car, Vec2{0.0, 100.0});
    for (int i = 0; i < 30; ++i) {
        w.step();
        seen += static_cast<int>(w.contacts().size());
    }
    return seen;
}

TEST(ContactContracts, AContactAsleepAtASaveIsNotAnImpactWhenItWakes) {
    EXPECT_EQ(nudgedAlongTheWall(true), nudgedAlongTheWall(false));
    EXPECT_EQ(nudgedAlongTheWall(true), 0);
}

TEST(ContactContracts, ACornerOfTheWallIsOneImpact) {
    World w(box());
    const Pose p{{-44.0, -44.0}, -3 * physics::kPi / 4};
    const VehicleId car = w.addVehicle(test::manualBuggy(), p);
    w.resetVehicle(car, p, Vec2{-7.0, -7.0});
    w.setInput(car, test::coast());
    std::vector<ContactEvent> seen;
    for (int i = 0; i < 120; ++i) {
        w.step();
        seen.insert(seen.end(), w.contacts().begin(), w.contacts().end());
    }
    ASSERT_EQ(seen.size(), 1u) << "two edges of one wall, one impact";
    EXPECT_GT(seen[0].impulse_ns, 20000.0) << "both edges' impulses";
}

TEST(ContactContracts, SlidingAlongAManyPointWallIsNoNewImpactAtEachPoint) {
    World w(uniform("ice"));
    std::vector<Vec2> wall;
    for (int i = 0; i <= 40; ++i) wall.push_back({-20.0 + i, -2.0});  // a point a metre
    w.addWall(wall, false);
    const Pose p{{-15.0, 0.0}, -0.1};
    const VehicleId car = w.addVehicle(bundled("buggy"), p);
    w.resetVehicle(car, p, Vec2{10.0, -1.0});
    int hits = 0, grazes = 0;
    for (int i = 0; i < 120; ++i) {
        w.step();
        for (const ContactEvent& e : w.contacts()) (e.approach_speed_mps > 0.05 ? hits : grazes)++;
    }
    EXPECT_GT(w.state(car).position.x, 0.0) << "slid past 15 of the wall's points";
    EXPECT_EQ(hits, 1);
    EXPECT_LE(grazes, 2) << "Box2D's flicker at most, not one at each point";
}

TEST(SurfaceContracts, RainMovesNoTyre) {
    World w(box());
    w.addVehicle(bundled("buggy"), w.spawnPose(0));
    w.step();
    w.setSurface("asphalt", builtinSurface("ice"));
    w.step();
    EXPECT_TRUE(w.surfaceChanges().empty());
    w.resetSurface("asphalt");
    w.step();
    EXPECT_TRUE(w.surfaceChanges().empty());
}

TEST(Lifetimes, StateAndInputReferencesSurviveSavingAndRetuning) {
    World w(box());
    const VehicleId car = w.addVehicle(bundled("buggy"), w.spawnPose(0));
    const VehicleState* state = &w.state(car);
    const DriverInput* input = &w.input(car);
    w.saveState();
    EXPECT_EQ(state, &w.state(car));
    EXPECT_EQ(input, &w.input(car));
    auto heavy = std::make_shared<VehicleDef>(w.definition(car));
    heavy->body.mass_kg *= 1.5;
    w.setVehicleDefinition(car, heavy);
    EXPECT_EQ(state, &w.state(car));
}

TEST(Rollback, IdsHandedOutAfterASnapshotComeBack) {
    World w(box());
    w.addVehicle(bundled("buggy"), w.spawnPose(0));
    const WorldSnapshot snap = w.saveState();
    const VehicleId c = w.addVehicle(bundled("buggy"), w.spawnPose(1));
    w.restoreState(snap);
    EXPECT_EQ(w.addVehicle(bundled("buggy"), w.spawnPose(1)), c) << "the hash includes ids: rollback restores them";
}

int gearAfterAShiftRequest(bool retune) {
    auto manual = std::make_shared<VehicleDef>(*bundled("buggy"));
    manual->transmission.automatic = false;
    World w(uniform("asphalt"));
    const VehicleId car = w.addVehicle(manual, Pose{});
    w.setInput(car, throttle(1.0));
    for (int i = 0; i < 120; ++i) w.step();
    DriverInput in = throttle(1.0);
    in.shift = 1;
    w.setInput(car, in);
    if (retune) {
        auto e = std::make_shared<VehicleDef>(*manual);
        e->engine.idle_rpm += 1.0;  // the engine only: the same bodies
        w.setVehicleDefinition(car, e);
    }
    for (int i = 0; i < 30; ++i) w.step();
    return w.state(car).gear;
}

TEST(RuntimeTuning, AManualKeepsItsShiftRequest) {
    EXPECT_EQ(gearAfterAShiftRequest(true), gearAfterAShiftRequest(false));
    EXPECT_EQ(gearAfterAShiftRequest(false), 2);
}

TEST(RuntimeTuning, TheStateShowsANewDefinitionAtOnce) {
    World w(uniform("asphalt"));
    const VehicleId car = w.addVehicle(bundled("buggy"), Pose{});
    w.setInput(car, throttle(1.0));
    for (int i = 0; i < 600 && w.state(car).gear < 2; ++i) w.step();
    ASSERT_GT(w.state(car).gear, 1);
    auto d = std::make_shared<VehicleDef>(w.definition(car));
    d->body.cg_to_front_axle_m += 0.3;
    d->transmission.gears.resize(1);
    w.setVehicleDefinition(car, d);
    const VehicleState& s = w.state(car);
    EXPECT_EQ(s.gear, 1);
    EXPECT_NEAR((s.tyres[0].position - s.tyres[2].position).length(), d->body.wheelbase(), 0.02);
}

TEST(Queries, ARayTooShortForFloatsMeetsNothing) {
    World w(box());
    EXPECT_FALSE(w.rayCast({1.0, 1.0}, {1.0 + 1e-9, 1.0}));
    EXPECT_FALSE(w.rayCast({0.0, 0.0}, {1e-30, 0.0}));
}

}  // namespace
}  // namespace traction

namespace traction {
namespace {

TEST(Resets, ARespawnKeepsTheRaceAResetStartsItAgain) {
    const char* text = R"({
      "format": "traction-level", "version": 1, "name": "Line", "default_surface": "asphalt",
      "walls": [{"points": [[-50, -50], [50, -50], [50, 50], [-50, 50]], "loop": true}],
      "checkpoints": [{"a": [0, -50], "b": [0, 50]}, {"a": [30, -50], "b": [30, 50]}],
      "spawns": [{"position": [-30, 0], "heading_deg": 0}]
    })";
    World w(std::make_shared<const LevelDef>(parseLevelText(text, "line.json")));
    const VehicleId car = w.addVehicle(test::bundled("buggy"), w.spawnPose(0));
    w.resetVehicle(car, w.spawnPose(0), Vec2{15.0, 0.0});
    for (int i = 0; i < 150 && w.progress(car).next_checkpoint == 0; ++i) w.step();
    ASSERT_EQ(w.progress(car).next_checkpoint, 1);
    // Back behind the first line: moving there crosses nothing.
    w.respawnVehicle(car, Pose{{-10.0, 0.0}, 0.0}, Vec2{5.0, 0.0});
    EXPECT_EQ(w.progress(car).next_checkpoint, 1);
    EXPECT_NEAR(w.state(car).velocity.x, 5.0, 1e-5);
    w.step();
    EXPECT_TRUE(w.events().empty());
    EXPECT_EQ(w.progress(car).next_checkpoint, 1);
    w.resetVehicle(car, Pose{{-10.0, 0.0}, 0.0});
    EXPECT_EQ(w.progress(car).next_checkpoint, 0);
    EXPECT_THROW(w.respawnVehicle(car, Pose{{NAN, 0.0}, 0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace traction

namespace traction {
namespace {

TEST(Interpolation, PropsToo) {
    const char* text = R"({
      "format": "traction-level", "version": 1, "name": "Barrel", "default_surface": "asphalt",
      "obstacles": [{"circle": {"center": [0, 0], "radius": 0.4}, "mass": 20}],
      "spawns": [{"position": [-10, 0], "heading_deg": 0}]
    })";
    World w(std::make_shared<const LevelDef>(parseLevelText(text, "barrel.json")));
    const VehicleId car = w.addVehicle(test::bundled("buggy"), w.spawnPose(0));
    w.resetVehicle(car, w.spawnPose(0), Vec2{12.0, 0.0});
    EXPECT_EQ(w.props()[0].previous.position, (Vec2{0.0, 0.0}));
    World::PropState p;
    for (int i = 0; i < 120; ++i) {
        w.step();
        p = w.props()[0];
        if (p.velocity.x > 1.0) break;
    }
    ASSERT_GT(p.velocity.x, 1.0) << "the barrel was hit";
    for (int i = 0; i < 5; ++i) w.step();  // sliding now, past the impact's tick
    p = w.props()[0];
    EXPECT_NEAR(p.position.x - p.previous.position.x, p.velocity.x * w.dt(), 0.05);
    const Pose mid = interpolate(p.previous, Pose{p.position, p.angle_rad}, 0.5);
    EXPECT_NEAR(mid.position.x, 0.5 * (p.previous.position.x + p.position.x), 1e-12);
    EXPECT_EQ(interpolate(Pose{{0, 0}, 3.1}, Pose{{2, 0}, -3.1}, 0.5).heading_rad, 3.1 + 0.5 * std::remainder(-6.2, 2.0 * physics::kPi));
}

}  // namespace
}  // namespace traction

namespace traction {
namespace {

TEST(StageHook, CallingTheWorldFromTheHookIsRefused) {
    World w(test::uniform("asphalt"));
    const VehicleId a = w.addVehicle(test::bundled("buggy"), Pose{});
    const VehicleId b = w.addVehicle(test::bundled("buggy"), Pose{{0.0, 10.0}, 0.0});
    w.setStageHook([&](VehicleId id, const VehicleState&, const DriverInput&, StageControl&) {
        if (id == a) w.removeVehicle(b);  // would free a car the step is about to use
    });
    try {
        w.step();
        FAIL();
    } catch (const std::logic_error& e) {
        EXPECT_EQ(std::string(e.what()), "World::removeVehicle: called from the stage hook (it must not change the World)");
    }
    EXPECT_EQ(w.vehicles().size(), 2u);
    w.setStageHook([&](VehicleId, const VehicleState&, const DriverInput&, StageControl&) { w.step(); });
    EXPECT_THROW(w.step(), std::logic_error);
    w.setStageHook(nullptr);  // the World is usable again after a refused call
    EXPECT_NO_THROW(w.step());
}

}  // namespace
}  // namespace traction
