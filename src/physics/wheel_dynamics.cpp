#include "traction/physics/wheel_dynamics.hpp"

#include <algorithm>
#include <cmath>

namespace traction::physics {

WheelResponse wheelResponse(double spin, double u, double v, double k, double c, double relax, double r,
                            double inertia, double h) {
    // With F = ke·u' + f0 (ke = k + c/h, f0 = −c·u/h: the damper on the
    // deflection's rate) the two equations
    //   I·(ω' − ω) = h·(T − r·F),   u'·(1 + h·|v|/σ) = u + h·(r·ω' − v)
    // are linear in (ω', u'); eliminating ω' gives u' and then ω', both
    // affine in T.
    WheelResponse w;
    w.ke = k + c / h;
    w.f0 = -c * u / h;
    const double g = h / inertia;  // spin change per N·m of torque, rad/s
    const double denom = 1.0 + h * std::fabs(v) / relax + g * h * r * r * w.ke;
    w.u0 = (u + h * (r * spin - v) - g * h * r * r * w.f0) / denom;
    w.u1 = g * h * r / denom;
    w.w0 = spin - g * r * (w.f0 + w.ke * w.u0);
    w.w1 = g * (1.0 - r * w.ke * w.u1);
    return w;
}

double coulombNetTorque(const WheelResponse& r, double drive, double friction) {
    const double free_spin = r.spin(drive);
    if (std::fabs(free_spin) <= r.w1 * friction) return -r.w0 / r.w1;  // held: ω' = 0
    return drive - (free_spin > 0.0 ? friction : -friction);
}

double absPedalTorque(const WheelResponse& r, double drive, double fixed, double pedal, double target) {
    // In the wheel's direction of motion d the spin after all the brakes
    // is d·(free − w1·(fixed + b)); b keeps it at the target's magnitude.
    const double d = target >= 0.0 ? 1.0 : -1.0;
    const double free_spin = d * r.spin(drive) - r.w1 * fixed;
    return std::clamp((free_spin - d * target) / r.w1, 0.0, pedal);
}

}  // namespace traction::physics
