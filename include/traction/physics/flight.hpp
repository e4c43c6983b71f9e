#pragma once
// A car off a ramp (issue 31; docs/physics.md, "Jumps"): the top-down World
// keeps its plane motion, and its height above the ground flies apart from it,
// ballistic under gravity, until it lands with a load spike on its tyres.
// SI units: m, s, m/s, N.

namespace traction::physics {

/// The rising speed a car leaves a ramp's lip with, m/s: its speed along the
/// ramp's way up, v (m/s; ≤ 0: it leaves backwards, and does not fly), on a
/// ramp of take-off angle θ (rad): v·tan θ. The car keeps v in the plane
/// (the top-down World has it), so its velocity leaves at θ to the ground.
double launchVerticalSpeed(double speed_along_mps, double angle_rad);

/// The ballistic airtime of a launch at rising speed vz on level ground, s:
/// 2·vz/g.
double airtime(double vertical_speed_mps);

/// One tick of flight: the height and rising speed after dt under gravity
/// alone (exact for constant g: h + vz·dt − g·dt²/2, vz − g·dt).
struct FlightStep {
    double height_m = 0.0;
    double vertical_speed_mps = 0.0;
};
FlightStep flightStep(double height_m, double vertical_speed_mps, double dt);

/// The load a landing puts on the tyres together, N, on top of the weight:
/// the momentum m·v of the impact taken by the suspension over `duration_s`
/// (a rectangular pulse): m·v/duration. v: the falling speed (≥ 0; 0 for a
/// non-positive one), duration > 0.
double landingLoad(double mass_kg, double impact_speed_mps, double duration_s);

}  // namespace traction::physics
