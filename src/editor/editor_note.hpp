#pragma once
// The editor's own note, `"_editor": {…}`, on a level or on one of its
// objects: where the editor keeps what the game ignores (a region's hidden
// and locked flags, the track tool's centrelines and which objects each one
// made). Read as a JSON object whatever the note holds (a note that is not an
// object reads as an empty one), written back compact, or removed when empty.
#include <nlohmann/json.hpp>

#include "traction/level.hpp"

namespace traction::editor {

inline constexpr const char* kEditorNote = "_editor";

/// The `_editor` note as an object ({} when there is none, or it is not one).
nlohmann::json editorNote(const LevelNotes& notes);
/// Sets the `_editor` note (removed when `value` is empty), notes in key order.
void setEditorNote(LevelNotes& notes, const nlohmann::json& value);

}  // namespace traction::editor
