#include "traction/editor/level_clipboard.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "editor_note.hpp"
#include "traction/editor/level_edits.hpp"
#include "traction/level_io.hpp"

namespace traction::editor {

namespace {

void untag(LevelNotes& notes) {
    nlohmann::json note = editorNote(notes);
    note.erase("track");
    setEditorNote(notes, note);
}

template <typename T>
void appendUntagged(std::vector<T>& to, const T& item) {
    to.push_back(item);
    untag(to.back().notes);
}

}  // namespace

LevelDef copyObjects(const LevelDef& level, const std::vector<ObjectRef>& objects) {
    LevelDef out;
    out.name = level.name;
    out.surfaces = level.surfaces;
    out.default_surface = level.default_surface;
    out.surface_notes = level.surface_notes;
    std::vector<ObjectRef> sorted = objects;
    std::sort(sorted.begin(), sorted.end());
    sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
    for (const ObjectRef& ref : sorted) {
        if (!exists(level, ref)) continue;
        const auto i = static_cast<std::size_t>(ref.index);
        switch (ref.kind) {
            case ObjectKind::Region: appendUntagged(out.regions, level.regions[i]); break;
            case ObjectKind::Wall: appendUntagged(out.walls, level.walls[i]); break;
            case ObjectKind::Obstacle: appendUntagged(out.obstacles, level.obstacles[i]); break;
            case ObjectKind::Spawn: appendUntagged(out.spawns, level.spawns[i]); break;
            case ObjectKind::Checkpoint: appendUntagged(out.checkpoints, level.checkpoints[i]); break;
            case ObjectKind::Scenery: appendUntagged(out.scenery, level.scenery[i]); break;
            case ObjectKind::DrivingLine:
                out.driving_line = level.driving_line;
                untag(out.driving_line.notes);
                break;
        }
    }
    return out;
}

std::string clipboardText(const LevelDef& copy) {
    std::string text = saveLevelText(copy);
    if (!copy.spawns.empty()) return text;
    nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
    if (!j.is_object()) return text;
    j["spawns"] = nlohmann::json::array();
    return j.dump(2) + "\n";
}

std::vector<ObjectRef> pasteObjects(LevelDef& level, const LevelDef& pasted, std::string* note) {
    std::vector<ObjectRef> added;
    // Surfaces first: adding one moves the indices after it.
    for (const LevelRegion& r : pasted.regions)
        if (r.surface >= 0 && r.surface < static_cast<int>(pasted.surfaces.size()) &&
            level.findSurface(pasted.surfaces[static_cast<std::size_t>(r.surface)].name) < 0)
            addSurface(level, pasted.surfaces[static_cast<std::size_t>(r.surface)]);
    for (const LevelRegion& r : pasted.regions) {
        LevelRegion copy = r;
        const bool known = r.surface >= 0 && r.surface < static_cast<int>(pasted.surfaces.size());
        copy.surface = known ? level.findSurface(pasted.surfaces[static_cast<std::size_t>(r.surface)].name) : level.default_surface;
        if (copy.surface < 0) copy.surface = level.default_surface;
        level.regions.push_back(std::move(copy));
        added.push_back({ObjectKind::Region, static_cast<int>(level.regions.size()) - 1});
    }
    auto append = [&](auto& to, const auto& from, ObjectKind kind) {
        for (const auto& item : from) {
            to.push_back(item);
            added.push_back({kind, static_cast<int>(to.size()) - 1});
        }
    };
    append(level.walls, pasted.walls, ObjectKind::Wall);
    append(level.obstacles, pasted.obstacles, ObjectKind::Obstacle);
    append(level.spawns, pasted.spawns, ObjectKind::Spawn);
    append(level.checkpoints, pasted.checkpoints, ObjectKind::Checkpoint);
    append(level.scenery, pasted.scenery, ObjectKind::Scenery);
    if (!pasted.driving_line.points.empty()) {
        if (level.driving_line.points.empty()) {
            level.driving_line = pasted.driving_line;
            added.push_back({ObjectKind::DrivingLine, 0});
        } else if (note) {
            *note = "the pasted driving line was left out: the level has one (delete it first to take the pasted one)";
        }
    }
    return added;
}

bool isPieceName(const std::string& name) {
    if (name.empty() || name.size() > 64) return false;
    for (char c : name)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) return false;
    return true;
}

std::vector<ObjectRef> stampPiece(LevelDef& level, const LevelDef& piece, Vec2 at, std::string* note) {
    std::vector<ObjectRef> added = pasteObjects(level, piece, note);
    Aabb box;
    for (const ObjectRef& r : added) box.add(objectBounds(level, r));
    if (box.empty()) return added;
    const Vec2 mid = (box.min + box.max) * 0.5;
    const Vec2 d{std::round((at.x - mid.x) * 100.0) / 100.0, std::round((at.y - mid.y) * 100.0) / 100.0};
    translate(level, added, d);
    return added;
}

}  // namespace traction::editor
