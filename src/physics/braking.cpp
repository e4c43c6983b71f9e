#include "traction/physics/braking.hpp"

#include <algorithm>
#include <cmath>

#include "traction/physics/constants.hpp"

#include "traction/physics/constants.hpp"

namespace traction::physics {

double brakingDeceleration(double speed_mps, double distance_m) {
    return -(speed_mps * speed_mps) / (2.0 * distance_m);
}

double stoppingDistance(double speed_mps, double deceleration_mps2) {
    return speed_mps * speed_mps / (2.0 * std::fabs(deceleration_mps2));
}

double wheelBrakingForce(double decel_mps2, double wheel_load_n) {
    return decel_mps2 * wheel_load_n / kGravity;
}

double calibratedBrakeDeceleration(double v, double x, double m, double c, double mu_rr,
                                   double m_rot) {
    const double m_eff = m + m_rot;
    const double k = c / m_eff;
    // Constant part d of the deceleration that stops within x.
    const double d = k > 0.0 ? k * v * v / std::expm1(2.0 * k * x) : v * v / (2.0 * x);
    return std::max(0.0, (d * m_eff - mu_rr * m * kGravity) / m);
}

}  // namespace traction::physics
