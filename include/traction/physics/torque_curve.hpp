#pragma once
// The engine's full-throttle torque curve as straight lines between points
// (thesis §2.1.2.1, §4.5; Palmer 2005).
#include <vector>

namespace traction::physics {

struct TorquePoint {
    double rpm = 0.0;         ///< engine speed, rev/min
    double torque_nm = 0.0;   ///< full-throttle torque, N·m
    bool operator==(const TorquePoint& o) const { return rpm == o.rpm && torque_nm == o.torque_nm; }
};

/// Full-throttle torque at rpm, N·m: linear between neighbouring points, held
/// flat at the first/last point outside them (an engine below its first point
/// is held there by the clutch/idle model, above its last by the limiter).
/// points: rpm strictly increasing, at least one point. Empty → 0.
double torqueAt(const std::vector<TorquePoint>& points, double rpm);

/// Delivered torque, N·m: curve(rpm)·throttle, throttle clamped to [0, 1]
/// (thesis §2.1.2.1).
double engineTorque(const std::vector<TorquePoint>& points, double rpm, double throttle);

}  // namespace traction::physics
