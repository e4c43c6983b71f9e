#pragma once
// The renderer's colours, named so tests and tools can look for them. Car
// and path colours are chosen apart from every built-in surface colour.
#include <cstddef>
#include <string>

#include "traction/render/canvas.hpp"
#include "traction/surface.hpp"

namespace traction::render {

/// Car i's body colour (a short palette that repeats after 6 cars).
Rgb carColor(std::size_t index);
/// The name the car of World::vehicles() index `index` goes by on screen:
/// "CAR 3" for index 2, numbered from 1 as the results table and file
/// number it. The HUD, the race panel and the results card all say it so.
std::string carName(std::size_t index);

/// A path's colour for a speed, as a fraction of the run's top speed
/// (clamped to 0..1): fully saturated hues from blue (slow) through cyan,
/// green and yellow to red (fast), so one channel is always 255 and one 0.
Rgb speedColor(double fraction);

inline constexpr Rgb kTyreColor{18, 18, 18};
inline constexpr Rgb kWallColor{185, 55, 45};
/// Inside a block: a closed wall with no spawn in it (houses, a forest).
inline constexpr Rgb kBlockColor{92, 78, 72};
inline constexpr Rgb kObstacleColor{120, 96, 78};
/// Laid over the ground outside the wall round the track (out of play).
inline constexpr Rgba kOutOfPlayShade{0, 0, 0, 110};
/// A ground colour as it shows out of play (kOutOfPlayShade over it; the
/// renderer's blending may differ from this by a unit per channel).
constexpr Rgb outOfPlay(Rgb c) {
    const int keep = 255 - kOutOfPlayShade.a;
    return {static_cast<std::uint8_t>(c.r * keep / 255), static_cast<std::uint8_t>(c.g * keep / 255),
            static_cast<std::uint8_t>(c.b * keep / 255)};
}
inline constexpr Rgb kPropColor{240, 130, 20};
/// Checkpoint lines: dashes of these two, so they show on dark and light ground.
inline constexpr Rgb kCheckpointColor{250, 250, 250};
inline constexpr Rgb kCheckpointDash{20, 20, 20};
/// The racing line a race's frames show (SceneOptions::racing_line).
inline constexpr Rgb kRacingLineColor{255, 240, 110};
/// The level picture's driving line.
inline constexpr Rgb kDrivingLineColor{40, 110, 230};
/// Skid marks: dark rubber, blended so repeated passes darken.
inline constexpr Rgba kSkidColor{22, 20, 20, 170};
/// Overview: the band under the path where the driver braked, and where a tyre slid.
inline constexpr Rgb kBrakeMarkColor{0, 0, 0};
inline constexpr Rgb kSlideMarkColor{255, 0, 255};
/// Plots: axes, and the background they are drawn on.
inline constexpr Rgb kAxisColor{0, 0, 0};
inline constexpr Rgb kPlotBackground{255, 255, 255};

}  // namespace traction::render
