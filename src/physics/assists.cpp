#include "traction/physics/assists.hpp"

#include <algorithm>
#include <cmath>

namespace traction::physics {

double referenceYawRate(double v, double steer, double wheelbase, double grip_accel) {
    const double kinematic = v * std::tan(steer) / wheelbase;
    const double limit = grip_accel / std::max(std::fabs(v), 1.0);
    return std::clamp(kinematic, -limit, limit);
}

StabilityAction stabilityControl(double v, double yaw_rate, double reference, double gain, double max_brake) {
    StabilityAction a;
    if (v < 5.0) return a;
    // A dead band: 0.05 rad/s plus a tenth of the reference, so it leaves
    // ordinary driving alone.
    const double band = 0.05 + 0.1 * std::fabs(reference);
    const double left = yaw_rate >= 0.0 ? 1.0 : -1.0;  // the way it turns
    const double over = std::fabs(yaw_rate) - std::fabs(reference);
    if (std::fabs(yaw_rate) < 0.05 && std::fabs(reference) < 0.05) return a;
    const bool oversteer = over > band || (reference * yaw_rate < 0.0 && std::fabs(yaw_rate) > band);
    const bool understeer = -over > band && reference * yaw_rate >= 0.0;
    if (!oversteer && !understeer) return a;
    const double excess = oversteer ? std::fabs(yaw_rate - reference) - band : -over - band;
    const double f = std::clamp(gain * excess, 0.0, max_brake);
    if (oversteer) {
        // The outer front wheel: the right one in a left turn.
        a.brake_n[left > 0.0 ? 1 : 0] = f;
    } else {
        // The inner rear: the left one in a left turn (turning by the reference).
        a.brake_n[reference >= 0.0 ? 2 : 3] = f;
    }
    a.throttle_scale = std::clamp(1.0 - f / std::max(max_brake, 1e-9), 0.0, 1.0);
    return a;
}

double driftAssistTorque(double strength, double inertia, double slip, double slip_rate, double steer_input,
                         double throttle, double v, double max_torque) {
    if (!(strength > 0.0) || v < 5.0 || throttle <= 0.0 || std::fabs(slip) < 0.0872665) return 0.0;
    // Steer +1 is right: a right-hand drift has the car pointing right of its
    // path, its velocity to the left of its heading: β > 0.
    const double target = std::clamp(steer_input, -1.0, 1.0) * kDriftMaxSlipRad;
    // β rises when the car yaws clockwise relative to its path, so a
    // counter-clockwise torque (+) lowers β: the spring pushes β toward β*.
    const double torque = strength * inertia * (kDriftSpring * (slip - target) + kDriftDamper * slip_rate);
    return std::clamp(torque, -max_torque, max_torque);
}

}  // namespace traction::physics
