#include "traction/physics/turning.hpp"

#include <cmath>
#include <limits>

#include "traction/physics/constants.hpp"

namespace traction::physics {

double turnRadius(double wheelbase_m, double steer_rad) {
    const double s = std::sin(steer_rad);
    if (s == 0.0) return std::numeric_limits<double>::infinity();
    return wheelbase_m / std::fabs(s);
}

double lowSpeedYawRate(double speed_mps, double wheelbase_m, double steer_rad) {
    return speed_mps * std::sin(steer_rad) / wheelbase_m;
}

double bodySideSlip(double vx_mps, double vy_mps) {
    if (vx_mps == 0.0) return vy_mps == 0.0 ? 0.0 : std::copysign(kPi / 2.0, vy_mps);
    return std::atan(vy_mps / vx_mps);
}

static double sign(double v) { return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0); }

double thesisSlipAngleFront(double vx_mps, double vy_mps, double yaw_rate, double b_front_m,
                            double steer_rad) {
    return (vy_mps + yaw_rate * b_front_m) / std::fabs(vx_mps) - steer_rad * sign(vx_mps);
}

double thesisSlipAngleRear(double vx_mps, double vy_mps, double yaw_rate, double b_rear_m) {
    return (vy_mps - yaw_rate * b_rear_m) / std::fabs(vx_mps);
}

double tyreSlipAngle(double v_long_mps, double v_lat_mps) {
    if (v_long_mps == 0.0 && v_lat_mps == 0.0) return 0.0;
    return std::atan2(v_lat_mps, std::fabs(v_long_mps));
}

}  // namespace traction::physics
