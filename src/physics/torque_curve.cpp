#include "traction/physics/torque_curve.hpp"

#include <algorithm>

namespace traction::physics {

double torqueAt(const std::vector<TorquePoint>& points, double rpm) {
    if (points.empty()) return 0.0;
    if (rpm <= points.front().rpm) return points.front().torque_nm;
    if (rpm >= points.back().rpm) return points.back().torque_nm;
    // First point strictly above rpm; its predecessor is at or below it.
    const auto hi = std::upper_bound(points.begin(), points.end(), rpm,
                                     [](double r, const TorquePoint& p) { return r < p.rpm; });
    const auto lo = hi - 1;
    const double t = (rpm - lo->rpm) / (hi->rpm - lo->rpm);
    return lo->torque_nm + t * (hi->torque_nm - lo->torque_nm);
}

double engineTorque(const std::vector<TorquePoint>& points, double rpm, double throttle) {
    return torqueAt(points, rpm) * std::clamp(throttle, 0.0, 1.0);
}

}  // namespace traction::physics
