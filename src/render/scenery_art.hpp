#pragma once
// The bundled scenery library drawn (private to src/render/): a tree, a
// grandstand, a stack of tyres, a building, each from its footprint
// (traction::sceneryShape) in a few flat shapes, top down. Decoration only:
// the World never sees scenery.
#include "traction/level.hpp"
#include "traction/render/canvas.hpp"
#include "traction/render/view.hpp"

namespace traction::render {

/// Draws `piece` through `view`; `game`: with a soft shadow south-east, as
/// the game look's walls and blocks have.
void drawScenery(Canvas& canvas, const LevelScenery& piece, const View& view, bool game);

}  // namespace traction::render
