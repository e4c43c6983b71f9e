#include "traction/physics/rpm_model.hpp"

#include <algorithm>

namespace traction::physics {

double rpmIncrementCoefficient(double rpm, double rpm_max) {
    const double ratio = 2.0 * rpm / rpm_max;
    return ratio <= 1.0 ? 10.0 - 9.0 * ratio : 1.9 - 0.9 * ratio;
}

double thesisRpmStep(double rpm, double throttle, double dt_s, double rpm_min, double rpm_max,
                     double increment_per_s, double decay_per_s) {
    const double next = throttle > 0.0
                            ? rpm + increment_per_s * rpmIncrementCoefficient(rpm, rpm_max) * dt_s
                            : rpm - decay_per_s * dt_s;
    return std::clamp(next, rpm_min, rpm_max);
}

}  // namespace traction::physics
