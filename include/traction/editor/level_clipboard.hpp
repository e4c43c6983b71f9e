#pragma once
// Copy, cut and paste: the selected objects as a level of their own, which
// the editor puts on the system clipboard as level JSON (saveLevelText), so
// a paste works within a level, between levels and between two editors,
// and a text editor sees a level file. Pure functions on LevelDef.
#include <string>
#include <vector>

#include "traction/editor/level_objects.hpp"

namespace traction::editor {

/// The objects as a level: the source's name, surfaces and default surface,
/// and only those objects (the driving line if it is among them), in their
/// order. Track tags are dropped: a copy is plain.
LevelDef copyObjects(const LevelDef& level, const std::vector<ObjectRef>& objects);

/// The copy as clipboard text: the level writer's JSON (saveLevelText), with
/// `"spawns": []` when it has none, so the loader's structure check (which
/// wants the key; a level needs a spawn only to be valid) reads it back.
std::string clipboardText(const LevelDef& copy);

/// Adds everything `pasted` holds, where it is: regions on top of the paint
/// order (each surface by name; one the level lacks is added with the pasted
/// level's values), walls, obstacles, spawns and checkpoints after the
/// level's own, the driving line when the level has none (else it is left
/// out and `note` says so). Returns the objects added.
std::vector<ObjectRef> pasteObjects(LevelDef& level, const LevelDef& pasted, std::string* note = nullptr);

/// Saved pieces (issue 35, point 5): a selection kept as a named file in a
/// pieces folder (the clipboard's level JSON, `NAME.json`) and placed again
/// like a stamp. A piece's name is 1 to 64 letters, digits, `_` and `-`.
bool isPieceName(const std::string& name);
/// Pastes `piece` with the middle of its bounds at `at` (to the centimetre),
/// as pasteObjects does; returns the objects added.
std::vector<ObjectRef> stampPiece(LevelDef& level, const LevelDef& piece, Vec2 at, std::string* note = nullptr);

}  // namespace traction::editor
