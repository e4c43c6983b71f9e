// The World on hostile calls: every argument either works or throws
// std::invalid_argument (a definition: LoadError) before Box2D sees it, and a
// vehicle whose state goes non-finite anyway is held and reported while the
// others drive on. Plus the NaN-safe checkpoint test and a run that fails
// loudly when its world went non-finite.
#include <gtest/gtest.h>

#include <box2d/box2d.h>
#include <sys/resource.h>

#include <cmath>
#include <cstdlib>
#include <new>
#include <limits>
#include <memory>

#include "traction/level_checkpoints.hpp"
#include "traction/level_ground.hpp"
#include "traction/level_io.hpp"
#include "traction/replay.hpp"
#include "traction/replay_runner.hpp"
#include "traction/vehicle_io.hpp"
#include "traction/world.hpp"

using namespace traction;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Asphalt everywhere, except NaN grip east of x = 1000: a hostile Ground.
class PoisonedGround : public Ground {
public:
    PoisonedGround() {
        good_ = builtinSurfaces().front();
        bad_ = good_;
        bad_.adhesion = kNaN;
    }
    GroundSample sample(Vec2 p) const override {
        GroundSample s;
        s.surface = p.x > 1000.0 ? &bad_ : &good_;
        return s;
    }

private:
    SurfaceDef good_, bad_;
};

std::shared_ptr<const VehicleDef> buggy() { return std::make_shared<const VehicleDef>(loadVehicle("buggy")); }

template <typename Call>
std::string invalidArgument(Call call) {
    try {
        call();
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    ADD_FAILURE() << "no std::invalid_argument";
    return "";
}

bool finite(const VehicleState& s) {
    return std::isfinite(s.position.x) && std::isfinite(s.position.y) && std::isfinite(s.velocity.x) &&
           std::isfinite(s.heading_rad) && std::isfinite(s.engine_rpm);
}

}  // namespace

TEST(WorldGuard, PosesAreChecked) {
    World w(std::make_shared<PoisonedGround>());
    EXPECT_EQ(invalidArgument([&] { w.addVehicle(buggy(), Pose{{kNaN, 0.0}, 0.0}); }),
              "World::addVehicle: position (nan, 0) must be finite and within ±10000 m (limits::kWorldExtent)");
    EXPECT_EQ(invalidArgument([&] { w.addVehicle(buggy(), Pose{{0.0, 1e39}, 0.0}); }),
              "World::addVehicle: position (0, 1e+39) must be finite and within ±10000 m (limits::kWorldExtent)");
    EXPECT_EQ(invalidArgument([&] { w.addVehicle(buggy(), Pose{{0.0, 0.0}, kInf}); }),
              "World::addVehicle: heading_rad inf must be finite and within ±10000 rad");
    EXPECT_TRUE(w.vehicles().empty());
    const VehicleId a = w.addVehicle(buggy(), Pose{{0.0, 0.0}, 0.0});
    const VehicleId b = w.addVehicle(buggy(), Pose{{0.0, 20.0}, 0.0});
    // A NaN reset used to poison the other car too: now it changes nothing.
    EXPECT_EQ(invalidArgument([&] { w.resetVehicle(a, Pose{{kNaN, kNaN}, kNaN}); }),
              "World::resetVehicle: position (nan, nan) must be finite and within ±10000 m (limits::kWorldExtent)");
    DriverInput in;
    in.throttle = 1.0;
    w.setInput(a, in);
    w.setInput(b, in);
    for (int i = 0; i < 120; ++i) w.step();
    EXPECT_TRUE(finite(w.state(a)));
    EXPECT_TRUE(finite(w.state(b)));
    EXPECT_GT(w.state(b).position.x, 5.0);
}

TEST(WorldGuard, ConfigIsChecked) {
    auto ground = std::make_shared<PoisonedGround>();
    EXPECT_EQ(invalidArgument([&] { World w(ground, WorldConfig{kNaN}); }), "World: tick_hz must be within [30, 2000]");
    EXPECT_EQ(invalidArgument([&] { World w(ground, WorldConfig{60.0, 1000000000, 3}); }),
              "World: solver iterations must be within [1, 100]");
    EXPECT_NO_THROW(World(ground, WorldConfig{60.0, 100, 100}));
}

TEST(WorldGuard, StaticShapesAndWallsAreChecked) {
    World w(std::make_shared<PoisonedGround>());
    EXPECT_EQ(invalidArgument([&] { w.addWall({{0, 0}, {0, 0}}, false); }),
              "World::addWall: point 1 (0, 0) is within 0.01 m of point 0 as floats");
    EXPECT_EQ(invalidArgument([&] { w.addWall({{0, 0}, {0.001, 0}}, false); }),
              "World::addWall: point 1 (0.001, 0) is within 0.01 m of point 0 as floats");
    EXPECT_EQ(invalidArgument([&] { w.addWall({{0, 0}, {kNaN, 0}}, false); }),
              "World::addWall: point 1 (nan, 0) must be finite and within ±10000 m (limits::kWorldExtent)");
    EXPECT_EQ(invalidArgument([&] { w.addWall({{0, 0}, {10, 0}, {10, 10}, {0, 0.005}}, true); }),
              "World::addWall: point 0 (0, 0) is within 0.01 m of point 3 as floats");
    EXPECT_EQ(invalidArgument([&] { w.addWall({{0, 0}}, false); }),
              "World::addWall: a wall needs 2 to 100000 points, got 1");
    EXPECT_EQ(invalidArgument([&] { w.addStaticCircle({kNaN, 0}, 1.0); }),
              "World::addStaticCircle: center (nan, 0) must be finite and within ±10000 m (limits::kWorldExtent)");
    EXPECT_EQ(invalidArgument([&] { w.addStaticCircle({0, 0}, kNaN); }),
              "World::addStaticCircle: radius nan must be within [0.05, 20000] m");
    EXPECT_EQ(invalidArgument([&] { w.addStaticBox({0, 0}, {1e-4, 1}, 0.0); }),
              "World::addStaticBox: size.x 0.0001 must be within [0.05, 20000] m");
    EXPECT_EQ(invalidArgument([&] { w.addStaticBox({0, 0}, {1, 1}, kNaN); }),
              "World::addStaticBox: angle_rad nan must be finite and within ±10000 rad");
    // What passes, Box2D takes.
    w.addWall({{0, 0}, {0.011, 0}}, false);  // 0.01 is 0.0099999998 as a float
    w.addStaticCircle({50, 50}, 0.05);
    w.addStaticBox({-50, 50}, {0.05, 20000}, 1e4);
    w.step();
}

TEST(WorldGuard, ACodeBuiltDefinitionIsChecked) {
    World w(std::make_shared<PoisonedGround>());
    auto def = std::make_shared<VehicleDef>(loadVehicle("buggy"));
    def->body.mass_kg = 1e300;  // used to abort in b2Body::SetMassData
    try {
        w.addVehicle(def, Pose{});
        FAIL();
    } catch (const LoadError& e) {
        EXPECT_EQ(std::string(e.what()), "vehicle \"buggy\": /body/mass_kg: must be within [1, 100000], got 1e+300");
    }
    def->body.mass_kg = 2200.0;
    def->tyres.peak_mu = kInf;
    EXPECT_THROW(w.addVehicle(def, Pose{}), LoadError);
    // fuzz_world's first finding (fuzz/regressions/world/yaw_inertia_1e-20):
    // Box2D subtracted the chassis's m·|c|² from a 1e-20 kg·m² inertia in
    // floats, left 0 and asserted m_I > 0.
    def->tyres.peak_mu = 1.2;
    def->body.yaw_inertia_kgm2 = 1e-20;
    try {
        w.addVehicle(def, Pose{});
        FAIL();
    } catch (const LoadError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "vehicle \"buggy\": /body/yaw_inertia_kgm2: must be 0 (from the body's box) or at least a tenth "
                  "of the box's m·(L²+W²)/12 (503.25 kg·m²), got 1e-20");
    }
    def->body.yaw_inertia_kgm2 = 503.25;
    def->tyres.mass_kg = 275.0;  // four of them: half the car
    EXPECT_THROW(w.addVehicle(def, Pose{}), LoadError);
    def->tyres.mass_kg = 274.0;
    EXPECT_NO_THROW(w.addVehicle(def, Pose{}));
    w.step();
    EXPECT_EQ(w.vehicles().size(), 1u);
}

TEST(WorldGuard, ANonFiniteCarIsHeldAndTheOthersDriveOn) {
    World w(std::make_shared<PoisonedGround>());
    const VehicleId bad = w.addVehicle(buggy(), Pose{{1500.0, 0.0}, 0.0});   // on NaN grip
    const VehicleId good = w.addVehicle(buggy(), Pose{{0.0, 10.0}, 0.0});
    const VehicleId far = w.addVehicle(buggy(), Pose{{0.0, 0.0}, 0.0});
    DriverInput in;
    in.throttle = 1.0;
    for (VehicleId id : {bad, good, far}) w.setInput(id, in);
    // The first tick's forces already depend on the NaN grip: the car is held
    // at once (see the test below for why it was the second tick before).
    while (w.events().empty() && w.tick() < 10) w.step();
    ASSERT_EQ(w.events().size(), 1u);
    EXPECT_EQ(w.events()[0].kind, WorldEvent::Kind::Held);
    EXPECT_EQ(w.events()[0].vehicle, bad);
    EXPECT_EQ(w.events()[0].tick, 1u);
    EXPECT_TRUE(w.held(bad));
    EXPECT_FALSE(w.held(good));
    // Held where it was last finite, at rest: about its spawn.
    EXPECT_NEAR(w.state(bad).position.x, 1500.0, 0.01);
    EXPECT_EQ(w.state(bad).speed_mps, 0.0);
    const Vec2 held_at = w.state(bad).position;
    EXPECT_TRUE(finite(w.state(bad)));
    for (int i = 0; i < 300; ++i) w.step();
    EXPECT_TRUE(w.events().empty());
    EXPECT_EQ(w.state(bad).position, held_at);
    EXPECT_TRUE(finite(w.state(good)));
    EXPECT_TRUE(finite(w.state(far)));
    EXPECT_GT(w.state(good).position.x, 20.0);
    // The hash stays computable and the same for the same run.
    EXPECT_NE(w.stateHash(), 0u);
    // A reset brings it back.
    w.resetVehicle(bad, Pose{{0.0, -10.0}, 0.0});
    EXPECT_FALSE(w.held(bad));
    for (int i = 0; i < 60; ++i) w.step();
    EXPECT_TRUE(finite(w.state(bad)));
    EXPECT_GT(w.state(bad).position.x, 1.0);
}

TEST(WorldGuard, NaNCrossesNoCheckpoint) {
    const Vec2 nan{kNaN, kNaN};
    EXPECT_FALSE(crossesSegment(nan, nan, {0, -1}, {0, 1}));
    EXPECT_FALSE(crossesSegment({-1, 0}, nan, {0, -1}, {0, 1}));
    EXPECT_FALSE(crossesSegment(nan, {1, 0}, {0, -1}, {0, 1}));
    EXPECT_FALSE(crossesSegment({-1, 0}, {1, 0}, {0, kNaN}, {0, 1}));
    EXPECT_TRUE(crossesSegment({-1, 0}, {1, 0}, {0, -1}, {0, 1}));
    // The tracker: a NaN car never completes a lap (it used to, every 9 ticks).
    CheckpointTracker t({{{0, -1}, {0, 1}}, {{10, -1}, {10, 1}}});
    for (int i = 0; i < 100; ++i) EXPECT_FALSE(t.update(nan, nan).has_value());
    EXPECT_EQ(t.lapsCompleted(), 0);
}

TEST(WorldGuard, ARunThatWentNonFiniteFails) {
    // A level built in code with NaN grip on its ice (a loaded level could
    // not have it): the car goes non-finite in its first tick. (Before issue
    // 10 it was the second: a nonzero demand against a NaN budget comes out
    // of applyFrictionCircle as 0·(0/|demand|) = 0, so every tyre then gave a
    // finite zero force in the first tick, the NaN grip read as no grip at
    // all. Rolling resistance now acts outside the friction circle, so the
    // undriven front tyres at rest put a zero demand into the circle, 0·(0/0)
    // is NaN, and the car is held in the first tick whose forces depend on
    // the NaN, which is the guard's purpose.)
    auto level = std::make_shared<LevelDef>(loadLevel("city"));
    for (SurfaceDef& s : level->surfaces) s.adhesion = kNaN;
    ReplayDef r;
    r.file = "nan.json";
    r.level_def = level;
    r.tick_hz = 60.0;
    r.ticks = 120;
    ReplayCar car;
    car.vehicle = "buggy";
    car.def = buggy();
    TapeEntry go;
    go.throttle = 1.0;
    car.inputs.push_back(go);
    r.cars.push_back(car);
    const RunSummary s = runReplay(r);
    EXPECT_FALSE(s.passed());
    ASSERT_EQ(s.expects.size(), 1u);
    EXPECT_EQ(s.expects[0].name, "cars/0/finite");
    EXPECT_EQ(s.expects[0].detail, "car 1 (buggy) went non-finite at tick 1; the world held it there");
    EXPECT_EQ(s.cars[0].held_tick, std::optional<std::uint64_t>(1));
    EXPECT_TRUE(s.cars[0].lap_times_s.empty());
    EXPECT_EQ(summaryText(s).find("FAIL cars/0/finite: car 1 (buggy) went non-finite at tick 1") != std::string::npos, true);
}

TEST(WorldGuard, ACodeBuiltLevelIsCheckedWhereBox2DNeedsIt) {
    // The audit's tiny prop, built in code (a loaded level could not have it).
    auto level = std::make_shared<LevelDef>(loadLevel("city"));
    LevelObstacle prop;
    prop.shape.kind = ShapeKind::Rect;
    prop.shape.center = {60, 50};
    prop.shape.size = {1e-4, 1e-4};
    prop.mass_kg = 1.0;
    level->obstacles.push_back(prop);
    EXPECT_EQ(invalidArgument([&] { World w{std::shared_ptr<const LevelDef>(level)}; }),
              "World: obstacle " + std::to_string(level->obstacles.size() - 1) +
                  ": size.x 0.0001 must be within [0.05, 20000] m");
    level->obstacles.back().shape.size = {0.5, 0.5};
    level->obstacles.back().mass_kg = 1e300;
    EXPECT_EQ(invalidArgument([&] { World w{std::shared_ptr<const LevelDef>(level)}; }),
              "World: obstacle " + std::to_string(level->obstacles.size() - 1) +
                  ": mass 1e+300 must be 0 or within [0.1, 100000] kg");
    level->obstacles.back().mass_kg = 1.0;
    level->walls.push_back(LevelWall{{{1e7, 1e7}, {1e7 + 0.02, 1e7}}, false});
    EXPECT_EQ(invalidArgument([&] { World w{std::shared_ptr<const LevelDef>(level)}; }),
              "World::addWall: point 0 (10000000, 10000000) must be finite and within ±10000 m (limits::kWorldExtent)");
}

TEST(WorldGuard, GroundGridOnUnvalidatedBounds) {
    // Regions far past the extent would size the grid from infinities: refused.
    LevelDef level = loadLevel("city");
    LevelRegion far;
    far.shape.kind = ShapeKind::Circle;
    far.shape.center = {-1e300, 0};
    far.shape.radius = 1.0;
    level.regions.push_back(far);
    level.regions.back().shape.center = {-1e300, -1e300};
    LevelRegion other = far;
    other.shape.center = {1e300, 1e300};
    level.regions.push_back(other);
    EXPECT_EQ(invalidArgument([&] { LevelGround g(level); }),
              "LevelGround: the regions' bounds are not finite (validate the level first)");
    // A NaN centre is no region at all: no undefined cast, the rest still paints.
    level.regions.pop_back();
    level.regions.back().shape.center = {kNaN, kNaN};
    const LevelGround g(level);
    EXPECT_EQ(g.sample({kNaN, 0.0}).region, -1);
    EXPECT_EQ(g.sample({50.0, 114.0}).surface->name, "concrete");
}

// Issue 37, point 2: what a car put down overlaps, as Box2D's shapes have it
// (a replay refuses a car that does not fit where it starts).
TEST(WorldGuard, ACarKnowsWhatItOverlaps) {
    World w(std::make_shared<PoisonedGround>());
    w.addWall({{3, -5}, {3, 5}}, false);  // across the car's nose (the buggy is 4.2 m long)
    const VehicleId a = w.addVehicle(buggy(), Pose{{1.5, 0}, 0.0}, World::Placement::Overlap);
    const VehicleId b = w.addVehicle(buggy(), Pose{{1.5, 1.0}, 0.0}, World::Placement::Overlap);  // half on the first
    const VehicleId c = w.addVehicle(buggy(), Pose{{-50, 0}, 0.0});
    const std::vector<BodyRef> of_a = w.overlapsOf(a);
    ASSERT_EQ(of_a.size(), 2u);
    EXPECT_EQ(of_a[0], (BodyRef{BodyKind::Vehicle, b}));
    EXPECT_EQ(of_a[1], (BodyRef{BodyKind::Wall, 0}));
    EXPECT_EQ(w.overlapsOf(b).front(), (BodyRef{BodyKind::Vehicle, a}));
    EXPECT_TRUE(w.overlapsOf(c).empty());
    EXPECT_THROW(w.overlapsOf(99), std::out_of_range);
}

// Issue 37, point 1: a pile of distinct static boxes (1,000 on one spot, each
// 0.1 mm from the last: no copies) costs Box2D no pairs among them, and a car
// still meets them, whether they came before the car or after it.
TEST(WorldGuard, APileOfStaticBoxesStillStopsACar) {
    for (const bool pile_first : {true, false}) {
        World w(std::make_shared<PoisonedGround>());
        const auto pile = [&] {
            for (int i = 0; i < 1000; ++i) w.addStaticBox({4.0 + 1e-4 * i, 0.0}, {1.0, 1.0}, 0.0);
        };
        if (pile_first) pile();
        const VehicleId car = w.addVehicle(buggy(), Pose{{0, 0}, 0.0});
        if (!pile_first) pile();
        DriverInput in;
        in.throttle = 1.0;
        w.setInput(car, in);
        bool met = false;
        for (int t = 0; t < 120; ++t) {
            w.step();
            for (const ContactEvent& e : w.contacts()) met = met || e.b.kind == BodyKind::Obstacle;
        }
        EXPECT_TRUE(met) << (pile_first ? "pile first" : "car first");
        // Its nose (2.1 m ahead of its centre) stays at the pile's near side (3.5 m).
        EXPECT_LT(w.state(car).position.x, 1.5) << (pile_first ? "pile first" : "car first");
        EXPECT_GT(w.state(car).position.x, 1.0) << (pile_first ? "pile first" : "car first");
    }
}

// Issue 37, point 2: a car put where it does not fit (into a wall, a prop or
// another car) is refused by name, or moved to the nearest free place this
// side of the walls when asked; Box2D would push it out, through a wall if
// that were nearest (57 of 256 cars on one spawn ended outside the city).
namespace {
double noseOf(const VehicleDef& d) {
    return 0.5 * (d.body.cg_to_front_axle_m - d.body.cg_to_rear_axle_m) + 0.5 * d.body.length_m;
}
}  // namespace

TEST(Spawns, ACarInAWallOrOnAnotherIsRefusedByName) {
    for (const bool neutral : {false, true}) {
        WorldConfig c;
        c.neutral_saves = neutral;
        World w(std::make_shared<PoisonedGround>(), c);
        const auto def = buggy();
        w.addWall({{noseOf(*def) - 0.5, -5}, {noseOf(*def) - 0.5, 5}}, false);  // half a metre into the nose
        EXPECT_EQ(invalidArgument([&] { w.addVehicle(def, Pose{{0, 0}, 0.0}); }),
                  "World::addVehicle: a \"buggy\" (4.8 x 2.1 m) does not fit at (0, 0): it overlaps wall id 0");
        EXPECT_TRUE(w.vehicles().empty());
        const VehicleId a = w.addVehicle(def, Pose{{-20, 0}, 0.0});
        EXPECT_EQ(invalidArgument([&] { w.addVehicle(def, Pose{{-19, 1}, 0.5}); }),
                  "World::addVehicle: a \"buggy\" (4.8 x 2.1 m) does not fit at (-19, 1): it overlaps vehicle id " +
                      std::to_string(a));
        EXPECT_EQ(w.overlapsAt(*def, Pose{{-19, 1}, 0.5}), (std::vector<BodyRef>{{BodyKind::Vehicle, a}}));
        EXPECT_EQ(w.vehicles().size(), 1u);
        // Overlap puts it down as asked (a ghost made next).
        EXPECT_NO_THROW(w.addVehicle(def, Pose{{-19, 1}, 0.5}, World::Placement::Overlap));
    }
}

TEST(Spawns, ACarTouchingAWallFitsOneSunkIntoItsSkinDoesNot) {
    // Box2D's shapes have a 1 cm skin each: a nose 1.2 cm short of the wall's
    // line sinks 8 mm into the wall's skin (a car at rest against a wall
    // sinks 5 mm), one 5 mm short 15 mm.
    const auto def = buggy();
    for (const double gap : {0.012, 0.005}) {
        World w(std::make_shared<PoisonedGround>());
        w.addWall({{noseOf(*def) + gap, -5}, {noseOf(*def) + gap, 5}}, false);
        EXPECT_EQ(w.overlapsAt(*def, Pose{{0, 0}, 0.0}).empty(), gap > 0.01) << gap;
    }
}

TEST(Spawns, NearestMovesTheCarBackFromTheWallAndNeverThroughIt) {
    for (const bool neutral : {false, true}) {
        WorldConfig c;
        c.neutral_saves = neutral;
        World w(std::make_shared<PoisonedGround>(), c);
        const auto def = buggy();
        w.addWall({{noseOf(*def) - 0.5, -5}, {noseOf(*def) - 0.5, 5}}, false);
        const VehicleId id = w.addVehicle(def, Pose{{0, 0}, 0.0}, World::Placement::Nearest);
        // Straight back out of it, to the first ring (0.25 m apart) that
        // clears it: 0.5 m back the nose is on the wall's line, sunk a skin.
        EXPECT_DOUBLE_EQ(w.state(id).position.x, -0.75);
        EXPECT_NEAR(w.state(id).position.y, 0.0, 1e-12);
        EXPECT_DOUBLE_EQ(w.state(id).heading_rad, 0.0);
        // In a 3 m pen (the buggy is 4.8 m long) it fits nowhere this side of the walls.
        w.addWall({{30, -1.5}, {33, -1.5}, {33, 1.5}, {30, 1.5}}, true);
        EXPECT_FALSE(w.nearestFreePose(*def, Pose{{31.5, 0}, 0.0}));
        EXPECT_EQ(invalidArgument([&] { w.addVehicle(def, Pose{{31.5, 0}, 0.0}, World::Placement::Nearest); }),
                  "World::addVehicle: a \"buggy\" (4.8 x 2.1 m) does not fit at (31.5, 0): it overlaps wall id 1, and "
                  "there is no free place within 50 m this side of the walls");
        EXPECT_EQ(invalidArgument([&] { w.nearestFreePose(*def, Pose{{0, 0}, 0.0}, 201.0); }),
                  "World::nearestFreePose: max_distance_m must be in [0, 200], got 201");
    }
}

TEST(Spawns, TwoHundredFiftySixCarsOnOneSpawnStartInsideTheCityOrAreRefused) {
    auto level = std::make_shared<const LevelDef>(loadLevel("city"));
    World w(level);
    const auto def = buggy();
    EXPECT_NO_THROW(w.addVehicle(def, w.spawnPose(0)));
    EXPECT_EQ(invalidArgument([&] { w.addVehicle(def, w.spawnPose(0)); }),
              "World::addVehicle: a \"buggy\" (4.8 x 2.1 m) does not fit at (70, 8): it overlaps vehicle id 1");
    // Moved to the nearest free place in sight of the spawn, until none is
    // left within 50 m: never one through a wall.
    std::string refused;
    for (int i = 1; i < 256 && refused.empty(); ++i) {
        try {
            w.addVehicle(def, w.spawnPose(0), World::Placement::Nearest);
        } catch (const std::invalid_argument& e) {
            refused = e.what();
        }
    }
    EXPECT_GE(w.vehicles().size(), 40u);
    if (w.vehicles().size() < 256) {
        EXPECT_EQ(refused, "World::addVehicle: a \"buggy\" (4.8 x 2.1 m) does not fit at (70, 8): it overlaps vehicle "
                           "id 1, and there is no free place within 50 m this side of the walls");
    }
    for (VehicleId id : w.vehicles())  // each in the way of itself alone
        EXPECT_EQ(w.overlapsAt(*def, Pose{w.state(id).position, w.state(id).heading_rad}),
                  (std::vector<BodyRef>{{BodyKind::Vehicle, id}}));
    for (int t = 0; t < 60; ++t) w.step();
    for (VehicleId id : w.vehicles()) {
        const Vec2 p = w.state(id).position;  // the outer wall is the box (0, 0)-(328, 228)
        EXPECT_TRUE(p.x > 0 && p.x < 328 && p.y > 0 && p.y < 228) << "car " << id << " at " << p.x << ", " << p.y;
    }
}

TEST(Spawns, ACarLargerThanTheStreetIsRefusedNeverStartedThroughTheWall) {
    auto level = std::make_shared<const LevelDef>(loadLevel("city"));
    World w(level);
    auto huge = std::make_shared<VehicleDef>(loadVehicle("buggy"));
    huge->name = "huge";
    huge->body.length_m = 100.0;
    huge->body.width_m = 40.0;
    for (const World::Placement p : {World::Placement::Exact, World::Placement::Nearest})
        EXPECT_NE(invalidArgument([&] { w.addVehicle(huge, w.spawnPose(0), p); })
                      .find("World::addVehicle: a \"huge\" (100 x 40 m) does not fit at (70, 8): it overlaps wall id 0 and "),
                  std::string::npos);
    EXPECT_TRUE(w.vehicles().empty());
}

// Issue 37: Box2D 2.4 never looks at what its allocator gives it, and died of
// SIGSEGV when memory ran out (b2BroadPhase::QueryCallback, b2BlockAllocator
// under an address-space limit). World's b2Alloc_Default throws
// std::bad_alloc instead, which a program reports. In a child process under
// a limit a little above what it holds (not under ASan: its shadow memory
// cannot fit a limit).
#if defined(__SANITIZE_ADDRESS__)
#define TRACTION_NO_RLIMIT 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TRACTION_NO_RLIMIT 1
#endif
#endif
#ifndef TRACTION_NO_RLIMIT
TEST(Box2DMemory, AnAllocationBox2DCannotHaveIsBadAllocNotASegfault) {
    EXPECT_EXIT(
        {
            World w(std::make_shared<PoisonedGround>());  // the World's code, and with it its allocator, linked in
            rlimit limit{};
            getrlimit(RLIMIT_AS, &limit);
            limit.rlim_cur = 64u << 20;  // 64 MiB, more than the test holds
            setrlimit(RLIMIT_AS, &limit);
            try {
                b2World box2d(b2Vec2(0.0f, 0.0f));
                b2BodyDef bd;
                b2PolygonShape box;
                box.SetAsBox(0.5f, 0.5f);
                for (int i = 0; i < 10'000'000; ++i) box2d.CreateBody(&bd)->CreateFixture(&box, 0.0f);
            } catch (const std::bad_alloc&) {
                std::_Exit(2);
            }
            std::_Exit(0);
        },
        ::testing::ExitedWithCode(2), "");
}
#endif
