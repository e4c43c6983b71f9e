// traction._traction.Window: render_mode="human"'s window, an SDL window
// showing each RGB frame handed to it (scaled to its size). Only made when a
// display exists; a closed window or a failed SDL start raises RuntimeError.
#include <cstring>
#include <stdexcept>
#include <string>

#include <SDL.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "bindings.hpp"

namespace py = pybind11;

namespace traction::python {

namespace {

class Window {
public:
    explicit Window(const std::string& title) : title_(title) {
        if (SDL_InitSubSystem(SDL_INIT_VIDEO) != 0) throw std::runtime_error(std::string("no display: ") + SDL_GetError());
        video_ = true;
    }
    ~Window() { close(); }
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    void show(const py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>& frame) {
        if (!video_) throw std::runtime_error("Window.show after close()");
        if (frame.ndim() != 3 || frame.shape(2) != 3) throw std::invalid_argument("Window.show: an (H, W, 3) uint8 frame");
        const int h = static_cast<int>(frame.shape(0)), w = static_cast<int>(frame.shape(1));
        if (!window_) {
            window_ = SDL_CreateWindow(title_.c_str(), SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED, w, h, SDL_WINDOW_RESIZABLE);
            if (!window_) throw std::runtime_error(std::string("cannot open a window: ") + SDL_GetError());
            renderer_ = SDL_CreateRenderer(window_, -1, 0);
            if (!renderer_) throw std::runtime_error(std::string("cannot draw in the window: ") + SDL_GetError());
        }
        if (!texture_ || w != tw_ || h != th_) {
            if (texture_) SDL_DestroyTexture(texture_);
            texture_ = SDL_CreateTexture(renderer_, SDL_PIXELFORMAT_RGB24, SDL_TEXTUREACCESS_STREAMING, w, h);
            if (!texture_) throw std::runtime_error(std::string("cannot draw in the window: ") + SDL_GetError());
            tw_ = w, th_ = h;
        }
        SDL_UpdateTexture(texture_, nullptr, frame.data(), w * 3);
        SDL_RenderClear(renderer_);
        SDL_RenderCopy(renderer_, texture_, nullptr, nullptr);
        SDL_RenderPresent(renderer_);
        SDL_Event e;
        while (SDL_PollEvent(&e)) {
        }
    }

    void close() {
        if (texture_) SDL_DestroyTexture(texture_);
        if (renderer_) SDL_DestroyRenderer(renderer_);
        if (window_) SDL_DestroyWindow(window_);
        texture_ = nullptr, renderer_ = nullptr, window_ = nullptr;
        if (video_) SDL_QuitSubSystem(SDL_INIT_VIDEO);
        video_ = false;
    }

private:
    std::string title_;
    bool video_ = false;
    SDL_Window* window_ = nullptr;
    SDL_Renderer* renderer_ = nullptr;
    SDL_Texture* texture_ = nullptr;
    int tw_ = 0, th_ = 0;
};

}  // namespace

void bindWindow(py::module_& m) {
    py::class_<Window>(m, "Window", "A window showing RGB frames (render_mode='human'); needs a display.")
        .def(py::init<const std::string&>(), py::arg("title") = "traction")
        .def("show", &Window::show, py::arg("frame"), "Shows an (H, W, 3) uint8 frame.")
        .def("close", &Window::close);
}

}  // namespace traction::python
