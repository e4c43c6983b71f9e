// Standings from a World (issue 31, item 2): the position rule (finishers by
// their finish, then checkpoints passed, then the distance to the next one),
// the progress along the track, the gaps (a car one second behind another
// on the same line is one second behind), wrong way and off track, the
// nearest point on the track, and a rollback that changes nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "traction/level_driving_line.hpp"
#include "traction/level_io.hpp"
#include "traction/physics/constants.hpp"
#include "traction/race/standings.hpp"
#include "traction/vehicle_io.hpp"
#include "traction/world.hpp"

namespace traction {
namespace {

// A straight road east; checkpoints across it at x = 20, 40 and 60, so
// crossing the third completes a lap.
std::shared_ptr<const LevelDef> straightLevel() {
    return std::make_shared<const LevelDef>(loadLevelText(R"({
      "format": "traction-level", "version": 1, "name": "straight",
      "regions": [{"surface": "asphalt", "rect": {"center": [100, 0], "size": [300, 40]}}],
      "spawns": [{"position": [0, 4], "heading_deg": 0}, {"position": [-8, -4], "heading_deg": 0}],
      "checkpoints": [{"a": [20, -20], "b": [20, 20]}, {"a": [40, -20], "b": [40, 20]},
                      {"a": [60, -20], "b": [60, 20]}]
    })", "straight.json"));
}

// A square ring of asphalt 20 m wide round a grass square, raced
// counter-clockwise: its driving line along the ring's middle (x, y = ±90),
// checkpoints across it east, north, west and south (the lap's line).
std::shared_ptr<const LevelDef> ringLevel() {
    return std::make_shared<const LevelDef>(loadLevelText(R"({
      "format": "traction-level", "version": 1, "name": "ring", "default_surface": "grass",
      "regions": [{"surface": "asphalt", "rect": {"center": [0, 0], "size": [200, 200]}},
                  {"surface": "grass", "rect": {"center": [0, 0], "size": [160, 160]}}],
      "spawns": [{"position": [90, -80], "heading_deg": 90}, {"position": [90, -40], "heading_deg": 90}],
      "checkpoints": [{"a": [80, 0], "b": [100, 0]}, {"a": [0, 80], "b": [0, 100]},
                      {"a": [-100, 0], "b": [-80, 0]}, {"a": [0, -100], "b": [0, -80]}],
      "driving_line": {"points": [[90, -90], [90, 90], [-90, 90], [-90, -90]], "corner_radius": 20}
    })", "ring.json"));
}

std::shared_ptr<const VehicleDef> buggy() {
    static const auto b = std::make_shared<const VehicleDef>(loadVehicle("buggy"));
    return b;
}

struct Race {
    std::shared_ptr<const LevelDef> level = straightLevel();
    World world{level};
    VehicleId a = world.addVehicle(buggy(), world.spawnPose(0));
    VehicleId b = world.addVehicle(buggy(), world.spawnPose(1));
    void drive(double throttle_a, double throttle_b, int ticks, race::Standings& s) {
        DriverInput in;
        for (int t = 0; t < ticks; ++t) {
            in.throttle = throttle_a;
            world.setInput(a, in);
            in.throttle = throttle_b;
            world.setInput(b, in);
            world.step();
            s.update(world);
        }
    }
};

TEST(Standings, TheCarAheadLeadsAndPositionsCountFromOne) {
    Race r;
    race::Standings s(r.level, {1});
    s.update(r.world);
    ASSERT_EQ(s.cars().size(), 2u);
    EXPECT_EQ(s.cars()[0].position, 1);  // 20 m from checkpoint 0's middle, against 28.3 m
    EXPECT_EQ(s.cars()[1].position, 2);
    // b alone drives: it passes checkpoint 0 and leads on checkpoints passed.
    r.drive(0.0, 1.0, 240, s);
    ASSERT_GE(r.world.progress(r.b).next_checkpoint, 1);
    EXPECT_EQ(s.order().front(), 1u);
    EXPECT_EQ(s.cars()[1].position, 1);
    EXPECT_EQ(s.cars()[0].position, 2);
    EXPECT_EQ(s.car(r.b), &s.cars()[1]);
    EXPECT_EQ(s.car(99), nullptr);
}

TEST(Standings, AFinisherKeepsItsPlaceByItsFinish) {
    Race r;
    race::Standings s(r.level, {1});
    r.drive(0.0, 1.0, 600, s);  // b crosses all three: the race's one lap
    ASSERT_GE(r.world.progress(r.b).laps, 1);
    const race::CarStanding& b = s.cars()[1];
    EXPECT_TRUE(b.finished);
    EXPECT_EQ(b.laps, 1);
    EXPECT_EQ(b.finish_tick, r.world.progress(r.b).lap_start_tick);
    EXPECT_GT(b.finish_tick, 0u);
    EXPECT_EQ(b.position, 1);
    EXPECT_FALSE(s.cars()[0].finished);
}

TEST(Standings, CarsAddedAndRemovedAreTakenInAndDropped) {
    Race r;
    race::Standings s(r.level);
    s.update(r.world);
    r.world.removeVehicle(r.a);
    s.update(r.world);
    ASSERT_EQ(s.cars().size(), 1u);
    EXPECT_EQ(s.cars()[0].vehicle, r.b);
    EXPECT_EQ(s.cars()[0].position, 1);
}

TEST(Standings, RefusesNoLevelBadValuesAndABadTrack) {
    EXPECT_THROW(race::Standings(nullptr), std::invalid_argument);
    EXPECT_THROW(race::Standings(straightLevel(), {-1}), std::invalid_argument);
    race::StandingsConfig c;
    c.off_track_wheels = 5;
    EXPECT_THROW(race::Standings(straightLevel(), c), std::invalid_argument);
    c = {};
    c.wrong_way_s = std::nan("");
    EXPECT_THROW(race::Standings(straightLevel(), c), std::invalid_argument);
    EXPECT_THROW(race::Standings(straightLevel(), {}, {{0, 0}, {1, 0}}), std::invalid_argument);
    EXPECT_THROW(race::Standings(straightLevel(), {}, {{0, 0}, {1, 0}, {0, std::nan("")}}), std::invalid_argument);
}

// ---- the track ----

TEST(Track, TheRingsTrackIsItsDrivingLineAndItsRoadIsAsphalt) {
    auto level = ringLevel();
    const race::Standings s(level);
    EXPECT_NEAR(s.lapLength(), drivingLineLength(level->driving_line), 1.0);
    ASSERT_EQ(s.roadSurfaces().size(), 1u);
    EXPECT_EQ(s.roadSurfaces()[0], "asphalt");
    // Outside the ring's east side, level with checkpoint 0: the line at
    // x = 90, running north.
    const auto p = s.nearestOnTrack({120.0, 0.0});
    ASSERT_TRUE(p);
    EXPECT_NEAR(p->position.x, 90.0, 1e-6);
    EXPECT_NEAR(p->position.y, 0.0, 1e-6);
    EXPECT_NEAR(p->distance_m, 30.0, 1e-6);
    EXPECT_NEAR(p->heading_rad, physics::kPi / 2, 1e-6);
    EXPECT_EQ(p->pose().position.x, p->position.x);
    // From the middle of the grass the nearest is as far as any side, 90 m.
    EXPECT_NEAR(s.nearestOnTrack({0.0, 0.0})->distance_m, 90.0, 0.5);
    EXPECT_FALSE(s.nearestOnTrack({std::nan(""), 0.0}));
}

TEST(Track, AGivenTrackTheOtherWayRoundIsTurnedToTheRacesWay) {
    auto level = ringLevel();
    // Clockwise: against the checkpoints.
    const race::Standings s(level, {}, {{90, 90}, {90, -90}, {-90, -90}, {-90, 90}});
    EXPECT_NEAR(s.lapLength(), 720.0, 1e-9);
    EXPECT_NEAR(s.nearestOnTrack({95.0, 0.0})->heading_rad, physics::kPi / 2, 1e-9) << "north on the east side";
}

TEST(Track, ALevelWithoutADrivingLineRacesAlongItsCheckpointsMiddles) {
    const race::Standings s(straightLevel());
    ASSERT_EQ(s.track().size(), 3u);
    EXPECT_NEAR(s.lapLength(), 80.0, 1e-9);  // 20 + 20 + back 40
}

// ---- progress and gaps ----

// Two buggies on the ring's east side, the same inputs, the second added a
// second (60 ticks) after the first where the first was added; ghosts of
// each other and without a slipstream, so neither touches the other and the
// second drives the first's run exactly, a second later.
struct Chase {
    std::shared_ptr<const LevelDef> level = ringLevel();
    World world{level};
    race::Standings standings{level, {2}};
    VehicleId first = 0, second = 0;
    static constexpr int kDelay = 60;
    const Pose start{{90.0, -80.0}, physics::kPi / 2};
    const CollisionFilter ghost{kCategoryVehicle, kMaskAll & ~kCategoryVehicle};
    // No slipstream: the second car in the first's wake would drive another run.
    std::shared_ptr<const VehicleDef> car = [] {
        VehicleDef d = *buggy();
        d.body.wake_length_m = 0.0;
        return std::make_shared<const VehicleDef>(d);
    }();
    Chase() {
        first = world.addVehicle(car, start);
        world.setCollisionFilter(first, ghost);
    }
    static DriverInput input() {
        DriverInput in;
        in.throttle = 0.7;
        return in;
    }
    void step() {
        if (world.tick() == kDelay) {
            second = world.addVehicle(car, start);
            world.setCollisionFilter(second, ghost);
        }
        world.setInput(first, input());
        if (second) world.setInput(second, input());
        world.step();
        standings.update(world);
    }
};

TEST(Gaps, ACarASecondBehindOnTheSameLineIsASecondBehind) {
    Chase c;
    c.standings.update(c.world);
    double progress_then = 0.0;
    std::vector<double> lead_progress;
    for (int t = 0; t < 360; ++t) {
        c.step();
        const race::CarStanding& lead = *c.standings.car(c.first);
        lead_progress.push_back(lead.progress_m);
        EXPECT_EQ(lead.gap_to_leader_s, 0.0);
        if (t == 300) progress_then = lead.progress_m;
        if (t < Chase::kDelay + 45) continue;  // until the second has rolled a little
        const race::CarStanding& back = *c.standings.car(c.second);
        // The same run: where it is now, the first was exactly 60 ticks ago.
        ASSERT_EQ(back.progress_m, lead_progress[static_cast<std::size_t>(t - Chase::kDelay)]);
        EXPECT_EQ(lead.position, 1);
        // Within the marks' resolution: a metre of progress, which in the
        // first second from rest (well under a metre) is some ticks, later
        // a fraction of one.
        const double within = t < 2 * Chase::kDelay ? 0.15 : t < 3 * Chase::kDelay ? 2.0 / 60 : 0.5 / 60;
        EXPECT_NEAR(back.gap_to_leader_s, 1.0, within) << "tick " << c.world.tick();
        EXPECT_EQ(back.gap_to_ahead_s, back.gap_to_leader_s);
        EXPECT_GT(lead.progress_m, back.progress_m);
    }
    // The start is 10 m after the lap's line, the south checkpoint, along the
    // south side's end and the south-east corner; 70 m of straight more
    // there, a car's progress grows with it.
    const race::CarStanding& lead = *c.standings.car(c.first);
    EXPECT_GT(lead.progress_m, progress_then);
    EXPECT_FALSE(lead.wrong_way);
    EXPECT_FALSE(lead.off_track);
    EXPECT_EQ(lead.wheels_off, 0);
}

TEST(Gaps, ARollbackOfEightTicksLeavesTheStandingsAsNone) {
    Chase straight, rolled;
    for (int t = 0; t < 200; ++t) straight.step(), rolled.step();
    for (int t = 0; t < 100; ++t) {
        // Back 8 ticks, the same 8 again, every tick, standings updated at each.
        const WorldSnapshot snap = rolled.world.saveState();
        for (int k = 0; k < 8; ++k) rolled.step();
        rolled.world.restoreState(snap);
        for (int k = 0; k < 8; ++k) rolled.step();
        for (int k = 0; k < 8; ++k) straight.step();
        // (default mode: the rolled world saved, so compare standings, not hashes)
        for (VehicleId id : {rolled.first, rolled.second}) {
            const race::CarStanding& a = *rolled.standings.car(id);
            const race::CarStanding& b = *straight.standings.car(id);
            ASSERT_EQ(a.position, b.position);
            ASSERT_NEAR(a.gap_to_leader_s, b.gap_to_leader_s, 1.0 / 60) << "tick " << rolled.world.tick();
        }
    }
}

TEST(Gaps, ARollbackInNeutralModeGivesTheSameStandingsBitForBit) {
    WorldConfig neutral;
    neutral.neutral_saves = true;
    auto level = ringLevel();
    auto run = [&](bool rollback) {
        World w(level, neutral);
        race::Standings s(level, {2});
        const VehicleId a = w.addVehicle(buggy(), w.spawnPose(0));
        const VehicleId b = w.addVehicle(buggy(), w.spawnPose(1));
        auto step = [&] {
            DriverInput in;
            in.throttle = 0.8;
            in.steer = std::sin(0.02 * static_cast<double>(w.tick()));
            w.setInput(a, in);
            in.steer = -in.steer;
            w.setInput(b, in);
            w.step();
            s.update(w);
        };
        std::vector<race::CarStanding> seen;
        for (int t = 0; t < 600; ++t) {
            if (rollback && t >= 8) {
                // Eight ticks back and the same eight again.
                const WorldSnapshot snap = w.saveState();
                for (int k = 0; k < 8; ++k) step();
                w.restoreState(snap);
            }
            step();
            for (const race::CarStanding& c : s.cars()) seen.push_back(c);
        }
        return seen;
    };
    const auto plain = run(false), rolled = run(true);
    ASSERT_EQ(plain.size(), rolled.size());
    for (std::size_t i = 0; i < plain.size(); ++i) {
        ASSERT_EQ(plain[i].position, rolled[i].position) << i;
        ASSERT_EQ(plain[i].progress_m, rolled[i].progress_m) << i;
        ASSERT_EQ(plain[i].gap_to_leader_s, rolled[i].gap_to_leader_s) << i;
        ASSERT_EQ(plain[i].wrong_way, rolled[i].wrong_way) << i;
        ASSERT_EQ(plain[i].wheels_off, rolled[i].wheels_off) << i;
    }
}

// ---- wrong way, off track ----

TEST(WrongWay, DrivingSouthOnTheEastSideForASecondIsTheWrongWay) {
    auto level = ringLevel();
    World w(level);
    race::Standings s(level);
    const VehicleId car = w.addVehicle(buggy(), Pose{{90.0, 60.0}, -physics::kPi / 2});  // facing south
    DriverInput in;
    in.throttle = 0.6;
    w.setInput(car, in);
    int first_wrong = -1;
    for (int t = 0; t < 240; ++t) {
        w.step();
        s.update(w);
        if (s.cars()[0].wrong_way && first_wrong < 0) first_wrong = t;
    }
    ASSERT_GE(first_wrong, 60) << "not before a second of it";
    EXPECT_LT(first_wrong, 120) << "it moves back faster than 1 m/s within the first second";
    EXPECT_TRUE(s.cars()[0].wrong_way);
    // Reversing south, facing north: not the wrong way (a car backing out).
    World w2(level);
    race::Standings s2(level);
    const VehicleId back = w2.addVehicle(buggy(), Pose{{90.0, 60.0}, physics::kPi / 2});
    in.reverse = true;
    w2.setInput(back, in);
    for (int t = 0; t < 240; ++t) {
        w2.step();
        s2.update(w2);
        EXPECT_FALSE(s2.cars()[0].wrong_way);
    }
    EXPECT_LT(w2.state(back).position.y, 55.0) << "it did back down the side";
}

TEST(OffTrack, AllFourWheelsOnTheGrassIsOffTrack) {
    auto level = ringLevel();
    World w(level);
    race::Standings s(level);
    const VehicleId on = w.addVehicle(buggy(), Pose{{90.0, 0.0}, physics::kPi / 2});
    const VehicleId off = w.addVehicle(buggy(), Pose{{0.0, 0.0}, 0.0});
    const VehicleId half = w.addVehicle(buggy(), Pose{{80.0, 40.0}, physics::kPi / 2});  // left wheels on the grass
    w.step();
    s.update(w);
    EXPECT_EQ(s.car(on)->wheels_off, 0);
    EXPECT_FALSE(s.car(on)->off_track);
    EXPECT_EQ(s.car(off)->wheels_off, 4);
    EXPECT_TRUE(s.car(off)->off_track);
    EXPECT_EQ(s.car(half)->wheels_off, 2);
    EXPECT_FALSE(s.car(half)->off_track);
    race::StandingsConfig two;
    two.off_track_wheels = 2;
    race::Standings strict(level, two);
    strict.update(w);
    EXPECT_TRUE(strict.car(half)->off_track);
    // Rain: the road's wet asphalt is still its asphalt by name.
    SurfaceDef wet = builtinSurface("wet_asphalt");
    w.setSurface("asphalt", wet);
    w.step();
    s.update(w);
    EXPECT_EQ(s.car(on)->wheels_off, 0);
}

}  // namespace
}  // namespace traction
