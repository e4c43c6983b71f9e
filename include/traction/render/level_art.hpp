#pragma once
// A level's still parts drawn onto a canvas: the painted surfaces in paint
// order, walls, obstacles, checkpoints and the finish, optionally spawns and
// the driving line. What the frame renderer caches once, and what the level
// and overview pictures start from.
#include <cstddef>
#include <vector>

#include "traction/level.hpp"
#include "traction/world.hpp"
#include "traction/level_geometry.hpp"
#include "traction/render/canvas.hpp"
#include "traction/render/view.hpp"

namespace traction::render {

/// Everything a level places: regions, walls, obstacles, spawns, checkpoints
/// and the driving line (spawns ± 50 m for a level with nothing else), m.
Aabb levelBounds(const LevelDef& level);

struct LevelArtOptions {
    bool checkpoints = true;        ///< checkpoint lines, the finish checkered
    bool dynamic_props = false;     ///< props where they start (frames draw them moving)
    bool spawns = false;            ///< numbered arrows
    bool driving_line = false;      ///< a thin line along the route
    bool labels = false;            ///< checkpoint numbers
    bool slopes = false;            ///< downhill arrows with the grade (drawSlopeArrows)
    bool shade_out_of_play = true;  ///< darken the ground outside the wall round the track (playLoop)
    float min_line_px = 1.5f;       ///< walls and lines at least this wide, px
    int text_scale = 1;             ///< font scale for labels
    /// When given, each label's plate (checkpoint numbers, FINISH, spawn
    /// numbers) is added here, px: what other labels must keep clear of.
    std::vector<RectI>* label_boxes = nullptr;
    /// Leave the labels out; the caller draws them last with drawLevelLabels
    /// (over a racing line drawn on the level, say).
    bool defer_labels = false;
    /// The game look (SceneOptions::look): the ground textured by surface,
    /// soft shadows south-east of walls and blocks.
    bool game = false;
};

/// A view showing the whole level (levelBounds plus a 6 m margin of ground)
/// fitted into `area`: the level and overview pictures, beside their legend.
View pictureView(const LevelDef& level, RectI area);

/// The wall round the track: the largest loop with a spawn inside; −1 when
/// the level has none (no loops, or spawns outside them all).
int playLoop(const LevelDef& level);

/// The closed walls that enclose blocks out of play (houses, a forest, an
/// island): loops with no spawn inside. The loop round the track holds the
/// spawns, so it is not one. Indices into level.walls.
std::vector<std::size_t> blockWalls(const LevelDef& level);

/// Fills the whole canvas with the default surface, then draws the level
/// through `view`.
void drawLevel(Canvas& canvas, const LevelDef& level, const View& view,
               const LevelArtOptions& options = {});

/// The same picture, but only the pixels of `area` are drawn (the canvas is
/// clipped to it) and only what overlaps it is visited: how a cached picture
/// (the level editor's) redraws the part an edit changed or a scroll
/// uncovered. The pixels equal drawLevel's there.
void drawLevelArea(Canvas& canvas, const LevelDef& level, const View& view, RectI area,
                   const LevelArtOptions& options = {});

/// The labels drawLevel puts last (checkpoint numbers and FINISH with
/// options.labels, spawn numbers with options.spawns), each on a dark plate
/// recorded in options.label_boxes.
void drawLevelLabels(Canvas& canvas, const LevelDef& level, const View& view, const LevelArtOptions& options);

/// How far outside an object's own bounds its picture may reach, px (wall and
/// line widths, rims, labels): what an area redraw must add round a change.
constexpr int kLevelArtReachPx = 48;

/// Where checkpoint `index`'s label ("3", "FINISH") is centred, m: a fifth
/// of the way from `a` to `b`, or, where at this zoom (px/m) and font scale
/// it would cover a spawn or its number, the first of a few points along the
/// checkpoint that covers fewer (issue 23: the grid's numbers covered
/// FINISH). It depends on the spawns: a cached picture redraws a checkpoint
/// whose label a spawn's edit moved.
Vec2 checkpointLabelPoint(const LevelDef& level, std::size_t index, double pixels_per_metre, int text_scale);

/// An arrow downhill with the grade ("5°") at the middle of each sloped
/// region; one arrow for regions sharing a centre and a slope. `scale`: the
/// font and line scale (1 at 640×360); `cull`: only regions overlapping it (m).
void drawSlopeArrows(Canvas& canvas, const LevelDef& level, const View& view, int scale,
                     const Aabb* cull = nullptr);

/// A dynamic prop (or any obstacle) drawn at a pose; `color` fills it.
void drawObstacle(Canvas& canvas, const LevelShape& shape, Vec2 center, double angle_rad,
                  const View& view, Rgb color, float min_line_px);

/// The walls and static obstacles a game added to the World
/// (World::addedStatics; a replay's wall, box and circle events), drawn as
/// the level's own are.
void drawAddedStatics(Canvas& canvas, const std::vector<AddedStatic>& statics, const View& view,
                      float min_line_px);

}  // namespace traction::render
