#pragma once
// One wheel's spin and its tyre's longitudinal deflection over one sub-step,
// solved implicitly (backward Euler, the tyre force linearised through its
// secant stiffness), and a driven axle's two wheels through their
// (physics v4, issue 34). Implicit, because the wheel's own
// time constant against its tyre, I·|v|/(C_κ·r²), is a few milliseconds:
// an explicit step of a 60 Hz tick made a braked wheel's spin chatter
// between locked and rolling. A driven axle's two wheels are solved through
// their differential (differential.hpp). Pure: no Box2D.
#include <cmath>


namespace traction::physics {

/// What one sub-step does to a wheel, as an affine function of the net
/// torque T on it (drive minus brakes and rolling resistance, N·m, constant
/// over the sub-step): spin ω' = w0 + w1·T, rad/s; the tyre's longitudinal
/// deflection u' = u0 + u1·T, m; the tyre's longitudinal force
/// F = ke·u' + f0, N (+ forward).
struct WheelResponse {
    double w0 = 0.0, w1 = 0.0, u0 = 0.0, u1 = 0.0, ke = 0.0, f0 = 0.0;
    double spin(double t) const { return w0 + w1 * t; }
    double deflection(double t) const { return u0 + u1 * t; }
};

/// Backward Euler of
///   I·dω/dt = T − r·F,   du/dt = (ω·r − v) − (|v|/σ)·u,   F = ke·u' + f0
/// over `h` s: `spin` ω (rad/s), `deflection` u (m), `v_long` the patch's
/// speed along the tyre (m/s), `ke` (N/m, ≥ 0: the curve's secant stiffness
/// at the sub-step's start plus a damper's c/h) and `f0` (N: the damper's
/// −c·u/h), `h_over_relax` h/σ (1/m), `radius_m` r, `h_over_inertia` h/I.
/// Eliminating ω' from the two equations gives u' and then ω', both affine
/// in T.
inline WheelResponse wheelResponse(double spin, double deflection, double v_long, double ke, double f0,
                                   double h_over_relax, double radius_m, double h_over_inertia, double h) {
    WheelResponse w;
    w.ke = ke;
    w.f0 = f0;
    const double r = radius_m, g = h_over_inertia, ghr2 = g * h * r * r;
    const double denom = 1.0 + h_over_relax * std::fabs(v_long) + ghr2 * ke;
    w.u0 = (deflection + h * (r * spin - v_long) - ghr2 * f0) / denom;
    w.u1 = g * h * r / denom;
    w.w0 = spin - g * r * (f0 + ke * w.u0);
    w.w1 = g * (1.0 - r * ke * w.u1);
    return w;
}

/// The net torque of a wheel driven by `drive` against a Coulomb torque of
/// magnitude `friction` (brakes and rolling resistance, N·m ≥ 0), which
/// holds it at rest when it can (backward Euler of a dry friction): locked,
/// the net torque is the one that keeps ω' = 0.
double coulombNetTorque(const WheelResponse& r, double drive, double friction);

/// ABS as an ideal slip controller: of the pedal's brake torque `pedal`
/// (N·m ≥ 0) the share that keeps the wheel at or above `target_spin`
/// (rad/s, of the wheel's direction of motion, smaller in magnitude than
/// the free spin), on top of `fixed` brake torque it does not modulate (the
/// handbrake, stability control, rolling resistance). The pedal torque in
/// [0, pedal].
double absPedalTorque(const WheelResponse& r, double drive, double fixed, double pedal, double target_spin);

}  // namespace traction::physics
