#pragma once
// The lap on the map (issue 23, point 2): where the AI car went on an F6 lap
// or an F7 race (the winner), tick by tick, with its speed and whether it
// braked or slid, the slowest corner and the top speed, and the racing line
// the speed plan drove (traction laptime's). What the editor draws over the
// level until X clears it. Pure data and rules here; editor_view.cpp draws it.
#include <string>
#include <vector>

#include "traction/render/canvas.hpp"
#include "traction/vec2.hpp"
#include "traction/vehicle_state.hpp"
#include "traction/driver_input.hpp"

namespace traction::editor {

struct LapSample {
    Vec2 p;                 ///< the car's centre, m
    double speed_mps = 0;   ///< m/s
    bool braking = false;   ///< the brake pedal past a quarter
    bool sliding = false;   ///< a tyre past 8° of slip angle or 20 % of slip ratio, moving
};

struct LapTrace {
    std::vector<LapSample> samples;   ///< a tick apart at most, thinned to one every 0.5 m
    std::vector<Vec2> racing_line;    ///< the course's line, m
    std::string what;                 ///< "AI lap, buggy, 53.72 s (predicted 50.76 s)"
};

/// One sample of a car's tick.
LapSample lapSample(const VehicleState& state, const DriverInput& input);

/// Adds a sample, keeping one every `spacing_m` (a braking or sliding one
/// always, so a short lock-up still shows).
void addSample(LapTrace& trace, const LapSample& s, double spacing_m = 0.5);

/// Where the top speed was, and the slowest corner: the lowest speed the car
/// slowed to by 3 m/s or more and gained 3 m/s or more from again, once it
/// had first reached half its top speed (the standing start and a gear
/// change's dip do not count). −1 when there is none.
struct LapMarks {
    int top = -1;
    int slowest = -1;
};
LapMarks lapMarks(const std::vector<LapSample>& samples);

/// Blue at a standstill through green and yellow to red at `top_mps`.
render::Rgba speedColour(double speed_mps, double top_mps);

}  // namespace traction::editor
