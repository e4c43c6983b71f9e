// Races of AI drivers (traction/race.hpp): the grid, every car finishing, the
// replay playing back to the race's hash, determinism, tick rates, and the
// replay format's start poses.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "traction/level_geometry.hpp"
#include "traction/level_io.hpp"
#include "traction/race.hpp"
#include "traction/replay_runner.hpp"
#include "traction/vehicle_io.hpp"

namespace traction {
namespace {

struct Setup {
    std::shared_ptr<const LevelDef> level = std::make_shared<const LevelDef>(loadLevel("city"));
    std::shared_ptr<const VehicleDef> vehicle = std::make_shared<const VehicleDef>(loadVehicle("buggy"));
    std::shared_ptr<const RaceCourse> course = computeCourse(*level, *vehicle);
};

const Setup& setup() {
    static const Setup s;
    return s;
}

RaceResult race(int cars, int laps, double tick_hz = 60.0, std::uint64_t seed = 1) {
    RaceConfig cfg;
    cfg.cars = cars;
    cfg.laps = laps;
    cfg.tick_hz = tick_hz;
    cfg.seed = seed;
    return runRace("city", setup().level, "buggy", setup().vehicle, cfg, setup().course);
}

TEST(RaceGrid, SpawnsFirstThenRowsBehindClearOfWallsAndEachOther) {
    const std::vector<Pose> grid = gridPoses(*setup().level, setup().course->line, *setup().vehicle, 10);
    ASSERT_EQ(grid.size(), 10u);
    for (int i = 0; i < 4; ++i) EXPECT_EQ(grid[static_cast<std::size_t>(i)].position, setup().level->spawns[static_cast<std::size_t>(i)].position);
    for (std::size_t i = 0; i < grid.size(); ++i) {
        double wall = 1e300;
        for (const LevelWall& w : setup().level->walls)
            for (std::size_t k = 0; k < w.points.size(); ++k)
                wall = std::min(wall, distanceToSegment(grid[i].position, w.points[k], w.points[(k + 1) % w.points.size()]));
        EXPECT_GT(wall, 0.5 * setup().vehicle->body.width_m + 0.5) << "car " << i;
        for (std::size_t j = 0; j < i; ++j)
            EXPECT_GT((grid[i].position - grid[j].position).length(), setup().vehicle->body.width_m + 0.5)
                << "cars " << j << " and " << i;
    }
}

TEST(Race, SixCarsThreeLapsEveryCarFinishesAndNoneIsStuckLong) {
    const RaceResult r = race(6, 3);
    EXPECT_TRUE(r.all_finished()) << raceTable(r);
    for (const RaceCarResult& c : r.cars) {
        EXPECT_EQ(c.laps, 3) << "car " << c.car << ": " << c.why_not;
        EXPECT_LE(c.stuck_s, 5.0) << "car " << c.car;
    }
    // The winner's best lap is near the prediction (a pack costs a little).
    const RaceCarResult& winner = r.cars[static_cast<std::size_t>(r.order[0])];
    EXPECT_NEAR(winner.best_lap_s, r.predicted_lap_s, 0.08 * r.predicted_lap_s);
    // Positions 1..6, each once, in the order of the finish.
    for (std::size_t k = 0; k < r.order.size(); ++k) EXPECT_EQ(r.cars[static_cast<std::size_t>(r.order[k])].position, static_cast<int>(k) + 1);
    for (std::size_t k = 1; k < r.order.size(); ++k)
        EXPECT_GE(r.cars[static_cast<std::size_t>(r.order[k])].total_s, r.cars[static_cast<std::size_t>(r.order[k - 1])].total_s);
}

// Six and eight cars, three laps, on every bundled level and every test level
// without a driving line: every car home, none stuck more than 5 s in all
// (RaceDriver::stuckSeconds: backing out and the watchdog's windows), and
// the same race at 120 Hz gives the same best lap within 2 %.
struct RaceCase {
    const char* level;
    int cars;
};

void PrintTo(const RaceCase& c, std::ostream* os) { *os << c.level << ", " << c.cars << " cars"; }

class PackRace : public ::testing::TestWithParam<RaceCase> {};

TEST_P(PackRace, EveryCarFinishesNoneIsStuckMoreThanFiveSecondsAnd120HzAgrees) {
    const std::string name = GetParam().level;
    const bool bundled = name == "city" || name == "offroad" || name == "snow";
    const std::string ref = bundled ? name : std::string(TRACTION_DRIVER_LEVELS_DIR) + "/" + name + ".json";
    auto level = std::make_shared<const LevelDef>(loadLevel(ref));
    auto course = computeCourse(*level, *setup().vehicle);
    RaceConfig cfg;
    cfg.cars = GetParam().cars;
    cfg.laps = 3;
    const RaceResult r = runRace(ref, level, "buggy", setup().vehicle, cfg, course);
    EXPECT_TRUE(r.all_finished()) << raceTable(r);
    for (const RaceCarResult& c : r.cars) EXPECT_LE(c.stuck_s, 5.0) << name << " car " << c.car << "\n" << raceTable(r);
    cfg.tick_hz = 120.0;
    const RaceResult fine = runRace(ref, level, "buggy", setup().vehicle, cfg, course);
    EXPECT_TRUE(fine.all_finished()) << raceTable(fine);
    // The field's pace: the median of the cars' best laps (one car's best
    // in a pack can be a lap in another's slipstream or a pass that came off).
    auto best = [](const RaceResult& x) {
        std::vector<double> b;
        for (const RaceCarResult& c : x.cars)
            if (c.best_lap_s > 0.0) b.push_back(c.best_lap_s);
        std::sort(b.begin(), b.end());
        return b.empty() ? 1e9 : b[b.size() / 2];
    };
    EXPECT_NEAR(best(fine), best(r), 0.02 * best(r)) << raceTable(r) << raceTable(fine);
}

INSTANTIATE_TEST_SUITE_P(Levels, PackRace,
                         ::testing::Values(RaceCase{"city", 8}, RaceCase{"offroad", 8}, RaceCase{"snow", 8},
                                           RaceCase{"twisty", 8}, RaceCase{"mud_band", 8},
                                           RaceCase{"ice_hairpin", 8}, RaceCase{"narrow_obstacles", 8},
                                           RaceCase{"city", 6}, RaceCase{"offroad", 6}, RaceCase{"snow", 6},
                                           RaceCase{"twisty", 6}, RaceCase{"mud_band", 6},
                                           RaceCase{"ice_hairpin", 6}, RaceCase{"narrow_obstacles", 6}),
                         [](const ::testing::TestParamInfo<RaceCase>& i) {
                             return std::string(i.param.level) + "_" + std::to_string(i.param.cars) + "_cars";
                         });

// A passage 4.5 m wide (2.1 car widths) for 20 m on a straight (issue 30
// point 3): six cars, two laps, single file through it, every car home.
// (Refused as "no way for a car 2.1 m wide" before; side by side at its
// mouth the car behind along the lap gives way, level the higher number.)
TEST(NarrowPassage, SixCarsFinishTwoLapsThroughAPassageOf4Point5Metres) {
    const std::string ref = std::string(TRACTION_DRIVER_LEVELS_DIR) + "/narrow_passage.json";
    auto level = std::make_shared<const LevelDef>(loadLevel(ref));
    auto course = computeCourse(*level, *setup().vehicle);
    RaceConfig cfg;
    cfg.cars = 6;
    cfg.laps = 2;
    const RaceResult r = runRace(ref, level, "buggy", setup().vehicle, cfg, course);
    EXPECT_TRUE(r.all_finished()) << raceTable(r);
    for (const RaceCarResult& c : r.cars) EXPECT_LE(c.stuck_s, 10.0) << "car " << c.car << "\n" << raceTable(r);
    std::printf("%s", raceTable(r).c_str());
}

// Racing AI v2's first test (issue 30): two cars, a skill-0 driver on the
// first spawn ahead of a skill-1 driver, 5 laps, on every bundled level and
// the test levels with room to pass: the faster driver gets by and wins,
// with its pass counted (the overtakes) and without spending laps stuck.
// Not yet on snow (no passing where μ_road ahead is 0.3 or less: allowed
// at 0.15, a passing car ran into the powder and was stuck 106 s), nor on
// twisty, ice_hairpin and narrow_obstacles: there it pulls out ~10 m back
// and cannot gain a car's length on a line beside the racing line before
// the room or its 10 s run out (docs/ai.md, "Known limits").
class SkillPass : public ::testing::TestWithParam<const char*> {};

TEST_P(SkillPass, TheSkillOneCarBehindASkillZeroCarPassesItAndWins) {
    const std::string name = GetParam();
    const bool bundled = name == "city" || name == "offroad" || name == "snow";
    const std::string ref = bundled ? name : std::string(TRACTION_DRIVER_LEVELS_DIR) + "/" + name + ".json";
    auto level = std::make_shared<const LevelDef>(loadLevel(ref));
    RaceConfig cfg;
    cfg.cars = 2;
    cfg.laps = 5;
    cfg.skills = {0.0, 1.0};
    // Behind it: car 1 on the first spawn, car 2 on the first grid place
    // behind the spawns (a level's spawns may be side by side).
    const auto course = computeCourse(*level, *setup().vehicle);
    const std::size_t behind = std::max<std::size_t>(1, level->spawns.size());
    const std::vector<Pose> grid = gridPoses(*level, course->line, *setup().vehicle, static_cast<int>(behind) + 1);
    cfg.starts = {grid[0], grid[behind]};
    const RaceResult r = runRace(ref, level, "buggy", setup().vehicle, cfg, course);
    ASSERT_TRUE(r.all_finished()) << raceTable(r);
    EXPECT_EQ(r.order[0], 1) << raceTable(r);
    EXPECT_GE(r.cars[1].overtakes, 1) << raceTable(r);
    EXPECT_LE(r.cars[1].stuck_s, 5.0) << raceTable(r);
}

INSTANTIATE_TEST_SUITE_P(Levels, SkillPass,
                         ::testing::Values("city", "offroad", "mud_band", "twisty"));

// The issue's race: 8 cars on a reverse grid of skills 0..1 (the slowest on
// the first spawn), 4 laps, three seeds (one race is one draw of the
// drivers' mistakes and wander). Every car home; in each race at least 6 of
// the 28 pairs of cars in another order at the finish than at the end of
// lap 1; the Spearman correlation of skill with finishing place -0.5 or
// less on the mean of the three (the faster cars come through the field).
class ReverseGrid : public ::testing::TestWithParam<const char*> {};

TEST_P(ReverseGrid, TheFasterCarsComeThroughTheField) {
    auto level = std::make_shared<const LevelDef>(loadLevel(GetParam()));
    const auto course = computeCourse(*level, *setup().vehicle);
    double rho_sum = 0.0;
    std::string tables;
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        RaceConfig cfg;
        cfg.cars = 8;
        cfg.laps = 4;
        cfg.seed = seed;
        for (int k = 0; k < 8; ++k) cfg.skills.push_back(k / 7.0);
        const RaceResult r = runRace(GetParam(), level, "buggy", setup().vehicle, cfg, course);
        ASSERT_TRUE(r.all_finished()) << raceTable(r);
        ASSERT_FALSE(r.lap_chart.empty());
        const std::vector<int>& lap1 = r.lap_chart[0];
        ASSERT_EQ(lap1.size(), 8u);
        auto place = [](const std::vector<int>& order, int car) {
            return static_cast<int>(std::find(order.begin(), order.end(), car) - order.begin());
        };
        const std::vector<int>& finish = r.order;  // (car indices, as the lap chart's)
        int changed = 0;
        for (std::size_t a = 0; a < 8; ++a)
            for (std::size_t b = a + 1; b < 8; ++b)
                changed += (place(lap1, lap1[a]) < place(lap1, lap1[b])) != (place(finish, lap1[a]) < place(finish, lap1[b]));
        // Skill rises with the grid place here, so its rank is the car's index (from 0).
        double d2 = 0.0;
        for (const RaceCarResult& c : r.cars) {
            const double dr = static_cast<double>(c.car) - static_cast<double>(c.position - 1);
            d2 += dr * dr;
        }
        const double rho = 1.0 - 6.0 * d2 / (8.0 * 63.0);
        rho_sum += rho;
        tables += "seed " + std::to_string(seed) + ": pairs changed " + std::to_string(changed) + ", Spearman " +
                  std::to_string(rho) + "\n" + raceTable(r);
        EXPECT_GE(changed, 6) << "seed " << seed << "\n" << raceTable(r);
    }
    EXPECT_LE(rho_sum / 3.0, -0.5) << tables;
}

INSTANTIATE_TEST_SUITE_P(Levels, ReverseGrid, ::testing::Values("city", "offroad"));

TEST(Race, TheReplayPlaysBackToTheRacesHashAndPassesItsExpectBlock) {
    const RaceResult r = race(6, 1);
    ASSERT_TRUE(r.replay.expect.has_value());
    // Through the file format, as `traction run` would read it.
    const ReplayDef back = loadReplayText(saveReplay(r.replay), "race.json", ".");
    const RunSummary s = runReplay(back);
    EXPECT_EQ(s.state_hash, r.state_hash);
    EXPECT_TRUE(s.passed());
    // Cars 4 and 5 started behind the spawns, at poses the file carries.
    EXPECT_FALSE(back.cars[3].start.has_value());
    ASSERT_TRUE(back.cars[4].start.has_value());
    EXPECT_EQ(back.cars[4].start->position, r.replay.cars[4].start->position);
    for (std::size_t i = 0; i < s.cars.size(); ++i) EXPECT_EQ(s.cars[i].lap_times_s, r.cars[i].lap_times_s);
}

TEST(Race, IsDeterministicTheSameHashTwiceAndTheSeedVariesIt) {
    RaceConfig cfg;
    cfg.cars = 4;
    cfg.laps = 1;
    cfg.skill = 0.6;  // a skill below 1: the seeded wander comes in
    auto run = [&](std::uint64_t seed) {
        cfg.seed = seed;
        return runRace("city", setup().level, "buggy", setup().vehicle, cfg, setup().course).state_hash;
    };
    EXPECT_EQ(run(7), run(7));
    EXPECT_NE(run(7), run(8));
}

TEST(Race, LapTimesAt60And120HzAgreeWithinTwoPercent) {
    const RaceResult a = race(6, 2, 60.0), b = race(6, 2, 120.0);
    ASSERT_TRUE(a.all_finished());
    ASSERT_TRUE(b.all_finished());
    double best_a = 1e9, best_b = 1e9;
    for (const RaceCarResult& c : a.cars) best_a = std::min(best_a, c.best_lap_s);
    for (const RaceCarResult& c : b.cars) best_b = std::min(best_b, c.best_lap_s);
    EXPECT_NEAR(best_b, best_a, 0.02 * best_a);
}

TEST(Race, InTheRainEveryCarReplansFinishesAndCrashesAboutAsOftenAsDry) {
    RaceConfig cfg;
    cfg.cars = 6;
    cfg.laps = 2;
    const RaceResult dry = runRace("city", setup().level, "buggy", setup().vehicle, cfg, setup().course);
    SurfaceDef wet = builtinSurface("wet_asphalt");
    wet.name = "asphalt";
    std::uint64_t rained = 0;
    cfg.after_tick = [&](World& w) {
        // Rain once the leader has done a lap.
        if (rained != 0) return;
        for (VehicleId id : w.vehicles())
            if (w.progress(id).laps >= 1) {
                w.setSurface("asphalt", wet);
                rained = w.tick();
                return;
            }
    };
    const RaceResult rain = runRace("city", setup().level, "buggy", setup().vehicle, cfg, setup().course);
    ASSERT_GT(rained, 0u);
    EXPECT_TRUE(rain.all_finished()) << raceTable(rain);
    // Crashes into walls and obstacles (closing faster than 3 m/s), from 6 s
    // after the rain on: a car already inside its wet braking distance of a
    // bend when the rain falls (79 m from 30 m/s against 50 m dry) cannot stop
    // in time whatever it does, so those first seconds are not counted (6 s:
    // a car caught beside another on the inside of a bend at 21 m/s slides
    // 18 m wide and rolls into the wall there at 5.5 m/s 5.2 s after the rain).
    // The issue's test: no car hits a wall in the wet that it did not hit dry.
    auto crashes = [&](const RaceCarResult& c) {
        std::vector<std::pair<int, std::uint32_t>> hit;
        for (const RaceCarResult::Impact& i : c.wall_impacts)
            if (i.tick >= rained + 6 * 60 && i.approach_mps >= 3.0)
                hit.emplace_back(static_cast<int>(i.body.kind), static_cast<std::uint32_t>(i.body.id));
        std::sort(hit.begin(), hit.end());
        hit.erase(std::unique(hit.begin(), hit.end()), hit.end());
        return hit;
    };
    for (const RaceCarResult& c : rain.cars) EXPECT_GE(c.replans, 1) << "car " << c.car << " noticed the rain";
    for (std::size_t i = 0; i < rain.cars.size(); ++i) {
        const auto wet_hits = crashes(rain.cars[i]), dry_hits = crashes(dry.cars[i]);
        for (const auto& h : wet_hits)
            EXPECT_TRUE(std::binary_search(dry_hits.begin(), dry_hits.end(), h))
                << "car " << i << " hit body " << h.second << " (kind " << h.first << ") in the wet only\nwet\n"
                << raceTable(rain) << "dry\n" << raceTable(dry);
    }
    // Slower in the wet: the winner's second lap.
    const RaceCarResult& w_dry = dry.cars[static_cast<std::size_t>(dry.order[0])];
    const RaceCarResult& w_wet = rain.cars[static_cast<std::size_t>(rain.order[0])];
    EXPECT_GT(w_wet.lap_times_s.back(), w_dry.lap_times_s.back() + 2.0);
}

TEST(ReplayStart, ACarsStartPoseRoundTripsAndABadOneIsNamed) {
    ReplayDef r;
    r.level = "city";
    r.level_def = setup().level;
    r.ticks = 10;
    ReplayCar c;
    c.vehicle = "buggy";
    c.def = setup().vehicle;
    c.start = ReplayStart{{40.25, 12.125}, -3.5, std::nullopt};
    r.cars.push_back(c);
    const std::string text = saveReplay(r);
    EXPECT_NE(text.find("\"start\": {\"position\":[40.25,12.125],\"heading_deg\":-3.5}"), std::string::npos) << text;
    const ReplayDef back = loadReplayText(text, "r.json", ".");
    ASSERT_TRUE(back.cars[0].start.has_value());
    EXPECT_EQ(back.cars[0].start->position, (Vec2{40.25, 12.125}));
    EXPECT_EQ(back.cars[0].start->heading_deg, -3.5);
    ReplayPlayback play(back);
    EXPECT_EQ(play.world().state(play.vehicles()[0]).position.x, 40.25);
    // Without one the car starts at its spawn, as before.
    const std::string old_style =
        R"({"format": "traction-replay", "version": 1, "level": "city", "ticks": 5, "cars": [{"vehicle": "buggy", "spawn": 1}]})";
    EXPECT_FALSE(loadReplayText(old_style, "old.json", ".").cars[0].start.has_value());
    const std::string bad =
        R"({"format": "traction-replay", "version": 1, "level": "city", "ticks": 5, "cars": [{"vehicle": "buggy", "start": {"position": [1, 2], "heading_deg": 9000}}]})";
    try {
        loadReplayText(bad, "bad.json", ".");
        FAIL() << "no error";
    } catch (const LoadError& e) {
        EXPECT_NE(std::string(e.what()).find("/cars/0/start/heading_deg"), std::string::npos) << e.what();
    }
}

// Issue 37, point 2: every car of a grid longer than the level's spawns
// starts where it fits (the racing line's rows can touch a wall on a bend or
// a narrow street: such a car moves to the nearest free place, this side of
// the walls), and a car larger than a spawn is refused by name.
TEST(RaceGrid, EveryCarOfALongGridStartsWhereItFitsAndAHugeOneIsRefused) {
    for (const int cars : {24, 64}) {
        RaceConfig cfg;
        cfg.cars = cars;
        cfg.laps = 1;
        const Race race("city", setup().level, "buggy", setup().vehicle, cfg, setup().course);
        const World& w = race.world();
        ASSERT_EQ(w.vehicles().size(), static_cast<std::size_t>(cars));
        for (VehicleId id : w.vehicles()) {
            const VehicleState& s = w.state(id);
            EXPECT_EQ(w.overlapsAt(*setup().vehicle, Pose{s.position, s.heading_rad}),
                      (std::vector<BodyRef>{{BodyKind::Vehicle, id}}))
                << "car " << id << " of " << cars << " at " << s.position.x << ", " << s.position.y;
        }
    }
    auto huge = std::make_shared<VehicleDef>(*setup().vehicle);
    huge->body.length_m = 60.0;
    huge->body.width_m = 30.0;
    RaceConfig cfg;
    cfg.cars = 2;
    try {
        Race("city", setup().level, "huge", huge, cfg, setup().course);
        ADD_FAILURE() << "no std::invalid_argument";
    } catch (const std::invalid_argument& e) {
        EXPECT_EQ(std::string(e.what()).rfind("race: car 1 (huge) at spawn 0: World::addVehicle: a \"buggy\" (60 x 30 m) "
                                              "does not fit at (70, 8): it overlaps wall id 0",
                                              0),
                  0u)
            << e.what();
    }
}

}  // namespace
}  // namespace traction
