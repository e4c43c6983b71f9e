#include "traction/render/palette.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace traction::render {

Rgb carColor(std::size_t index) {
    // No channel at 0 or 255 together with another at the other end, so a
    // car never looks like a path (speedColor) in a picture.
    static constexpr std::array<Rgb, 6> kCars = {Rgb{220, 40, 40},  Rgb{40, 90, 230},
                                                 Rgb{245, 200, 30}, Rgb{150, 60, 200},
                                                 Rgb{30, 170, 160}, Rgb{240, 120, 180}};
    return kCars[index % kCars.size()];
}

Rgb speedColor(double fraction) {
    if (!(fraction >= 0.0)) fraction = 0.0;  // NaN too
    fraction = std::min(fraction, 1.0);
    // Hue from 240° (blue) down to 0° (red), full saturation and value.
    const double h = 4.0 * (1.0 - fraction);  // sectors of 60°
    const int sector = std::min(static_cast<int>(h), 3);
    const auto t = static_cast<std::uint8_t>(std::lround((h - sector) * 255.0));
    const auto u = static_cast<std::uint8_t>(255 - t);
    switch (sector) {
        case 0: return {255, t, 0};  // red → yellow
        case 1: return {u, 255, 0};  // yellow → green
        case 2: return {0, 255, t};  // green → cyan
        default: return {0, u, 255}; // cyan → blue
    }
}

std::string carName(std::size_t index) { return "CAR " + std::to_string(index + 1); }

}  // namespace traction::render
