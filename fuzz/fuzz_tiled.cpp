// Tiled map text: import it; a map that imports is a valid level, which the
// level writer saves and the loader reads back equal, and which exports to a
// map that imports back equal — unless the exporter warned that a value is
// no exact number of pixels (it then may read back a digit off, and says so).
#include "fuzz_common.hpp"
#include "traction/level_io.hpp"
#include "traction/tiled.hpp"

#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return traction::fuzz::run([&] {
        const traction::LevelDef level = traction::importTiledMap(traction::fuzz::text(data, size), "fuzz.tmj");
        traction::fuzz::require(traction::levelProblems(level, "fuzz.tmj").empty());
        traction::fuzz::require(traction::loadLevelText(traction::saveLevelText(level), "saved.json") == level);
        std::vector<traction::LoadError> warnings;
        const std::string exported = traction::exportTiledMap(level, {}, &warnings);
        traction::fuzz::require(!warnings.empty() || traction::importTiledMap(exported, "exported.tmj") == level);
    });
}
