#include "traction/physics/tyre_curve.hpp"

namespace traction::physics {

double tyreCurve(double alpha_rad, double mu_max, double alpha_max_rad) {
    return 2.0 * mu_max * alpha_max_rad * alpha_rad /
           (alpha_max_rad * alpha_max_rad + alpha_rad * alpha_rad);
}

double corneringForce(double alpha_rad, double mu_max, double alpha_max_rad, double mu_road,
                      double load_n) {
    return -tyreCurve(alpha_rad, mu_max, alpha_max_rad) * mu_road * load_n;
}

}  // namespace traction::physics
