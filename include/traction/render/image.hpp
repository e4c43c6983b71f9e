#pragma once
// A picture as plain pixels in memory, and PNG files: what tests read back and
// what a game may keep without knowing about SDL. Row-major, top row first.
#include <cstdint>
#include <string>
#include <vector>

#include "traction/surface.hpp"

namespace traction::render {

struct Image {
    int width = 0;
    int height = 0;
    std::vector<Rgb> pixels;  ///< width × height, row by row from the top

    /// The pixel at column x, row y (0, 0 is the top-left corner); unchecked.
    Rgb at(int x, int y) const {
        return pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                      static_cast<std::size_t>(x)];
    }
};

/// Reads a PNG (any format SDL2_image reads). Throws std::runtime_error naming
/// the file when it cannot.
Image loadPng(const std::string& path);

/// Writes an image as PNG. Throws std::runtime_error naming the file.
void savePng(const Image& image, const std::string& path);

}  // namespace traction::render
