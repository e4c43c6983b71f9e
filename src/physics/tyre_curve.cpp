#include "traction/physics/tyre_curve.hpp"

#include <algorithm>
#include <cmath>

namespace traction::physics {

double tyreCurve(double alpha_rad, double mu_max, double alpha_max_rad) {
    return 2.0 * mu_max * alpha_max_rad * alpha_rad /
           (alpha_max_rad * alpha_max_rad + alpha_rad * alpha_rad);
}

double corneringForce(double alpha_rad, double mu_max, double alpha_max_rad, double mu_road,
                      double load_n) {
    return -tyreCurve(alpha_rad, mu_max, alpha_max_rad) * mu_road * load_n;
}

double slipCurveShape(double s, double slide_fraction) {
    const double rising = 2.0 * s / (1.0 + s * s);
    if (std::fabs(s) <= 1.0) return rising;
    const double r = std::clamp(slide_fraction, 0.0, 1.0);
    return (s > 0.0 ? 1.0 : -1.0) * (r + (1.0 - r) * rising * rising);
}

double lateralCurve(double alpha_rad, double mu_max, double alpha_max_rad, double slide_fraction) {
    return mu_max * slipCurveShape(alpha_rad / alpha_max_rad, slide_fraction);
}

double longitudinalCurve(double slip_ratio, double mu_max, double peak_slip_ratio,
                         double slide_fraction) {
    return mu_max * slipCurveShape(slip_ratio / peak_slip_ratio, slide_fraction);
}

double combinedSlipMu(double slip_ratio, double alpha_rad, double mu_max, double peak_slip_ratio,
                      double alpha_max_rad, double slide_fraction) {
    const double a = slip_ratio / peak_slip_ratio, b = alpha_rad / alpha_max_rad;
    return mu_max * slipCurveShape(std::sqrt(a * a + b * b), slide_fraction);
}

}  // namespace traction::physics
