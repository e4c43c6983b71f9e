#pragma once
// The heads-up display of one car (private to src/render/): speed, engine
// rpm with a bar to the redline, gear, and the surface under each wheel.
#include <cstddef>

#include "traction/render/canvas.hpp"
#include "traction/render/scene.hpp"

namespace traction::render {

/// Draws the panel in the top-left corner; `scale` is the font scale.
/// Returns the box it covers, px.
RectI drawHud(Canvas& canvas, const CarSnapshot& car, std::size_t car_index, double time_s, int scale);

/// How far down the frame the HUD reaches at a font scale, px (its box's
/// bottom edge, the margin above it included).
int hudBottom(int scale);

/// "R", "N" or the gear's number.
std::string gearLabel(int gear);

}  // namespace traction::render
