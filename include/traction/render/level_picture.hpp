#pragma once
// A level alone, for designers: the map with spawns, checkpoints (numbered,
// the finish checkered) and the driving line, and a legend of its surfaces
// (colour, name, adhesion) and symbols at the right.
#include "traction/level.hpp"
#include "traction/render/canvas.hpp"
#include "traction/render/view.hpp"

namespace traction::render {

/// Draws onto the whole canvas; returns the view the map was drawn with.
View drawLevelPicture(Canvas& canvas, const LevelDef& level);

}  // namespace traction::render
