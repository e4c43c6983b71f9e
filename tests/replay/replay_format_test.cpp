// The replay file and summary formats (docs/replay-format.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <nlohmann/json.hpp>
#include <sstream>

#include "traction/replay.hpp"
#include "traction/replay_runner.hpp"

using namespace traction;

namespace {
std::string data(const char* name) { return std::string(TRACTION_REPLAY_DATA_DIR) + "/" + name; }
}  // namespace

TEST(ReplayFormat, LoadsLevelVehiclesAndTapes) {
    const ReplayDef r = loadReplayFile(data("short_drive.json"));
    EXPECT_EQ(r.ticks, 240u);
    EXPECT_EQ(r.tick_hz, 60.0);
    ASSERT_EQ(r.cars.size(), 2u);
    EXPECT_EQ(r.cars[0].def->name, "buggy");
    EXPECT_EQ(r.cars[1].def->name, "boxster_s");  // a path relative to the replay
    EXPECT_EQ(r.cars[1].spawn, 1);
    ASSERT_EQ(r.cars[0].inputs.size(), 2u);
    EXPECT_EQ(r.cars[0].inputs[1].tick, 120u);
    EXPECT_EQ(*r.cars[0].inputs[1].steer, -0.5);
    EXPECT_EQ(r.level_def->name, "Off-road");
}

TEST(ReplayFormat, SaveLoadsBackToTheSameRun) {
    const ReplayDef r = loadReplayFile(data("short_drive.json"));
    const std::string text = saveReplay(r);
    const ReplayDef again = loadReplayText(text, "again.json", std::string(TRACTION_REPLAY_DATA_DIR));
    EXPECT_EQ(saveReplay(again), text);
    EXPECT_EQ(runReplay(again).state_hash, runReplay(r).state_hash);
}

TEST(ReplayFormat, SummaryJsonHasTheDocumentedFields) {
    const RunSummary s = runReplay(loadReplayFile(data("short_drive.json")));
    const auto j = nlohmann::json::parse(summaryJson(s));
    for (const char* k : {"ticks", "tick_hz", "time_s", "state_hash", "cars"}) EXPECT_TRUE(j.contains(k)) << k;
    EXPECT_EQ(j["ticks"], 240);
    EXPECT_EQ(j["state_hash"].get<std::string>().size(), 16u);
    EXPECT_DOUBLE_EQ(j["time_s"].get<double>(), 4.0);
    const auto& car = j["cars"][0];
    for (const char* k : {"vehicle", "final", "max_speed_kmh", "distance_m", "checkpoints", "laps"})
        EXPECT_TRUE(car.contains(k)) << k;
    for (const char* k : {"x", "y", "heading_deg", "speed_kmh"}) EXPECT_TRUE(car["final"].contains(k)) << k;
    EXPECT_GT(car["max_speed_kmh"].get<double>(), 20.0);
    EXPECT_TRUE(car["laps"].is_array());
}

TEST(ReplayFormat, TelemetryHeaderHasTheDocumentedColumns) {
    std::ostringstream csv;
    TelemetryWriter tw(csv);
    tw.header();
    const std::string h = csv.str();
    for (const char* c : {"tick,car,x,y,heading_deg,speed_kmh,rpm,gear,throttle,brake,steer",
                          "fl_surface", "fr_load_n", "rl_slip_deg", "rr_saturated",
                          ",rr_spin_rad_s,yaw_rate_deg_s,vx_mps,vy_mps,beta_deg,ax_mps2,ay_mps2,fl_slip_ratio,"
                          "fr_slip_ratio,rl_slip_ratio,rr_slip_ratio,fl_slip_speed_mps,fr_slip_speed_mps,rl_slip_speed_mps,"
                          "rr_slip_speed_mps,fl_steer_deg,fr_steer_deg,rl_steer_deg,rr_steer_deg,fl_drive_nm,fr_drive_nm,"
                          "rl_drive_nm,rr_drive_nm,fl_brake_nm,fr_brake_nm,rl_brake_nm,rr_brake_nm,fl_aligning_nm,"
                          "fr_aligning_nm,rl_aligning_nm,rr_aligning_nm,steering_wheel_deg\n"})
        EXPECT_NE(h.find(c), std::string::npos) << c;
}

TEST(ReplayFormat, TelemetryRowsCarryTheDynamicsInTheirColumns) {
    const ReplayDef r = loadReplayFile(std::string(TRACTION_REPLAYS_DIR) + "/offroad_drift.json");
    std::ostringstream csv;
    TelemetryWriter tw(csv);
    runReplay(r, &tw);  // the header, then a row a tick
    std::istringstream in(csv.str());
    std::string line;
    std::getline(in, line);
    auto split = [](const std::string& l) {
        std::vector<std::string> out;
        std::string cell;
        std::istringstream cs(l);
        while (std::getline(cs, cell, ',')) out.push_back(cell);
        return out;
    };
    const std::vector<std::string> head = split(line);
    auto col = [&](const char* name) {
        const auto it = std::find(head.begin(), head.end(), name);
        EXPECT_NE(it, head.end()) << name;
        return static_cast<std::size_t>(it - head.begin());
    };
    const std::size_t yaw = col("yaw_rate_deg_s"), beta = col("beta_deg"), ay = col("ay_mps2");
    const std::size_t fl_steer = col("fl_steer_deg"), fr_steer = col("fr_steer_deg"), rl_steer = col("rl_steer_deg");
    const std::size_t fl_drive = col("fl_drive_nm"), rl_drive = col("rl_drive_nm"), fl_lat = col("fl_force_lat_n");
    const std::size_t fl_align = col("fl_aligning_nm"), wheel = col("steering_wheel_deg");
    double max_wheel = 0.0;
    double max_yaw = 0.0, max_beta = 0.0, max_ay = 0.0, max_ackermann = 0.0, max_rear_drive = 0.0, max_align = 0.0;
    std::size_t rows = 0;
    while (std::getline(in, line)) {
        const std::vector<std::string> v = split(line);
        ASSERT_EQ(v.size(), head.size()) << line;
        max_yaw = std::max(max_yaw, std::fabs(std::stod(v[yaw])));
        max_beta = std::max(max_beta, std::fabs(std::stod(v[beta])));
        max_ay = std::max(max_ay, std::fabs(std::stod(v[ay])));
        // The road wheels: the fronts steer, each at its own angle (Ackermann),
        // the rears never; the buggy drives its rears only.
        max_ackermann = std::max(max_ackermann, std::fabs(std::stod(v[fl_steer]) - std::stod(v[fr_steer])));
        max_wheel = std::max(max_wheel, std::fabs(std::stod(v[wheel])));
        EXPECT_EQ(std::stod(v[rl_steer]), 0.0);
        EXPECT_EQ(std::stod(v[fl_drive]), 0.0);
        max_rear_drive = std::max(max_rear_drive, std::stod(v[rl_drive]));
        // The aligning moment turns the tyre back against its side force.
        const double m = std::stod(v[fl_align]), f = std::stod(v[fl_lat]);
        EXPECT_LE(m * f, 0.0) << line;
        max_align = std::max(max_align, std::fabs(m));
        ++rows;
    }
    EXPECT_GT(max_ackermann, 0.5) << "deg between the front wheels at lock";
    // The buggy's ratio is the default 16: a drift's counter-steer of 10°
    // at the road wheels is 160° at the rim, never past 15° lock's 240°.
    EXPECT_GT(max_wheel, 100.0) << "deg at the steering wheel";
    EXPECT_LE(max_wheel, 15.0 * 16.0 + 0.01) << "deg";
    EXPECT_GT(max_rear_drive, 100.0) << "N·m through a rear half-shaft";
    EXPECT_GT(max_align, 10.0) << "N·m";
    EXPECT_LT(max_align, 400.0) << "N·m: a car tyre's, not a truck's";
    EXPECT_EQ(rows, r.ticks);
    EXPECT_GT(max_yaw, 30.0) << "deg/s: the drift turns";
    EXPECT_GT(max_beta, 20.0) << "deg: and slides";
    EXPECT_GT(max_ay, 3.0) << "m/s²";
}

TEST(ReplayFormat, ExpectationsPassAndFail) {
    ReplayDef r = loadReplayFile(data("short_drive.json"));
    ReplayExpect e;
    ReplayCarExpect c;
    c.max_speed_kmh = ExpectRange{20.0, 200.0};
    c.laps = 0;
    e.cars.push_back(c);
    e.state_hash = 0x1234;  // surely wrong
    r.expect = e;
    const RunSummary s = runReplay(r);
    ASSERT_EQ(s.expects.size(), 3u);
    EXPECT_FALSE(s.passed());
    EXPECT_EQ(s.expects[0].name, "state_hash");
    EXPECT_FALSE(s.expects[0].passed);
    EXPECT_TRUE(s.expects[1].passed) << s.expects[1].detail;
    EXPECT_TRUE(s.expects[2].passed) << s.expects[2].detail;
}

TEST(ReplayFormat, HashHex) {
    EXPECT_EQ(hashToHex(0x0123456789abcdefull), "0123456789abcdef");
    EXPECT_EQ(hashToHex(1), "0000000000000001");
}

namespace traction {
namespace {

// loadReplay finds a bundled replay by name as loadLevel finds a level
// (issue 31, item 8), and the list of names is the folder's.
TEST(BundledReplays, AreFoundByName) {
    std::vector<std::string> files;
    for (const auto& e : std::filesystem::directory_iterator(TRACTION_BUNDLED_REPLAYS_DIR))
        if (e.path().extension() == ".json") files.push_back(e.path().stem().string());
    std::sort(files.begin(), files.end());
    std::vector<std::string> names = bundledReplayNames();
    std::sort(names.begin(), names.end());
    EXPECT_EQ(names, files);
    for (const std::string& name : bundledReplayNames()) {
        const ReplayDef by_name = loadReplay(name);
        const ReplayDef by_path = loadReplayFile(std::string(TRACTION_BUNDLED_REPLAYS_DIR) + "/" + name + ".json");
        EXPECT_EQ(saveReplay(by_name), saveReplay(by_path)) << name;
        EXPECT_GT(by_name.ticks, 1000u) << name;
    }
}

TEST(BundledReplays, AMissingNameIsALoadErrorNamingIt) {
    try {
        loadReplay("no_such_replay");
        ADD_FAILURE() << "no such replay";
    } catch (const LoadError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("replays/no_such_replay.json"), std::string::npos) << m;
        EXPECT_NE(m.find("replay"), std::string::npos) << m;
    }
}

}  // namespace
}  // namespace traction
