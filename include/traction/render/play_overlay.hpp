#pragma once
// What a driver sees over the frame besides the car's own dials (the frame
// renderer's HUD): the next checkpoint marked on the track with an arrow from
// the car to it, a race panel (position, lap n of N, current, last and best
// lap times, the gearbox selector), a minimap with every car, the latest race
// message ("LAP 2 OF 3", "FINISHED 1ST"), a help line on a dark band so it
// reads on snow as on asphalt, and optionally the frames per second.
// `traction play` and the level editor's test drive both draw it.
#include <memory>
#include <string>
#include <vector>

#include "traction/level.hpp"
#include "traction/render/canvas.hpp"
#include "traction/render/play_session.hpp"
#include "traction/render/view.hpp"

namespace traction::render {

struct PlayOverlayOptions {
    std::string help;     ///< the help line ("" for none)
    bool minimap = true;
    bool fps = false;     ///< show `fps`
    double fps_value = 0.0;
};

class PlayOverlay {
public:
    /// For frames of width × height px (the minimap is sized from them).
    PlayOverlay(std::shared_ptr<const LevelDef> level, int width, int height);
    ~PlayOverlay();
    PlayOverlay(const PlayOverlay&) = delete;
    PlayOverlay& operator=(const PlayOverlay&) = delete;

    /// Draws over `frame`, whose world was drawn through `view`.
    void draw(Canvas& frame, const PlaySession& session, const View& view, const PlayOverlayOptions& options);

    /// Where the minimap goes on the frame, px.
    RectI minimapRect() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// The colour a medal's target and name are drawn in (white for none).
Rgb medalColor(Medal medal);

/// The race panel's target lines for a level with target times, each with
/// the medal it names: "GOLD 44.50", "SILVER 50.40", "BRONZE 1:03.00", then
/// what the best lap so far (`best_lap_s`, 0: none yet) beat: "MEDAL GOLD",
/// or "MEDAL -" (no lap yet, or slower than bronze).
struct TargetLine {
    std::string text;
    Medal medal = Medal::None;
};
std::vector<TargetLine> targetLines(const LevelTargetTimes& targets, double best_lap_s);

/// "45.32" under a minute, "1:05.32" from one; "-" for 0 (no time yet).
std::string raceClock(double seconds);

}  // namespace traction::render
