#include "hud.hpp"

#include <algorithm>
#include <cstdio>
#include <string>

#include "traction/physics/constants.hpp"
#include "traction/render/palette.hpp"

namespace traction::render {

namespace {

// The HUD's text lines and bar, px, without its padding.
int hudContentHeight(int scale) {
    const int line = 9 * scale, big = 2 * scale, bar_h = 4 * scale;
    return line + 9 * big + line + bar_h + 3 * scale + 2 * line;
}

}  // namespace

int hudBottom(int scale) { return 4 * scale + hudContentHeight(scale) + 2 * 4 * scale; }

std::string gearLabel(int gear) {
    if (gear < 0) return "R";
    if (gear == 0) return "N";
    return std::to_string(gear);
}

RectI drawHud(Canvas& canvas, const CarSnapshot& car, std::size_t car_index, double time_s, int scale) {
    char buf[96];
    const int pad = 4 * scale, line = 9 * scale;
    const Rgba text{255, 255, 255};

    std::snprintf(buf, sizeof buf, "%s   T %.1f S", carName(car_index).c_str(), time_s);
    const std::string head = buf;
    std::snprintf(buf, sizeof buf, "%.0f KM/H", physics::mpsToKmh(car.speed_mps));
    const std::string speed = buf;
    std::snprintf(buf, sizeof buf, "%5.0f RPM   GEAR %s", car.engine_rpm, gearLabel(car.gear).c_str());
    const std::string engine = buf;
    // Wheels in the order of traction::TyreIndex; * marks a skidding tyre.
    static const char* const kNames[4] = {"FL", "FR", "RL", "RR"};
    std::string wheels[2];
    for (std::size_t i = 0; i < 4; ++i) {
        // "wet_asphalt" reads WET ASPHALT.
        std::string surface = car.tyres[i].surface.empty() ? "-" : car.tyres[i].surface;
        std::replace(surface.begin(), surface.end(), '_', ' ');
        std::string w = std::string(kNames[i]) + " " + surface;
        if (car.tyres[i].skidding) w += "*";
        if (i % 2 == 0) w.resize(std::max<std::size_t>(w.size(), 16), ' ');
        wheels[i / 2] += w;
    }

    const int big = 2 * scale;
    // The head: a swatch of the car's colour, then its name and the time in
    // white (the name in the car's own colour was hard to read: blue on black).
    const int swatch = 6 * scale, head_x = swatch + 3 * scale;
    const int width = std::max({head_x + Canvas::textWidth(head, scale), Canvas::textWidth(speed, big),
                                Canvas::textWidth(engine, scale), Canvas::textWidth(wheels[0], scale),
                                Canvas::textWidth(wheels[1], scale)});
    const int bar_h = 4 * scale;
    const int height = hudContentHeight(scale);
    const RectI box{pad, pad, width + 2 * pad, height + 2 * pad};
    // Dark enough that the ground's light props do not show through the text.
    canvas.fillRect(box, Rgba{0, 0, 0, 190});

    int y = 2 * pad;
    const int x = 2 * pad;
    canvas.fillRect({x, y, swatch, 7 * scale}, Rgba{carColor(car_index)});
    canvas.text(x + head_x, y, head, text, scale);
    y += line;
    canvas.text(x, y, speed, text, big);
    y += 9 * big;
    canvas.text(x, y, engine, text, scale);
    y += line;
    // Rev bar: green up to 85 % of the redline, then red.
    const double frac = std::clamp(car.redline_rpm > 0.0 ? car.engine_rpm / car.redline_rpm : 0.0, 0.0, 1.0);
    canvas.fillRect({x, y, width, bar_h}, Rgba{60, 60, 60, 200});
    canvas.fillRect({x, y, static_cast<int>(width * frac), bar_h},
                    frac > 0.85 ? Rgba{230, 50, 40} : Rgba{90, 200, 90});
    y += bar_h + 3 * scale;
    canvas.text(x, y, wheels[0], text, scale);
    y += line;
    canvas.text(x, y, wheels[1], text, scale);
    return box;
}

}  // namespace traction::render
