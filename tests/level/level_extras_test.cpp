// The level's optional sections a game draws or shows but never simulates:
// "scenery" (decorations of the bundled library) and "target_times" (the
// medals `traction play` judges a lap by). Old levels load as they did, new
// ones round-trip through the writer, and the medal and target formulas give
// the numbers they say (bad values: level_errors_test.cpp).
#include <gtest/gtest.h>

#include "traction/level_io.hpp"

using namespace traction;

namespace {

// A 100 m walled square with a spawn in the middle and `members` added.
std::string level(const std::string& members) {
    return std::string(R"({"format": "traction-level", "version": 1,
      "walls": [{"points": [[0, 0], [100, 0], [100, 100], [0, 100]], "loop": true}],
      "spawns": [{"position": [50, 50]}])") +
           (members.empty() ? "" : ", ") + members + "}";
}

const char* const kExtras = R"("scenery": [
      {"_c": "by the hairpin", "kind": "tree", "position": [10, 12]},
      {"kind": "stand", "position": [50, 90], "rotation_deg": 180, "scale": 1.5},
      {"kind": "tyre_stack", "position": [95, 5]},
      {"kind": "building", "position": [20, 80], "rotation_deg": -30}],
    "target_times": {"_why": "set by hand", "gold_s": 44.5, "silver_s": 50.4, "bronze_s": 63, "predicted_lap_s": 41.98, "vehicle": "buggy"})";

}  // namespace

TEST(LevelExtras, ALevelWithoutThemHasNone) {
    const LevelDef l = loadLevelText(level(""), "ok.json");
    EXPECT_TRUE(l.scenery.empty());
    EXPECT_FALSE(l.target_times.has_value());
    // And the writer adds no section it has not got.
    const std::string text = saveLevelText(l);
    EXPECT_EQ(text.find("scenery"), std::string::npos);
    EXPECT_EQ(text.find("target_times"), std::string::npos);
    for (const std::string& name : bundledLevelNames()) {
        const LevelDef b = loadLevel(name);
        EXPECT_TRUE(b.scenery.empty()) << name;
        EXPECT_FALSE(b.target_times) << name;
    }
}

TEST(LevelExtras, SceneryAndTargetTimesLoadAndRoundTrip) {
    const LevelDef l = loadLevelText(level(kExtras), "ok.json");
    ASSERT_EQ(l.scenery.size(), 4u);
    EXPECT_EQ(l.scenery[0].kind, SceneryKind::Tree);
    EXPECT_EQ(l.scenery[0].position, (Vec2{10, 12}));
    EXPECT_EQ(l.scenery[0].rotation_deg, 0.0);
    EXPECT_EQ(l.scenery[0].scale, 1.0);
    ASSERT_EQ(l.scenery[0].notes.size(), 1u);
    EXPECT_EQ(l.scenery[1].kind, SceneryKind::Stand);
    EXPECT_EQ(l.scenery[1].rotation_deg, 180.0);
    EXPECT_EQ(l.scenery[1].scale, 1.5);
    EXPECT_EQ(l.scenery[2].kind, SceneryKind::TyreStack);
    EXPECT_EQ(l.scenery[3].kind, SceneryKind::Building);
    ASSERT_TRUE(l.target_times);
    EXPECT_EQ(l.target_times->gold_s, 44.5);
    EXPECT_EQ(l.target_times->silver_s, 50.4);
    EXPECT_EQ(l.target_times->bronze_s, 63.0);
    EXPECT_EQ(l.target_times->predicted_lap_s, 41.98);
    EXPECT_EQ(l.target_times->vehicle, "buggy");
    ASSERT_EQ(l.target_times->notes.size(), 1u);

    const std::string text = saveLevelText(l);
    EXPECT_NE(text.find(R"(  "scenery": [
    {"_c": "by the hairpin", "kind": "tree", "position": [10, 12]},
    {"kind": "stand", "position": [50, 90], "rotation_deg": 180, "scale": 1.5},
    {"kind": "tyre_stack", "position": [95, 5]},
    {"kind": "building", "position": [20, 80], "rotation_deg": -30}
  ],
  "target_times": {"_why": "set by hand", "gold_s": 44.5, "silver_s": 50.4, "bronze_s": 63, "predicted_lap_s": 41.98, "vehicle": "buggy"}
}
)"),
              std::string::npos)
        << text;
    const LevelDef again = loadLevelText(text, "again.json");
    EXPECT_TRUE(again == l);
    EXPECT_EQ(saveLevelText(again), text);
}

TEST(LevelExtras, TargetTimesFromAPredictedLap) {
    // 41.98 s: gold 1.06 × = 44.4988 → 44.5, silver 1.2 × = 50.376 → 50.4,
    // bronze 1.5 × = 62.97 → 63.0 (each up to the next 0.1 s).
    const LevelTargetTimes t = targetTimesFromLap(41.98, "buggy");
    EXPECT_EQ(t.gold_s, 44.5);
    EXPECT_EQ(t.silver_s, 50.4);
    EXPECT_EQ(t.bronze_s, 63.0);
    EXPECT_EQ(t.predicted_lap_s, 41.98);
    EXPECT_EQ(t.vehicle, "buggy");
    // An exact multiple stays: 1.2 × 50 = 60.0, not 60.1.
    EXPECT_EQ(targetTimesFromLap(50.0, "").silver_s, 60.0);
    EXPECT_EQ(targetTimesFromLap(50.0, "").gold_s, 53.0);
    EXPECT_EQ(targetTimesFromLap(50.0, "").bronze_s, 75.0);
}

TEST(LevelExtras, MedalForALap) {
    LevelTargetTimes t;
    t.gold_s = 44.5;
    t.silver_s = 50.4;
    t.bronze_s = 63.0;
    EXPECT_EQ(medalFor(t, 40.0), Medal::Gold);
    EXPECT_EQ(medalFor(t, 44.5), Medal::Gold);  // equal earns it
    EXPECT_EQ(medalFor(t, 44.51), Medal::Silver);
    EXPECT_EQ(medalFor(t, 63.0), Medal::Bronze);
    EXPECT_EQ(medalFor(t, 63.01), Medal::None);
    EXPECT_EQ(medalFor(t, 0.0), Medal::None);  // no lap yet
    EXPECT_STREQ(medalName(Medal::Silver), "silver");
}
