#include "traction/physics/aligning_moment.hpp"

namespace traction::physics {

double pneumaticTrail(double theta, double trail_at_zero_m) {
    if (!(theta > 0.0)) return trail_at_zero_m;  // (NaN too: a diagnostic reads the small-slip trail)
    if (theta >= 1.0) return 0.0;
    const double u = 1.0 - theta;
    return trail_at_zero_m * u * u * u / (1.0 - theta + theta * theta / 3.0);
}

double aligningMoment(double lateral_force_n, double theta, double trail_at_zero_m) {
    return -pneumaticTrail(theta, trail_at_zero_m) * lateral_force_n;
}

}  // namespace traction::physics
