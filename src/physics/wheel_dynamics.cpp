#include "traction/physics/wheel_dynamics.hpp"

#include <algorithm>
#include <cmath>

namespace traction::physics {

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
