#include "editor_note.hpp"

#include <algorithm>

namespace traction::editor {

nlohmann::json editorNote(const LevelNotes& notes) {
    for (const LevelNote& n : notes)
        if (n.key == kEditorNote) {
            // No exceptions: a level built in code may carry any text here.
            nlohmann::json j = nlohmann::json::parse(n.json, nullptr, false);
            return j.is_object() ? j : nlohmann::json::object();
        }
    return nlohmann::json::object();
}

void setEditorNote(LevelNotes& notes, const nlohmann::json& value) {
    auto it = std::find_if(notes.begin(), notes.end(), [](const LevelNote& n) { return n.key == kEditorNote; });
    if (!value.is_object() || value.empty()) {
        if (it != notes.end()) notes.erase(it);
        return;
    }
    const std::string text = value.dump();
    if (it != notes.end()) {
        it->json = text;
        return;
    }
    notes.push_back({kEditorNote, text});
    std::sort(notes.begin(), notes.end(), [](const LevelNote& a, const LevelNote& b) { return a.key < b.key; });
}

}  // namespace traction::editor
