#pragma once
// Dear ImGui on an SDL window and a software SDL_Renderer (the frame canvas's):
// the platform backend from Debian's libimgui.a, the SDL_Renderer backend
// compiled from its installed source. The mouse and the modifier keys are
// taken from the events themselves rather than from SDL's global state, so
// events a script pushes (SDL_PushEvent) act exactly as a person's do.
//
// Every widget the editor builds is noted with its label and rectangle, so a
// script can press a button or fill a field by its label.
#include <SDL.h>

#include <map>
#include <optional>
#include <string>

#include "traction/render/canvas.hpp"

struct ImGuiContext;

namespace traction::editor {

class ImguiFrame {
public:
    ImguiFrame(SDL_Window* window, SDL_Renderer* renderer);
    ~ImguiFrame();
    ImguiFrame(const ImguiFrame&) = delete;
    ImguiFrame& operator=(const ImguiFrame&) = delete;

    /// Hands an event to ImGui and tracks the mouse and modifiers from it.
    void processEvent(const SDL_Event& e);
    void beginFrame();
    /// Renders the frame's widgets onto the renderer given at construction.
    void endFrame();

    /// Whether ImGui takes the mouse or the keyboard (as of the last frame).
    bool wantsMouse() const;
    bool wantsKeyboard() const;
    /// Whether a menu, a combo list or a dialog is open (it takes every click).
    bool popupOpen() const;

    /// Notes the last widget under `label` (its text before any "##", and the
    /// whole label) for scripts.
    void noteItem(const char* label);
    /// Notes a rect of the frame under a label (a part of a widget: the
    /// second box of a point field).
    void noteRect(const std::string& label, render::RectI rect) { items_[label] = rect; }
    /// Where a noted widget was in the last frame, px.
    std::optional<render::RectI> itemRect(const std::string& label) const;

private:
    // Each editor has its own ImGui context (two may be open at once, in
    // tests); every call makes it current first.
    void use() const;
    ImGuiContext* context_ = nullptr;
    SDL_Window* window_;
    int mouse_x_ = -1, mouse_y_ = -1;
    bool down_[3] = {false, false, false};
    bool pressed_[3] = {false, false, false};  // went down since the last frame
    std::map<std::string, render::RectI> items_, last_items_;
};

}  // namespace traction::editor
