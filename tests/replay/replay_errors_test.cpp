// Bad replays: each error names the replay file and the JSON path.
#include <gtest/gtest.h>

#include "traction/replay.hpp"

using namespace traction;

namespace {

const std::string kDir = TRACTION_REPLAY_DATA_DIR;

std::string errorOf(const std::string& text) {
    try {
        loadReplayText(text, "bad.json", kDir);
    } catch (const LoadError& e) {
        EXPECT_EQ(e.file(), "bad.json");
        return e.what();
    }
    ADD_FAILURE() << "no error for: " << text;
    return "";
}

// A valid replay with `car` as its one car and `extra` top-level members.
std::string replay(const std::string& car, const std::string& extra = "") {
    return R"({"format": "traction-replay", "version": 1, "level": "../../../levels/city.json",
               "tick_hz": 60, "ticks": 600, )" + extra + R"("cars": [)" + car + "]}";
}

const std::string kCar = R"({"vehicle": "buggy", "spawn": 0, "inputs": [{"tick": 0, "throttle": 1}]})";

}  // namespace

TEST(ReplayErrors, ValidReplayLoads) { EXPECT_NO_THROW(loadReplayText(replay(kCar), "ok.json", kDir)); }

TEST(ReplayErrors, MissingLevel) {
    const std::string e = errorOf(R"({"format": "traction-replay", "version": 1, "level": "nowhere.json",
        "ticks": 10, "cars": [{"vehicle": "buggy"}]})");
    EXPECT_EQ(e.rfind("bad.json: /level: cannot load level \"nowhere.json\": ", 0), 0u) << e;
    EXPECT_NE(e.find("cannot open"), std::string::npos) << e;
}

TEST(ReplayErrors, InvalidLevel) {
    const std::string e = errorOf(R"({"format": "traction-replay", "version": 1, "level": "broken_level.json",
        "ticks": 10, "cars": [{"vehicle": "buggy"}]})");
    EXPECT_EQ(e.rfind("bad.json: /level: cannot load level \"broken_level.json\": ", 0), 0u) << e;
    EXPECT_NE(e.find("broken_level.json: /regions/0/surface"), std::string::npos) << e;
}

TEST(ReplayErrors, UnknownVehicle) {
    const std::string e = errorOf(replay(R"({"vehicle": "tank", "spawn": 0})"));
    EXPECT_EQ(e.rfind("bad.json: /cars/0/vehicle: cannot load vehicle \"tank\": vehicles/tank.json: no bundled vehicle", 0), 0u) << e;
}

TEST(ReplayErrors, SpawnOutOfRange) {
    EXPECT_EQ(errorOf(replay(R"({"vehicle": "buggy", "spawn": 9})")),
              "bad.json: /cars/0/spawn: spawn 9 is out of range: the level has 4 spawns (0..3)");
}

TEST(ReplayErrors, TicksMustIncrease) {
    EXPECT_EQ(errorOf(replay(R"({"vehicle": "buggy", "inputs": [{"tick": 0, "throttle": 1},
                                 {"tick": 300, "steer": -0.5}, {"tick": 300, "brake": 1}]})")),
              "bad.json: /cars/0/inputs/2/tick: ticks must strictly increase: 300 follows 300");
    EXPECT_EQ(errorOf(replay(R"({"vehicle": "buggy", "inputs": [{"tick": 700, "throttle": 1}]})")),
              "bad.json: /cars/0/inputs/0/tick: tick 700 is past the replay's end (ticks 600)");
}

TEST(ReplayErrors, ControlOutOfRange) {
    EXPECT_EQ(errorOf(replay(R"({"vehicle": "buggy", "inputs": [{"tick": 0, "throttle": 1.5}]})")),
              "bad.json: /cars/0/inputs/0/throttle: must be within [0, 1], got 1.5");
    EXPECT_EQ(errorOf(replay(R"({"vehicle": "buggy", "inputs": [{"tick": 0, "steer": -2}]})")),
              "bad.json: /cars/0/inputs/0/steer: must be within [-1, 1], got -2");
}

TEST(ReplayErrors, UnknownControl) {
    EXPECT_EQ(errorOf(replay(R"({"vehicle": "buggy", "inputs": [{"tick": 0, "nitro": 1}]})")),
              "bad.json: /cars/0/inputs/0/nitro: unknown key \"nitro\"");
    EXPECT_EQ(errorOf(replay(R"({"vehicle": "buggy", "inputs": [{"tick": 0, "shift": 1}]})")),
              "bad.json: /cars/0/inputs/0/shift: a shift request needs a manual gearbox (this vehicle is automatic)");
}

TEST(ReplayErrors, WrongFormatOrVersion) {
    EXPECT_EQ(errorOf(R"({"format": "traction-level", "version": 1})"),
              "bad.json: /format: expected \"traction-replay\", got \"traction-level\"");
    EXPECT_EQ(errorOf(R"({"format": "traction-replay", "version": 3})"),
              "bad.json: /version: unsupported version 3 (this build reads 1..2)");
}

TEST(ReplayErrors, NotJsonAndMissingFile) {
    const std::string e = errorOf("{\"format\": \"traction-replay\",\n \"version\": 1 \"level\"}");
    EXPECT_EQ(e.rfind("bad.json: 2:21: not valid JSON", 0), 0u) << e;  // the end of the token it tripped on
    try {
        loadReplayFile("/nonexistent/r.json");
        FAIL();
    } catch (const LoadError& err) {
        EXPECT_EQ(std::string(err.what()), "/nonexistent/r.json: cannot open: No such file or directory");
    }
}

TEST(ReplayErrors, TickRateAndTicksAreChecked) {
    EXPECT_EQ(errorOf(R"({"format": "traction-replay", "version": 1, "level": "../../../levels/city.json",
        "tick_hz": 10, "ticks": 600, "cars": [{"vehicle": "buggy"}]})"),
              "bad.json: /tick_hz: must be within [30, 2000], got 10");
    EXPECT_EQ(errorOf(replay(R"({"vehicle": "buggy", "inputs": [{"tick": 18446744073709551615, "throttle": 1}]})")),
              "bad.json: /cars/0/inputs/0/tick: tick 1.8446744073709552e+19 is past the replay's end (ticks 600)");
    EXPECT_EQ(errorOf(replay(R"({"vehicle": "buggy", "inputs": [{"tick": -3, "throttle": 1}]})")),
              "bad.json: /cars/0/inputs/0/tick: must be >= 0, got -3");
}

TEST(ReplayErrors, ExpectBlockIsChecked) {
    EXPECT_EQ(errorOf(replay(kCar, R"("expect": {"state_hash": "xyz"}, )")),
              "bad.json: /expect/state_hash: expected 16 lower-case hex digits, got \"xyz\"");
    EXPECT_EQ(errorOf(replay(kCar, R"("expect": {"cars": [{"laps": 1, "podium": true}]}, )")),
              "bad.json: /expect/cars/0/podium: unknown key \"podium\"");
    EXPECT_EQ(errorOf(replay(kCar, R"("expect": {"cars": [{"final_surface": "lava"}]}, )")),
              "bad.json: /expect/cars/0/final_surface: unknown surface \"lava\" (not in the level)");
}
