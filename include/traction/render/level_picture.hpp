#pragma once
// A level alone, for designers: the map with spawns, checkpoints (numbered,
// the finish checkered) and the driving line, and a legend of its surfaces
// (colour, name, adhesion) and symbols at the right.
#include "traction/level.hpp"
#include "traction/render/canvas.hpp"
#include "traction/render/view.hpp"

#include <vector>

namespace traction::render {

/// Where a picture put its text, px: each label's plate on the map, and
/// the panels (the legend column with the scale bar at its foot) that
/// nothing on the map may sit under. Tests check that none overlaps another.
struct PictureLayout {
    std::vector<RectI> labels;
    std::vector<RectI> panels;
    /// The legend's swatches (surfaces, blocks, obstacles, props), in its order.
    std::vector<Rgb> swatches;
};

/// Draws onto the whole canvas; returns the view the map was drawn with.
/// `layout`, when given, receives where the labels and the legend went.
View drawLevelPicture(Canvas& canvas, const LevelDef& level, PictureLayout* layout = nullptr);

}  // namespace traction::render
