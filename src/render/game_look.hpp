#pragma once
// The renderer's "game" look (private to src/render/; SceneOptions::look):
// what a game could show, where the flat look is for plots and tests.
//   - the ground textured by its surface, from the world position alone (so
//     every frame and every cached area agree): asphalt's grain, concrete's
//     slabs, cobbles, dirt and mud with wet patches, gravel's stones, grass,
//     packed snow and drifts of powder, ice with streaks, cracks and a sheen;
//   - soft shadows under walls, blocks and cars (towards the south-east, as
//     from a sun in the north-west);
//   - cars shaded, with windows, lights and wheels at their angles;
//   - tyre marks that fade (SceneRenderer draws them by their age).
// Every pattern is a pure function of (surface, position) through an integer
// hash: no state, no allocation per pixel, the same on every machine.
#include <string>

#include "traction/level.hpp"
#include "traction/level_ground.hpp"
#include "traction/render/canvas.hpp"
#include "traction/render/scene.hpp"
#include "traction/render/view.hpp"

namespace traction::render {

/// What a surface looks like, from its name ("wet_asphalt": WetAsphalt;
/// "powder", "slush" and any other name have theirs or a plain grain).
enum class SurfaceLook { Asphalt, WetAsphalt, Concrete, Cobbles, Dirt, WetDirt, Mud, Gravel, Grass, Snow, Powder, Slush,
                         Ice, Plain };
SurfaceLook surfaceLook(const std::string& surface_name);

/// The textured colour of a surface whose flat colour is `base` at world
/// point `p` (m), seen at `pixels_per_metre`.
Rgb texturedColour(SurfaceLook look, Rgb base, Vec2 p, double pixels_per_metre);

/// Textures the ground in `area` of `canvas` (px; drawn through `view`):
/// each pixel's surface from `ground`, its flat colour replaced by
/// texturedColour's. Pixels whose colour is not their surface's flat colour
/// (something already drawn over the ground) are left as they are.
void textureGround(Canvas& canvas, const LevelGround& ground, const View& view, RectI area);

/// A wall as a race's barrier: striped red and white, 2 m a stripe, on a
/// dark edge.
void drawBarrier(Canvas& canvas, const std::vector<Vec2>& points, bool loop, double width_m, const View& view,
                 float min_px);

/// The blocks out of play (pixels of `block`, the flat fill, in `area`)
/// as what they stand for: tree tops where the level's ground is natural
/// (grass, dirt, snow), roofs in a town.
void textureBlocks(Canvas& canvas, Rgb block, bool forest, bool snowy, const View& view, RectI area);

/// A soft shadow of a closed or open polyline `width_m` wide (a wall), or of
/// a filled polygon (a block), cast `offset_m` to the south-east.
void wallShadow(Canvas& canvas, const std::vector<Vec2>& points, bool loop, double width_m, const View& view);
void blockShadow(Canvas& canvas, const std::vector<Vec2>& points, const View& view);

/// The north-up picture `source` (drawn through `source_view`) into the
/// turned `view` of `target`, nearest pixel; beyond it, `outside`.
void blitTurned(const Canvas& source, const View& source_view, Canvas& target, const View& view, Rgb outside);

/// A car in the game look: its shadow, the body shaded (darker flanks, a
/// lighter roof line), windscreen and rear window, head and tail lights, and
/// the wheels at their angles over it.
void drawGameCar(Canvas& canvas, const CarSnapshot& car, const View& view, Rgb body);

}  // namespace traction::render
