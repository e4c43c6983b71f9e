#pragma once
// Frames of a run or a race for the camera asked for (`traction render` and
// `traction race` --camera, PNG frames and video alike):
//   follow, look-ahead, chase  one car (SceneRenderer's cameras)
//   leader                     the car leading the race (once it has led 1 s)
//   overview                   the whole level, every car, the racing line
//   split                      2×2: four cars, each quarter following one
// with a race panel (every car's position and lap) when the level has
// checkpoints: top right over a following camera, beside the level for the
// overview (fitted into the rest), in a strip of its own under a split's
// quarters, so it never covers a car's HUD. The standings come from the
// World after each tick (traction::race::Standings); at a race's end drawResults() lays a results card
// over the frame.
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "traction/level.hpp"
#include "traction/race/standings.hpp"
#include "traction/render/canvas.hpp"
#include "traction/render/scene.hpp"
#include "traction/render/view.hpp"
#include "traction/vec2.hpp"
#include "traction/world.hpp"

namespace traction::render {

struct CameraFramesOptions {
    int width = 1280, height = 720;      ///< the frame, px
    CameraMode camera = CameraMode::Follow;
    /// The car followed (follow, look-ahead, chase) and whose HUD the
    /// overview shows; the split's first quarter (cars car .. car + 3).
    std::size_t car = 0;
    /// Following cameras: world top to bottom, m (a split's quarter shows
    /// half: its cars at the scale of a full frame).
    double follow_view_height_m = 90.0;
    /// Drawn by the overview camera (a closed loop, m); empty: none.
    std::vector<Vec2> racing_line;
    bool race_panel = true;              ///< the positions panel, when the level has checkpoints
    Look look = Look::Flat;              ///< SceneOptions::look
    /// The race's laps, for the panel ("L2/3", "FIN" once done); 0: not known ("L2").
    int race_laps = 0;
    /// The race's cars, for the room a split's panel strip takes (0: room for 8).
    std::size_t cars = 0;
};

class CameraFrames {
public:
    /// Throws std::invalid_argument for a bad size or a null level.
    CameraFrames(std::shared_ptr<const LevelDef> level, CameraFramesOptions options);
    ~CameraFrames();
    CameraFrames(const CameraFrames&) = delete;
    CameraFrames& operator=(const CameraFrames&) = delete;

    /// After each tick (and once at the start): skid marks, and the race
    /// standings from `world` (whose tick `scene` was captured from).
    void addTick(const SceneSnapshot& scene, const World& world);
    /// Draws `scene` (a tick's, or one interpolated between two) into frame().
    void draw(const SceneSnapshot& scene);
    /// The results card over the frame last drawn: every car's position,
    /// number, finishing time and gap (or laps done), as the standings end;
    /// clear of the HUDs and the panel where the frame has room for it, else
    /// clear of the HUDs over the panel (which it stands for); overlays() then
    /// lists what is still shown with it last (it alone if no place was clear).
    void drawResults();
    const Canvas& frame() const;

    /// What the last frame drew over the picture, px: each HUD (a split's
    /// four), the race panel, the results card; each never covers another.
    struct Overlay {
        enum class Kind { Hud, Panel, Results } kind;
        RectI box;
    };
    const std::vector<Overlay>& overlays() const;
    /// The race panel's rows as last drawn ("1  CAR 3  L2/3"), leader first.
    const std::vector<std::string>& panelRows() const;
    /// The results card's rows as last drawn ("1  CAR 3  54.12 S  -").
    const std::vector<std::string>& resultRows() const;

    /// Car indices (World::vehicles() order) by race position after the last
    /// addTick, the leader first (traction::race's Standings: laps and
    /// checkpoints passed, then the distance to the next checkpoint).
    /// Without checkpoints: index order.
    const std::vector<std::size_t>& order() const;
    /// The race's standings after the last addTick (gaps, wrong way, …).
    const race::Standings& standings() const;
    /// The car the leader camera follows: the leader, once it has led for a
    /// second (cars side by side trade the lead tick by tick; the camera
    /// cuts to a new leader, it does not shake between them).
    std::size_t followedLeader() const;
    /// The split's quarter q: 0 top left, 1 top right, 2 bottom left, 3 bottom right, px.
    RectI quarter(int q) const;
    /// The view the last frame (or, in a split, quarter q) was drawn through.
    const View& view(int quarter = 0) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace traction::render
