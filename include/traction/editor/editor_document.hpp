#pragma once
// The level being edited: its LevelDef, the file it came from and goes to,
// every edit undoable (whole-level snapshots: simple, exact, and cheap enough
// for hand-made levels — a 2,000-region level is about 1 MB a step), whether
// it is saved, and what the loader's checks and the drivability report say
// about it now. No window: the editor UI and the tests drive the same calls.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "traction/data_paths.hpp"  // the package's data folder, for bundled names
#include "traction/level.hpp"
#include "traction/level_drivability.hpp"
#include "traction/load_error.hpp"

namespace traction::editor {

class EditorDocument {
public:
    /// `path`: where Save writes ("" until Save As names a file); `label`:
    /// how problems name the file (the path, or the bundled name opened).
    EditorDocument(LevelDef level, std::string path, std::string label);

    /// Reads a level to edit. Text that is not JSON, or not a level's
    /// structure, throws LoadError (file and line:column or JSON path); a level
    /// that parses but fails validation opens, with its problems listed.
    /// A bundled name opens a copy with no path, to be saved elsewhere.
    static EditorDocument open(const std::string& name_or_path);

    const LevelDef& level() const { return *level_; }
    /// The level as shared, immutable data (for a test drive that outlives an edit).
    std::shared_ptr<const LevelDef> shared() const { return level_; }
    /// Goes up by one on every change (edits, gesture steps, undo, redo).
    std::uint64_t revision() const { return revision_; }

    // ---- edits -------------------------------------------------------------
    /// One undoable edit named `what` ("move", "add region" …). `change` edits
    /// a copy of the level; an edit that changes nothing leaves no undo step.
    void edit(const std::string& what, const std::function<void(LevelDef&)>& change);

    /// A gesture (a drag): begin once, update as often as the mouse moves (each
    /// update re-applies `change` to the level as it was at the start), end to
    /// leave one undo step, or cancel to put the level back.
    void beginGesture(const std::string& what);
    void updateGesture(const std::function<void(LevelDef&)>& change);
    void endGesture();
    void cancelGesture();
    bool inGesture() const { return gesture_ != nullptr; }
    /// The level as the gesture began (the level itself when there is none):
    /// what a drag snaps to, without the shape it is drawing.
    const LevelDef& gestureBase() const { return gesture_ ? *gesture_->level : *level_; }

    bool canUndo() const { return !undo_.empty(); }
    bool canRedo() const { return !redo_.empty(); }
    void undo();
    void redo();
    /// What the next undo or redo would take back or do again ("" if none).
    std::string undoName() const;
    std::string redoName() const;
    std::size_t undoDepth() const { return undo_.size(); }

    // ---- files -------------------------------------------------------------
    const std::string& path() const { return path_; }
    const std::string& label() const { return label_; }
    /// Whether the level differs from the one last saved or opened (an undo
    /// back to it counts as clean again).
    bool modified() const { return state_ != saved_state_; }

    /// Writes the level to path() (saveLevelText), atomically: to a temporary
    /// file in the same folder, then renamed over the old one, so a failure
    /// leaves the old file as it was. Returns false with `error` set (the file
    /// and the reason) when it cannot; without a path, says Save As is needed.
    bool save(std::string& error);
    /// The same to a new path, which becomes path() and label() on success.
    bool saveAs(const std::string& path, std::string& error);

    // ---- checks ------------------------------------------------------------
    /// The loader's own checks (levelProblems) of the level as it is now.
    const std::vector<LoadError>& problems() const;
    /// drivabilityWarnings of the level as it is now (during a gesture,
    /// those from before it began).
    const std::vector<LevelWarning>& warnings() const;

private:
    struct Step {
        std::shared_ptr<const LevelDef> level;
        std::uint64_t state;
        std::string what;
    };
    void replace(std::shared_ptr<const LevelDef> level, std::uint64_t state);
    void refreshChecks() const;

    std::shared_ptr<const LevelDef> level_;
    std::string path_, label_;
    std::uint64_t revision_ = 0;
    // Each distinct level state gets a number; saved_state_ is the one on disk.
    std::uint64_t state_ = 0, saved_state_ = 0, next_state_ = 1;
    std::vector<Step> undo_, redo_;
    std::unique_ptr<Step> gesture_;  // the level before the gesture

    mutable std::uint64_t checked_revision_ = ~std::uint64_t{0};
    mutable std::vector<LoadError> problems_;
    mutable std::vector<LevelWarning> warnings_;
    mutable std::shared_ptr<const LevelDef> warned_level_;  // the level warnings_ describe
};

/// Writes `text` to `path` atomically (temporary file in the same folder,
/// flushed, renamed over `path`). False with `error` naming the file and the
/// reason when it cannot; the old file, if any, is then untouched.
bool writeFileAtomically(const std::string& path, const std::string& text, std::string& error);

}  // namespace traction::editor
