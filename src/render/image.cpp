#include "traction/render/image.hpp"

#include <SDL.h>
#include <SDL_image.h>

#include <memory>
#include <stdexcept>

namespace traction::render {

namespace {
struct SurfaceFree {
    void operator()(SDL_Surface* s) const { SDL_FreeSurface(s); }
};
using SurfacePtr = std::unique_ptr<SDL_Surface, SurfaceFree>;
}  // namespace

Image loadPng(const std::string& path) {
    SurfacePtr loaded(IMG_Load(path.c_str()));
    if (!loaded) throw std::runtime_error(path + ": cannot read image: " + SDL_GetError());
    // One known layout to read from, whatever the file held.
    SurfacePtr rgb(SDL_ConvertSurfaceFormat(loaded.get(), SDL_PIXELFORMAT_RGB24, 0));
    if (!rgb) throw std::runtime_error(path + ": cannot convert image: " + SDL_GetError());
    Image img;
    img.width = rgb->w;
    img.height = rgb->h;
    img.pixels.resize(static_cast<std::size_t>(rgb->w) * static_cast<std::size_t>(rgb->h));
    for (int y = 0; y < rgb->h; ++y) {
        const auto* row = static_cast<const std::uint8_t*>(rgb->pixels) + static_cast<std::ptrdiff_t>(y) * rgb->pitch;
        for (int x = 0; x < rgb->w; ++x)
            img.pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(rgb->w) + static_cast<std::size_t>(x)] =
                Rgb{row[3 * x], row[3 * x + 1], row[3 * x + 2]};
    }
    return img;
}

void savePng(const Image& image, const std::string& path) {
    if (image.width <= 0 || image.height <= 0 ||
        image.pixels.size() != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height))
        throw std::runtime_error(path + ": cannot write PNG: the image has no pixels");
    SurfacePtr s(SDL_CreateRGBSurfaceWithFormat(0, image.width, image.height, 24, SDL_PIXELFORMAT_RGB24));
    if (!s) throw std::runtime_error(path + ": cannot write PNG: " + SDL_GetError());
    for (int y = 0; y < image.height; ++y) {
        auto* row = static_cast<std::uint8_t*>(s->pixels) + static_cast<std::ptrdiff_t>(y) * s->pitch;
        for (int x = 0; x < image.width; ++x) {
            const Rgb c = image.at(x, y);
            row[3 * x] = c.r;
            row[3 * x + 1] = c.g;
            row[3 * x + 2] = c.b;
        }
    }
    if (IMG_SavePNG(s.get(), path.c_str()) != 0)
        throw std::runtime_error(path + ": cannot write PNG: " + SDL_GetError());
}

}  // namespace traction::render
