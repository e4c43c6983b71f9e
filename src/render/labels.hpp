#pragma once
// Text labels on pictures that stay readable and apart (private to
// src/render/): each on a dark plate, so white text reads on snow as on
// asphalt, and placed where it covers no other label or panel (issue 38:
// labels white on snow, under the racing line, "FINISH" under the scale
// bar). The pictures record each plate (PictureLayout) so a test can check
// them against each other.
#include <string>
#include <vector>

#include "traction/render/canvas.hpp"

namespace traction::render {

/// The plate of text whose top-left corner is (x, y), px: the text's box
/// and 2 px (times the scale) round it.
RectI labelPlate(int x, int y, const std::string& text, int scale);

/// Draws `text` at (x, y) on its plate; returns the plate.
RectI drawPlatedLabel(Canvas& canvas, int x, int y, const std::string& text, int scale, Rgba ink = Rgba{255, 255, 255});

/// Whether two boxes share a pixel.
bool overlaps(RectI a, RectI b);

/// Places labels round their anchors within `bounds`, each clear of what
/// was reserved and of the labels placed before it.
class LabelPlacer {
public:
    explicit LabelPlacer(RectI bounds) : bounds_(bounds) {}
    /// Something a label must not cover (a panel, a marker, another
    /// picture's labels).
    void reserve(RectI box) { taken_.push_back(box); }
    /// Draws `text` near `anchor`, `gap` px from it: right of it, left,
    /// above, below, then the diagonals, further out twice; the first spot
    /// inside the bounds that covers nothing taken, else the one covering
    /// least. Returns the plate (reserved from now on).
    RectI place(Canvas& canvas, PointF anchor, float gap, const std::string& text, int scale,
                Rgba ink = Rgba{255, 255, 255});

private:
    RectI bounds_;
    std::vector<RectI> taken_;
};

}  // namespace traction::render
