#pragma once
// The whole level with each car's path over it, coloured by speed (palette.hpp
// speedColor), on a black band where the driver braked and a magenta band where
// a tyre slid, a ring at every checkpoint crossed, and a legend at the right.
#include "traction/level.hpp"
#include "traction/render/canvas.hpp"
#include "traction/render/run_trace.hpp"
#include "traction/render/view.hpp"

namespace traction::render {

/// Draws onto the whole canvas; returns the view the map was drawn with.
View drawOverview(Canvas& canvas, const LevelDef& level, const RunTrace& trace);

}  // namespace traction::render
