#include "traction/editor/level_background.hpp"

#include <algorithm>
#include <cmath>

#include "editor_note.hpp"
#include "traction/limits.hpp"

namespace traction::editor {

namespace {
constexpr double kMinScale = 0.001, kMaxScale = 100.0;  // m a pixel

double number(const nlohmann::json& j, const char* key, double fallback) {
    if (!j.contains(key) || !j[key].is_number()) return fallback;
    const double v = j[key].get<double>();
    return std::isfinite(v) ? v : fallback;
}
}  // namespace

std::optional<LevelBackground> levelBackground(const LevelDef& level) {
    const nlohmann::json note = editorNote(level.notes);
    if (!note.contains("background") || !note["background"].is_object()) return std::nullopt;
    const nlohmann::json& b = note["background"];
    if (!b.contains("file") || !b["file"].is_string()) return std::nullopt;
    LevelBackground out;
    out.file = b["file"].get<std::string>();
    if (b.contains("origin") && b["origin"].is_array() && b["origin"].size() == 2 && b["origin"][0].is_number() &&
        b["origin"][1].is_number()) {
        const double x = b["origin"][0].get<double>(), y = b["origin"][1].get<double>();
        if (std::isfinite(x) && std::isfinite(y))
            out.origin = {std::clamp(x, -limits::kWorldExtent, limits::kWorldExtent),
                          std::clamp(y, -limits::kWorldExtent, limits::kWorldExtent)};
    }
    out.metres_per_pixel = std::clamp(number(b, "metres_per_pixel", 0.5), kMinScale, kMaxScale);
    out.opacity = std::clamp(number(b, "opacity", 0.5), 0.0, 1.0);
    return out;
}

void setLevelBackground(LevelDef& level, const std::optional<LevelBackground>& background) {
    nlohmann::json note = editorNote(level.notes);
    if (!background) note.erase("background");
    else
        note["background"] = {{"file", background->file},
                              {"origin", {background->origin.x, background->origin.y}},
                              {"metres_per_pixel", background->metres_per_pixel},
                              {"opacity", background->opacity}};
    setEditorNote(level.notes, note);
}

}  // namespace traction::editor
