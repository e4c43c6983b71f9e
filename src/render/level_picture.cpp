#include "traction/render/level_picture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>
#include <set>
#include <string>

#include "legend.hpp"
#include "traction/physics/constants.hpp"
#include "traction/render/level_art.hpp"
#include "traction/render/palette.hpp"

namespace traction::render {

namespace {

}  // namespace

View drawLevelPicture(Canvas& canvas, const LevelDef& level, PictureLayout* layout) {
    return drawLevelPictureWith(canvas, level, {}, layout);
}

LevelArtOptions levelPictureArt(int scale, PictureLayout* layout) {
    LevelArtOptions art;
    art.dynamic_props = true;
    art.spawns = true;
    art.driving_line = true;
    art.labels = true;
    art.min_line_px = 1.0f;
    art.text_scale = scale;
    art.label_boxes = layout ? &layout->labels : nullptr;
    return art;
}

View drawLevelPictureWith(Canvas& canvas, const LevelDef& level, const std::vector<LegendEntry>& first,
                          PictureLayout* layout, bool defer_labels) {
    const int w = canvas.width(), h = canvas.height();
    const int s = std::max(1, std::min(w / 640, h / 360));

    // The surfaces the level shows: the default and every painted one, in
    // the level's table order.
    std::set<int> used{level.default_surface};
    for (const LevelRegion& r : level.regions) used.insert(r.surface);
    std::vector<LegendEntry> entries = first;
    entries.push_back({LegendEntry::Kind::Title, {}, level.name.empty() ? "LEVEL" : level.name});
    entries.push_back({LegendEntry::Kind::Text, {}, "SURFACES (MU ROAD)"});
    char buf[128];
    for (int i : used) {
        const SurfaceDef& sd = level.surfaces.at(static_cast<std::size_t>(i));
        std::snprintf(buf, sizeof buf, "%s %.2f%s", sd.name.c_str(), sd.adhesion,
                      i == level.default_surface ? " (DEFAULT)" : "");
        entries.push_back({LegendEntry::Kind::Swatch, sd.color, buf});
    }
    entries.push_back({LegendEntry::Kind::Gap, {}, ""});
    entries.push_back({LegendEntry::Kind::Line, kWallColor, "WALL"});
    if (!blockWalls(level).empty()) entries.push_back({LegendEntry::Kind::Swatch, kBlockColor, "BLOCK (OUT OF PLAY)"});
    entries.push_back({LegendEntry::Kind::Swatch, kObstacleColor, "OBSTACLE"});
    entries.push_back({LegendEntry::Kind::Swatch, kPropColor, "PROP (MOVES)"});
    entries.push_back({LegendEntry::Kind::Line, kCheckpointColor, "CHECKPOINT (NUMBERED)"});
    entries.push_back({LegendEntry::Kind::Swatch, Rgb{15, 15, 15}, "FINISH (CHECKERED)"});
    entries.push_back({LegendEntry::Kind::Line, kDrivingLineColor, "DRIVING LINE"});
    entries.push_back({LegendEntry::Kind::Text, {}, "ARROWS: SPAWNS, SLOPES"});
    // Scenery is only drawn: say so, or a tree reads as a thing to hit.
    if (!level.scenery.empty()) entries.push_back({LegendEntry::Kind::Text, {}, "SCENERY: NO CONTACT"});
    const int legend_w = std::min(legendWidth(entries, s), w / 2);

    const View view = pictureView(level, RectI{0, 0, w - legend_w, h});
    LevelArtOptions art = levelPictureArt(s, layout);
    art.defer_labels = defer_labels;
    drawLevel(canvas, level, view, art);
    // The slopes' arrows and grades are labels too: deferred with the others
    // (the racing line went over them), and recorded with them.
    if (!defer_labels) drawSlopeArrows(canvas, level, view, s, nullptr, layout ? &layout->labels : nullptr);
    const RectI legend{w - legend_w, 0, legend_w, h};
    drawLegend(canvas, legend, entries, s, &view);
    if (layout) {
        layout->panels.push_back(legend);
        for (const LegendEntry& e : entries)
            if (e.kind == LegendEntry::Kind::Swatch) layout->swatches.push_back(e.color);
    }
    return view;
}

}  // namespace traction::render
