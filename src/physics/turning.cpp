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
    if (vx_mps == 0.0 && vy_mps == 0.0) return 0.0;
    return std::atan2(vy_mps, vx_mps);
}

double thesisSlipAngleFront(double vx_mps, double vy_mps, double yaw_rate, double b_front_m,
                            double steer_rad) {
    return (vy_mps + yaw_rate * b_front_m) / std::fabs(vx_mps) - steer_rad * sign(vx_mps);
}

double thesisSlipAngleRear(double vx_mps, double vy_mps, double yaw_rate, double b_rear_m) {
    return (vy_mps - yaw_rate * b_rear_m) / std::fabs(vx_mps);
}

namespace {

// atan(w) for |w| <= tan(π/8) by its Taylor series to w^15: error < 3e-8 rad.
double atanSmall(double w) {
    const double w2 = w * w;
    return w * (1.0 - w2 * (1.0 / 3 - w2 * (1.0 / 5 - w2 * (1.0 / 7 - w2 * (1.0 / 9 -
               w2 * (1.0 / 11 - w2 * (1.0 / 13 - w2 * (1.0 / 15))))))));
}

// atan(z) for z in [0, 1].
double atanUnit(double z) {
    constexpr double kTanPi8 = 0.41421356237309503;
    return z <= kTanPi8 ? atanSmall(z) : kPi / 4.0 + atanSmall((z - 1.0) / (z + 1.0));
}

}  // namespace

double tyreSlipAngle(double v_long_mps, double v_lat_mps) {
    // atan2(v_lat, |v_long|), computed with plain arithmetic: the tyre loop
    // calls it four times per car per tick, and libm's atan2 costs about as
    // much as the rest of the tyre model (docs/performance.md).
    const double a = std::fabs(v_lat_mps), b = std::fabs(v_long_mps);
    if (a == 0.0) return 0.0;
    const double angle = a <= b ? atanUnit(a / b) : kPi / 2.0 - atanUnit(b / a);
    return std::copysign(angle, v_lat_mps);
}

FrontAngles ackermannAngles(double steer, double L, double track, double f) {
    if (steer == 0.0 || f <= 0.0) return {steer, steer};
    // Work with the cotangent: continuous through any angle below 90°.
    const double cot = 1.0 / std::tan(steer);  // R/L, signed (left > 0)
    const double half = 0.5 * f * track / L;
    return {std::atan(1.0 / (cot - half)), std::atan(1.0 / (cot + half))};
}

}  // namespace traction::physics
