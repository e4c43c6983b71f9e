#pragma once
// The whole level (or, for a run that covers a small part of it, that part:
// overviewView) with each car's path over it, coloured by speed (palette.hpp
// speedColor), on a black band where the driver braked and a magenta band where
// a tyre slid, a ring at every checkpoint crossed, and a legend at the right.
#include "traction/level.hpp"
#include "traction/render/canvas.hpp"
#include "traction/render/run_trace.hpp"
#include "traction/render/view.hpp"

namespace traction::render {

/// Draws onto the whole canvas; returns the view the map was drawn with.
View drawOverview(Canvas& canvas, const LevelDef& level, const RunTrace& trace);

/// The overview's view into `area`: the whole level, or a run's own extent
/// and some ground round it when its paths span under 40 % of the level
/// both ways (a brake test on one straight).
View overviewView(const LevelDef& level, const RunTrace& trace, RectI area);

}  // namespace traction::render
