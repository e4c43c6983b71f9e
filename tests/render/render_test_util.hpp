#pragma once
// Helpers shared by the renderer tests: the test data, a scratch folder, and
// colour predicates that do not depend on any font's pixels.
#include <algorithm>
#include <filesystem>
#include <memory>
#include <string>

#include "traction/level_io.hpp"
#include "traction/replay.hpp"
#include "traction/surface.hpp"

namespace traction::render::test {

inline std::string dataPath(const std::string& name) {
    return std::string(TRACTION_RENDER_TEST_DATA_DIR) + "/" + name;
}

inline std::shared_ptr<const LevelDef> icePad() {
    return std::make_shared<const LevelDef>(loadLevelFile(dataPath("ice_pad.json")));
}

inline ReplayDef iceBrake() { return loadReplayFile(dataPath("ice_brake.json")); }

/// A fresh folder for one test's files.
inline std::string scratchDir(const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() / ("traction_render_tests_" + name);
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir.string();
}

/// A speed-ramp colour (palette.hpp speedColor): one channel 255, one 0,
/// and a hue between red and blue (not magenta).
inline bool isRampColor(Rgb c) {
    const int hi = std::max({c.r, c.g, c.b}), lo = std::min({c.r, c.g, c.b});
    if (hi != 255 || lo != 0) return false;
    return !(c.g == 0 && c.r > 0 && c.b > 0);
}

inline double luminance(Rgb c) { return 0.299 * c.r + 0.587 * c.g + 0.114 * c.b; }

}  // namespace traction::render::test
