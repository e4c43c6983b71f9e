#pragma once
// A picture to trace a track from: a PNG laid under the designer's eye in
// metres, kept with the level as the editor's note (`"_editor":
// {"background": {"file": "map.png", "origin": [x, y], "metres_per_pixel":
// 0.5, "opacity": 0.5}}`), so it comes back with the level and the game
// never sees it. The file is named relative to the level's folder (or
// absolute).
#include <optional>
#include <string>

#include "traction/level.hpp"

namespace traction::editor {

struct LevelBackground {
    std::string file;                ///< the PNG, relative to the level's folder or absolute
    Vec2 origin;                     ///< where the picture's top-left corner lies, m
    double metres_per_pixel = 0.5;   ///< its scale, m, > 0
    double opacity = 0.5;            ///< 0 (unseen) .. 1 (hides the level)

    bool operator==(const LevelBackground& o) const {
        return file == o.file && origin == o.origin && metres_per_pixel == o.metres_per_pixel && opacity == o.opacity;
    }
};

/// The level's background, if its note names one (values out of range are clamped).
std::optional<LevelBackground> levelBackground(const LevelDef& level);
/// Sets (or with none, removes) the background note; the note's other keys stay.
void setLevelBackground(LevelDef& level, const std::optional<LevelBackground>& background);

}  // namespace traction::editor
