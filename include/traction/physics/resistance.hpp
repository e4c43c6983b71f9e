#pragma once
// Resistance forces on a moving car (thesis §2.1.1, §4.2–4.4).
#include "traction/vec2.hpp"

namespace traction::physics {

/// Drag constant of one axis, N·s²/m²: −½·ρ·A·C_d (thesis §4.2 "DRAG").
/// area_m2: projected area on that axis; cd: drag coefficient; rho: kg/m³.
double dragConstant(double area_m2, double cd, double rho);

/// Aerodynamic drag in the vehicle frame, N: F = c ∘ v · |v| (thesis §4.2).
/// v_local: velocity in the vehicle frame (x forward, y left), m/s;
/// drag_constant: per-axis constants from dragConstant() (negative), N·s²/m².
Vec2 dragForce(Vec2 v_local, Vec2 drag_constant);

/// The share of its frontal drag a car loses in another's wake (the
/// slipstream; not in the thesis, docs/physics.md): `max_reduction` right
/// behind the leader, falling linearly to 0 at `wake_length_m` behind it and
/// at `wake_half_width_m` to either side of its axis. gap_m: from the
/// leader's tail to the follower's nose along the follower's way, m (≤ 0:
/// beside or ahead, no wake); lateral_m: the leader's axis from the
/// follower's centre, m. Returns [0, max_reduction].
double slipstreamReduction(double gap_m, double lateral_m, double wake_length_m, double wake_half_width_m,
                           double max_reduction);

/// Normal force of the ground on the whole car, N: m·g·cos θ (thesis §2.1.1).
/// mass_kg: kg; grade_rad: slope angle θ, rad.
double normalForce(double mass_kg, double grade_rad);

/// Magnitude of gravity along a slope, N: m·g·sin θ (thesis §2.1.1). It
/// points downhill; the thesis's ±1 is the caller's choice of direction.
double slopeGravityForce(double mass_kg, double grade_rad);

/// Magnitude of the rolling resistance, N: μ_rr·F_normal (thesis §2.1.1,
/// §4.4). It acts against the velocity. mu_rr: dimensionless.
double rollingResistanceForce(double mu_rr, double normal_force_n);

}  // namespace traction::physics
