#pragma once
// A tyre's self-aligning moment (issue 34, telemetry): the lateral force acts
// a pneumatic trail t behind the contact patch's centre, so the tyre feels
// M_z = −t·F_y about its vertical axis (it turns the wheel back toward its
// motion: what a driver feels through the rim, and what force feedback plays).
// The trail follows the brush model (Pacejka, Tyre and Vehicle Dynamics,
// 3rd ed., §3.2): with θ the normalised slip (0 rolling straight, 1 where
// the whole patch slides: the thesis curve's peak),
//   t(θ) = t0·(1 − θ)³/(1 − θ + θ²/3),
// t0 the trail at small slip (a third of the patch's half-length). The
// moment is a diagnostic: the model steers its road wheels kinematically,
// so it never feeds back into the motion. Pure: no Box2D.

namespace traction::physics {

/// A typical car tyre's pneumatic trail at small slip, m (Gillespie,
/// Fundamentals of Vehicle Dynamics, ch. 8: 2–5 cm for passenger tyres).
inline constexpr double kPneumaticTrailAtZeroM = 0.03;

/// The pneumatic trail at normalised slip `theta` (clamped to [0, 1]: past
/// the peak the whole patch slides and the trail is 0), m.
double pneumaticTrail(double theta, double trail_at_zero_m = kPneumaticTrailAtZeroM);

/// The self-aligning moment of a lateral force `lateral_force_n` (tyre frame,
/// + left) at normalised slip `theta`, N·m (+ counter-clockwise from above).
double aligningMoment(double lateral_force_n, double theta, double trail_at_zero_m = kPneumaticTrailAtZeroM);

}  // namespace traction::physics
