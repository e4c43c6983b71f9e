#include "traction/physics/braking.hpp"

#include <cmath>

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

}  // namespace traction::physics
