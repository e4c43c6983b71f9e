// The level generator (traction/level_generate.hpp): a pure function of its
// options; every level valid and without a drivability warning, of the
// length asked, with its style's surfaces; the same bytes as the table below,
// which both the GCC build and the Clang (sanitizer) build check, so a seed
// gives the same file whichever compiler built the library.
#include <gtest/gtest.h>

#include <cstdint>
#include <set>
#include <stdexcept>
#include <string>

#include "traction/level_drivability.hpp"
#include "traction/level_generate.hpp"
#include "traction/level_io.hpp"

using namespace traction;

namespace {

std::uint64_t fnv1a(const std::string& s) {
    std::uint64_t h = 0xcbf29ce484222325ULL;
    for (unsigned char c : s) h = (h ^ c) * 0x100000001b3ULL;
    return h;
}

std::string text(std::uint64_t seed, TrackStyle style, double length = 0.0) {
    return saveLevelText(generateLevel({seed, style, length}));
}

double lapLength(const LevelDef& l) {
    double s = 0.0;
    const auto& p = l.driving_line.points;
    for (std::size_t i = 0; i < p.size(); ++i) s += (p[(i + 1) % p.size()] - p[i]).length();
    return s;
}

bool paints(const LevelDef& l, const char* surface) {
    const int i = l.findSurface(surface);
    for (const LevelRegion& r : l.regions)
        if (r.surface == i) return true;
    return false;
}

const TrackStyle kStyles[] = {TrackStyle::Circuit, TrackStyle::Rally, TrackStyle::City};

}  // namespace

TEST(GenerateLevel, SameOptionsSameBytesAndTheFileLoadsBackEqual) {
    for (TrackStyle style : kStyles) {
        const LevelDef a = generateLevel({7, style, 0.0});
        EXPECT_EQ(saveLevelText(a), text(7, style));
        EXPECT_EQ(loadLevelText(saveLevelText(a), "generated.json"), a);
    }
}

// FNV-1a of the saved file for seeds 0..3 of each style: what every build on
// every machine must give. A change to the generator on purpose changes
// these (and the RaceEnv's random tracks): say so in the commit.
TEST(GenerateLevel, BytesAsTheTableSaysOnEveryCompiler) {
    const std::uint64_t expected[3][4] = {
        {0x221c8159ac26cef5ULL, 0x226b7abc3b1b1a06ULL, 0x17f39d0bc2e24c08ULL, 0x8e306947e87a468eULL},
        {0x22ee9c036d52de10ULL, 0x449652751c475597ULL, 0xd2c18cd9a0e6df31ULL, 0xae96069bf278931fULL},
        {0x9bb4fd7714e585a2ULL, 0x6cb110c65c8dd430ULL, 0x681ec7d19fd8ac8aULL, 0x0b91da86cbec2679ULL},
    };
    for (int st = 0; st < 3; ++st)
        for (std::uint64_t seed = 0; seed < 4; ++seed) {
            const std::uint64_t h = fnv1a(text(seed, kStyles[st]));
            EXPECT_EQ(h, expected[st][seed]) << trackStyleName(kStyles[st]) << " seed " << seed << ": 0x" << std::hex << h;
        }
}

TEST(GenerateLevel, ThirtySeedsOfEachStyleAreValidDifferentAndWarningFree) {
    std::set<std::string> seen;
    for (TrackStyle style : kStyles)
        for (std::uint64_t seed = 0; seed < 30; ++seed) {
            const LevelDef l = generateLevel({seed, style, 0.0});
            const std::string label = std::string(trackStyleName(style)) + " " + std::to_string(seed);
            EXPECT_TRUE(levelProblems(l, label).empty()) << label;
            for (const LevelWarning& w : drivabilityWarnings(l)) ADD_FAILURE() << label << ": " << w.where << ": " << w.detail;
            EXPECT_TRUE(seen.insert(saveLevelText(l)).second) << label << " repeats another level";
            EXPECT_EQ(l.spawns.size(), 8u) << label;
            EXPECT_GE(l.checkpoints.size(), 8u) << label;
            EXPECT_EQ(l.walls.size(), 2u) << label;
            EXPECT_NEAR(lapLength(l), defaultGeneratedLength(style), 0.05 * defaultGeneratedLength(style)) << label;
            switch (style) {
                case TrackStyle::Circuit:
                    EXPECT_EQ(l.surfaces[static_cast<std::size_t>(l.default_surface)].name, "grass") << label;
                    EXPECT_TRUE(paints(l, "asphalt")) << label;
                    break;
                case TrackStyle::Rally:
                    EXPECT_TRUE(paints(l, "dirt") && paints(l, "gravel") && paints(l, "mud") && paints(l, "ice")) << label;
                    break;
                case TrackStyle::City:
                    EXPECT_TRUE(paints(l, "asphalt") && paints(l, "kerb")) << label;
                    EXPECT_EQ(l.surfaces[static_cast<std::size_t>(l.default_surface)].name, "concrete") << label;
                    break;
            }
        }
}

TEST(GenerateLevel, TheLengthAskedWithinFivePercentAndOutOfRangeRefused) {
    for (double length : {400.0, 2500.0, 5000.0}) {
        const LevelDef l = generateLevel({3, TrackStyle::Circuit, length});
        EXPECT_NEAR(lapLength(l), length, 0.05 * length);
        EXPECT_TRUE(levelProblems(l, "x").empty());
    }
    try {
        generateLevel({0, TrackStyle::City, 399.0});
        FAIL() << "399 m accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("outside [400, 5000] m"), std::string::npos) << e.what();
    }
    EXPECT_THROW(generateLevel({0, TrackStyle::City, 1.0 / 0.0}), std::invalid_argument);
    EXPECT_NO_THROW(generateLevel({UINT64_MAX, TrackStyle::Rally, 0.0}));
}

TEST(GenerateLevel, StylesByName) {
    EXPECT_EQ(trackStyleFromName("rally"), TrackStyle::Rally);
    EXPECT_FALSE(trackStyleFromName("Rally"));
    EXPECT_STREQ(trackStyleName(TrackStyle::City), "city");
}
