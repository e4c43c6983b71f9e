#pragma once
// A tyre's force from its slip, for the sub-stepped wheel dynamics
// (physics v4, issue 34; docs/physics.md, "Wheel and tyre dynamics").
//
// The tyre carries a deflection of its contact patch, u = (u_x, u_y), m,
// that follows the slip with a relaxation length (a brush's bristles):
//   du_x/dt = (ω·r − v_x) − |v_x|·u_x/σ_x,   du_y/dt = −v_y − |v_x|·u_y/σ_y,
// so that in a steady state u_x = σ_x·κ and u_y = −σ_y·tan α (κ the slip
// ratio, α the slip angle). The force comes from the transient slips
// κ' = u_x/σ_x and tan α' = −u_y/σ_y through the tyre's curve; at rest the
// deflection is a spring, which is what holds a parked car (static grip up
// to the curve's peak, no creep). Pure: no Box2D.
#include <cmath>

namespace traction::physics {

/// The thesis's curve in normalised combined slip (the sliding regime of
/// the issue-10 model, used now at every slip): with q = (κ'/κ_max,
/// tan α'/tan α_max) and s = |q|, the force is μ_max·μ_road·F_z·shape(s)
/// along q, shape the issue-10 slipCurveShape (Ming's 2s/(1+s²) up to the
/// peak, falling toward slide_fraction past it). This returns shape(s)/s,
/// the force per unit normalised slip (finite at s = 0, where it is 2:
/// Ming's curve's slope), from s² (no square root up to the peak);
/// slide_fraction in [0, 1].
inline double thesisCurveGain(double s_squared, double slide_fraction) {
    const double s2 = s_squared;
    if (s2 <= 1.0) return 2.0 / (1.0 + s2);
    const double s = std::sqrt(s2);
    const double rising = 2.0 * s / (1.0 + s2);
    const double r = slide_fraction < 0.0 ? 0.0 : (slide_fraction > 1.0 ? 1.0 : slide_fraction);
    return (r + (1.0 - r) * rising * rising) / s;
}

}  // namespace traction::physics
