#pragma once
// The level editor's window: the level drawn as `traction render` draws it,
// tools to paint surfaces and place walls, props, spawns, checkpoints and the
// driving line, panels for layers, surfaces, properties and the live check,
// undo and redo, and a test drive. SDL2 (the software SDL_Renderer, so it runs
// without a GPU) with Dear ImGui. docs/editor.md has every tool and key.
//
// The same editor runs headless on SDL's dummy video driver, fed a script of
// synthetic mouse and keyboard events that go through the same code as real
// ones: that is how it is tested, benchmarked and how its pictures are made.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "traction/editor/editor_document.hpp"
#include "traction/render/canvas.hpp"
#include "traction/render/view.hpp"

namespace traction::editor {

struct EditorOptions {
    int width = 1280, height = 720;  ///< window (or headless frame), px
    std::string vehicle = "buggy";   ///< test drives: a bundled name or a vehicle file
    int race_cars = 6;               ///< the AI race (F7): cars, 1..limits::kDefaultMaxCars
    int race_laps = 1;               ///< the AI race (F7): laps, 1..100
    /// Where saved pieces go and the stamp tool finds them; "": a folder
    /// "pieces" beside the level's file (the working folder's for a new level).
    std::string pieces_dir;
    /// SDL's dummy video driver and no visible window (scripts, tests, benchmarks).
    bool headless = false;
};

class Editor {
public:
    Editor(EditorDocument document, EditorOptions options = {});
    ~Editor();
    Editor(const Editor&) = delete;
    Editor& operator=(const Editor&) = delete;

    /// Starts SDL video, the window and Dear ImGui. False with `error` set when
    /// there is no display (or SDL cannot start).
    bool start(std::string& error);

    /// Runs the window until the designer quits (asking about unsaved changes).
    void run();

    /// Runs a script (docs/editor.md, "Scripts"): one command a line, each
    /// turned into the events a person would cause, with frames drawn between
    /// them. False with `error` = "LABEL:LINE: what went wrong" at the first
    /// command that fails (an unknown command, a widget not on screen, an
    /// expectation not met).
    bool runScript(const std::string& text, const std::string& label, std::string& error);

    /// Draws one frame (events queued so far are handled first).
    void frame();

    EditorDocument& document();
    const EditorDocument& document() const;
    /// The last frame drawn, and the view its level was drawn through.
    const render::Canvas& picture() const;
    const render::View& view() const;
    /// What the editor told the designer, oldest first (saves, errors, lap
    /// reports): the status line's history.
    const std::vector<std::string>& messages() const;
    /// Whether the designer asked to quit (and has answered any question).
    bool finished() const;
    /// Frames drawn since start (run() and scripts alike).
    std::uint64_t framesDrawn() const;

    struct Impl;

private:
    std::unique_ptr<Impl> impl_;
};

}  // namespace traction::editor
