#pragma once
// The SDL side of a Canvas (private to src/render/): an RGB surface in
// memory and a software renderer drawing into it.
#include <SDL.h>

#include <vector>

#include "traction/render/canvas.hpp"
#include "traction/render/polygon_fill.hpp"

namespace traction::render {

struct Canvas::Impl {
    SDL_Surface* surface = nullptr;
    SDL_Renderer* renderer = nullptr;
    std::vector<SDL_Vertex> vertices;  // reused between calls
    std::vector<SDL_Rect> rects;       // reused between calls
    std::vector<PixelSpan> spans;      // reused between calls
    SDL_BlendMode blend = SDL_BLENDMODE_INVALID;

    Impl() = default;
    Impl(const Impl&) = delete;
    Impl& operator=(const Impl&) = delete;
    ~Impl();

    /// Carries out the queued drawing, so the surface holds it.
    void flush();
    /// Opaque colours replace (the fast fill), others blend.
    void setBlend(std::uint8_t alpha);
};

}  // namespace traction::render
