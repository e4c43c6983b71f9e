#pragma once
// A level's racing line for designers (`traction laptime --out`): the level
// picture with the corridor's centre thin and grey, the line coloured by the
// planned speed (blue slow, through green and yellow, to red at its top
// speed), the braking zones edged in white, the slowest corner and the top
// speed marked; the predicted lap and the speed scale head the legend.
#include <string>

#include "traction/level.hpp"
#include "traction/render/canvas.hpp"
#include "traction/render/level_picture.hpp"
#include "traction/speed_plan.hpp"

namespace traction::render {

/// Draws onto the whole canvas. `title` is written above the figures
/// (e.g. the vehicle's name).
/// `layout`, when given, receives where the labels and the legend went.
void drawRacingLinePicture(Canvas& canvas, const LevelDef& level, const RacingLine& line, const SpeedPlan& plan,
                           const std::string& title, PictureLayout* layout = nullptr);

/// The colour of a speed between 0 and top, m/s: blue, cyan, green, yellow, red.
Rgba speedColour(double speed_mps, double top_mps);

}  // namespace traction::render
