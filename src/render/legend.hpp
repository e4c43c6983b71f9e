#pragma once
// The legend panel at the right of the overview and level pictures, and a
// scale bar (private to src/render/).
#include <string>
#include <vector>

#include "traction/level.hpp"
#include "traction/render/canvas.hpp"
#include "traction/render/level_art.hpp"
#include "traction/render/view.hpp"

namespace traction::render {

struct LegendEntry {
    enum class Kind {
        Title,   ///< text, larger
        Text,    ///< text alone
        Swatch,  ///< a filled square of `color`, then text
        Ring,    ///< a ring of `color`, then text
        Line,    ///< a short band of `color`, then text
        Ramp,    ///< the speed colour ramp, text under it
        Gap,     ///< some space
    };
    Kind kind = Kind::Text;
    Rgb color;
    std::string text;
};

/// Width the entries need, px, padding included.
int legendWidth(const std::vector<LegendEntry>& entries, int scale);

/// Draws the entries top to bottom on a dark panel filling `area`, and with
/// `scale_of` the map's scale bar at the panel's bottom (in the panel, so
/// it covers nothing on the map).
void drawLegend(Canvas& canvas, RectI area, const std::vector<LegendEntry>& entries, int scale,
                const View* scale_of = nullptr);

/// The level picture (level_picture.hpp) with `first` at the legend's top
/// (the racing-line picture's title and figures).
/// With `defer_labels` the map's labels are left for the caller to draw
/// last (drawLevelLabels with levelPictureArt's options).
struct PictureLayout;
View drawLevelPictureWith(Canvas& canvas, const LevelDef& level, const std::vector<LegendEntry>& first,
                          PictureLayout* layout, bool defer_labels = false);
/// The level art options of the level picture at font scale `scale`.
LevelArtOptions levelPictureArt(int scale, PictureLayout* layout);

/// A bar of a round length (10, 20, 50, 100 … m) about a sixth of `max_px`
/// long, labelled, with its left end at (x, y).
void drawScaleBar(Canvas& canvas, const View& view, int x, int y, int max_px, int scale);

}  // namespace traction::render
