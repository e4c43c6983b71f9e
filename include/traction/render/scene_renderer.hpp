#pragma once
// Frames of a running level: the level's still parts are rasterised once into
// a cached background at the camera's scale (in the surfaces' colours the
// scene has: setSurface's rain redraws it darker); each frame blits the part
// in view, then draws props, cars, tyres and the HUD on top. Skid marks are
// stamped with their tick: the last kSkidMarkRollbackTicks ticks' are drawn
// over the background each frame, and a tick that comes again (a rollback)
// takes back the marks from it on; older ones build up in the cached
// background, so a frame costs about a screen copy plus the cars, whatever
// the level (docs/rendering.md).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "traction/level.hpp"
#include "traction/level_geometry.hpp"
#include "traction/render/canvas.hpp"
#include "traction/render/scene.hpp"
#include "traction/render/view.hpp"
#include "traction/vec2.hpp"

namespace traction::render {

/// How far back a rollback may go and still leave the skid marks a run
/// without it leaves, ticks (a deeper one starts each tyre's mark afresh).
inline constexpr std::uint64_t kSkidMarkRollbackTicks = 64;

/// A skid mark: a tyre's way over one tick while it skidded.
struct SkidMark {
    Vec2 a, b;                ///< from, to, m
    double width_m = 0.28;    ///< the tyre's width, m
    std::uint64_t tick = 0;   ///< the scene's tick that laid it
    double time_s = 0.0;      ///< the scene's time then, s (the game look fades it by its age)
    bool operator==(const SkidMark& o) const {
        return a == o.a && b == o.b && width_m == o.width_m && tick == o.tick && time_s == o.time_s;
    }
};

struct SceneOptions {
    int width = 1280, height = 720;     ///< frame size, px (1..kMaxCanvasSide)
    double follow_view_height_m = 90.0; ///< follow camera: world shown top to bottom, m
    bool hud = true;                    ///< speed, rpm, gear and surfaces of the focus car
    bool skid_marks = true;
    /// Flat or Game (view.hpp). In the game look skid marks fade over
    /// kSkidMarkLifeS and the chase camera turns the cached ground.
    Look look = Look::Flat;
    /// A racing line to draw on the ground (a closed loop of points, m;
    /// traction/racing_line.hpp), in kRacingLineColor; empty: none.
    std::vector<Vec2> racing_line;
    /// Each car's colour by its index in the scene; cars past the list's end
    /// (all, when it is empty) take the palette's carColor(index).
    std::vector<Rgb> car_colors;
    /// The overview camera fits the level into this part of the frame (px;
    /// w or h 0: the whole frame), so a panel beside it covers none of it.
    RectI overview_area{};
};

class SceneRenderer {
public:
    /// Throws std::invalid_argument for a bad frame size or a null level.
    SceneRenderer(std::shared_ptr<const LevelDef> level, SceneOptions options = {});
    ~SceneRenderer();
    SceneRenderer(const SceneRenderer&) = delete;
    SceneRenderer& operator=(const SceneRenderer&) = delete;

    /// Lays down a skid mark for every skidding tyre from where it was at the
    /// previous call to where it is now. Call once per tick, after the step.
    /// A scene of a tick not after the last one's (a rollback re-simulating
    /// from it) first takes back the marks of that tick and later, and the
    /// tyres' places go back to that tick's, so the marks are what the state
    /// says (up to kSkidMarkRollbackTicks back).
    void addSkidMarks(const SceneSnapshot& now);
    /// Forgets the marks (a restart).
    void clearSkidMarks();
    std::size_t skidMarkCount() const;
    /// The marks laid, oldest first.
    const std::vector<SkidMark>& skidMarks() const;

    /// Draws a frame of `scene` into frame(): the follow camera centres on car
    /// `focus` (clamped to the cars there are), whose HUD is shown.
    void draw(const SceneSnapshot& scene, CameraMode camera, std::size_t focus = 0);

    const Canvas& frame() const;
    /// The frame, to draw more on top (a window's help line).
    Canvas& frame();
    /// The view of the last frame drawn (world to frame pixels).
    const View& view() const;
    /// The follow and look-ahead cameras' zoom: world shown top to bottom, m
    /// (1..100000; throws std::invalid_argument outside). The cached
    /// background is redrawn at the new scale with the next frame.
    void setFollowViewHeight(double metres);
    double followViewHeight() const;
    /// The view the camera would use for `scene` (without drawing). The
    /// following cameras stay within the level and its margin (levelBounds
    /// + 10 m): near an edge the car is off centre rather than the frame
    /// half empty; a level smaller than the view is centred.
    View cameraView(const SceneSnapshot& scene, CameraMode camera, std::size_t focus) const;
    /// The box the HUD covered in the last frame, px ({} without a HUD).
    RectI hudBox() const;

    struct Impl;

private:
    static void drawMoving(Impl& m, const SceneSnapshot& scene, std::size_t focus);
    std::unique_ptr<Impl> impl_;
};

/// Where a following camera centres its view of view_w_m × view_h_m (turned
/// by angle_rad) meant for `centre`: moved so the view stays inside `box`,
/// or the box's centre on an axis where the view is the larger (m). A
/// north-up view keeps `centre` out of the `top_band` share of its height at
/// the top (the HUD's band: the following cameras give the HUD's height),
/// reaching past the box's top edge if it must.
Vec2 clampedCentre(const Aabb& box, Vec2 centre, double view_w_m, double view_h_m, double angle_rad,
                   double top_band = 0.0);

/// How long a skid mark lasts in the game look, s: fully dark when laid,
/// gone after this (the flat look keeps every mark).
constexpr double kSkidMarkLifeS = 20.0;

/// Draws one car (body, windscreen towards the front, tyres at their angles).
void drawCar(Canvas& canvas, const CarSnapshot& car, const View& view, Rgb body);

}  // namespace traction::render
