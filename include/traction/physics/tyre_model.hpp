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
/// the issue-10 model, used now at every slip): with a normalised slip
/// q = (κ/κ_max, tan α/tan α_max) and s = |q| the force is
/// μ_max·μ_road·F_z·shape(s) along q, shape the issue-10 slipCurveShape:
/// Ming's 2s/(1+s²) up to the peak (s = 1), falling toward slide_fraction
/// past it, r + (1−r)·(2s/(1+s²))².
///
/// The deflection carries the rising side: it never goes past the peak
/// (|q| ≤ 1: a brush's bristles slide once they carry the friction limit),
/// and its force per unit normalised deflection is 2/(1+s²) times the
/// budget (finite at s = 0: Ming's slope). From s² (no square root):
inline double thesisRisingGain(double s_squared) { return 2.0 / (1.0 + s_squared); }

/// Past the peak the tyre slides: its force is the peak's times this
/// factor of the *steady* normalised slip p (from the patch's velocities:
/// the slip the deflection would relax to), shape(|p|) for |p| > 1 and 1
/// below; from p², slide_fraction in [0, 1].
inline double thesisSlidingFactor(double p_squared, double slide_fraction) {
    if (p_squared <= 1.0) return 1.0;
    const double p = std::sqrt(p_squared);
    const double rising = 2.0 * p / (1.0 + p_squared);
    const double r = slide_fraction < 0.0 ? 0.0 : (slide_fraction > 1.0 ? 1.0 : slide_fraction);
    return r + (1.0 - r) * rising * rising;
}

}  // namespace traction::physics
