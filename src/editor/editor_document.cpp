#include "traction/editor/editor_document.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "traction/atomic_file.hpp"
#include "traction/data_paths.hpp"
#include "traction/level_io.hpp"

namespace fs = std::filesystem;

namespace traction::editor {

EditorDocument::EditorDocument(LevelDef level, std::string path, std::string label)
    : level_(std::make_shared<const LevelDef>(std::move(level))), path_(std::move(path)), label_(std::move(label)) {}

EditorDocument EditorDocument::open(const std::string& name_or_path) {
    const std::string bundled = bundledNameFor(name_or_path, "");
    const bool is_path = bundled.empty();
    const std::string file = is_path ? name_or_path : bundledPath(bundled + ".json", "level");
    // Read and parse with the loader's own reader; validation comes after,
    // as the problem list.
    return EditorDocument(parseLevelFile(file), is_path ? file : "", file);
}

void EditorDocument::replace(std::shared_ptr<const LevelDef> level, std::uint64_t state) {
    level_ = std::move(level);
    state_ = state;
    ++revision_;
}

void EditorDocument::edit(const std::string& what, const std::function<void(LevelDef&)>& change) {
    if (gesture_) endGesture();
    auto next = std::make_shared<LevelDef>(*level_);
    change(*next);
    if (*next == *level_) return;
    undo_.push_back({level_, state_, what});
    redo_.clear();
    replace(std::move(next), next_state_++);
}

void EditorDocument::beginGesture(const std::string& what) {
    if (gesture_) endGesture();
    gesture_ = std::make_unique<Step>(Step{level_, state_, what});
}

void EditorDocument::updateGesture(const std::function<void(LevelDef&)>& change) {
    if (!gesture_) return;
    auto next = std::make_shared<LevelDef>(*gesture_->level);
    change(*next);
    if (*next == *level_) return;
    replace(std::move(next), next_state_++);
}

void EditorDocument::endGesture() {
    if (!gesture_) return;
    std::unique_ptr<Step> g = std::move(gesture_);
    checked_revision_ = ~std::uint64_t{0};  // the warnings waited for the drag to end
    if (*level_ == *g->level) {  // dragged back to where it started
        replace(g->level, g->state);
        return;
    }
    undo_.push_back(std::move(*g));
    redo_.clear();
}

void EditorDocument::cancelGesture() {
    if (!gesture_) return;
    std::unique_ptr<Step> g = std::move(gesture_);
    replace(g->level, g->state);
}

void EditorDocument::undo() {
    if (gesture_) endGesture();
    if (undo_.empty()) return;
    Step s = std::move(undo_.back());
    undo_.pop_back();
    redo_.push_back({level_, state_, s.what});
    replace(std::move(s.level), s.state);
}

void EditorDocument::redo() {
    if (gesture_) endGesture();
    if (redo_.empty()) return;
    Step s = std::move(redo_.back());
    redo_.pop_back();
    undo_.push_back({level_, state_, s.what});
    replace(std::move(s.level), s.state);
}

std::string EditorDocument::undoName() const { return undo_.empty() ? "" : undo_.back().what; }
std::string EditorDocument::redoName() const { return redo_.empty() ? "" : redo_.back().what; }

bool EditorDocument::save(std::string& error) {
    if (path_.empty()) {
        error = label_ + ": a bundled level opens as a copy: use Save As to give it a file";
        return false;
    }
    return saveAs(path_, error);
}

bool EditorDocument::saveAs(const std::string& path, std::string& error) {
    std::string text;
    try {
        text = saveLevelText(*level_);
    } catch (const std::invalid_argument& e) {
        error = path + ": cannot save: " + e.what();
        return false;
    }
    if (!writeFileAtomically(path, text, error)) return false;
    path_ = path;
    label_ = path;
    saved_state_ = state_;
    return true;
}

namespace {

// What drivabilityWarnings reads: painting regions never changes its answer.
bool sameForDrivability(const LevelDef& a, const LevelDef& b) {
    return a.walls == b.walls && a.obstacles == b.obstacles && a.spawns == b.spawns && a.checkpoints == b.checkpoints &&
           a.driving_line == b.driving_line;
}

}  // namespace

void EditorDocument::refreshChecks() const {
    if (checked_revision_ == revision_) return;
    problems_ = levelProblems(*level_, label_);
    checked_revision_ = revision_;
    // The drivability report is safe on a level with problems (its answers
    // then speak of the level as it is), and a designer mending one wants
    // both lists. Its flood fill costs tens of milliseconds on a big level,
    // so it runs again only when what it reads changed, and not while a drag
    // is going on (the drag's end brings it up to date).
    if (warned_level_ && sameForDrivability(*warned_level_, *level_)) return;
    if (gesture_ && warned_level_) return;
    warnings_ = drivabilityWarnings(*level_);
    warned_level_ = level_;
}

const std::vector<LoadError>& EditorDocument::problems() const {
    refreshChecks();
    return problems_;
}

const std::vector<LevelWarning>& EditorDocument::warnings() const {
    refreshChecks();
    return warnings_;
}

bool writeFileAtomically(const std::string& path, const std::string& text, std::string& error) {
    return traction::writeFileAtomically(path, text, error);
}

}  // namespace traction::editor
