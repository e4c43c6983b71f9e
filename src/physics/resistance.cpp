#include "traction/physics/resistance.hpp"

#include <cmath>

#include "traction/physics/constants.hpp"

namespace traction::physics {

double dragConstant(double area_m2, double cd, double rho) { return -0.5 * rho * area_m2 * cd; }

Vec2 dragForce(Vec2 v_local, Vec2 drag_constant) {
    const double speed = v_local.length();
    return {drag_constant.x * v_local.x * speed, drag_constant.y * v_local.y * speed};
}

double slipstreamReduction(double gap_m, double lateral_m, double wake_length_m, double wake_half_width_m,
                           double max_reduction) {
    if (!(gap_m > 0.0) || !(gap_m < wake_length_m) || !(wake_half_width_m > 0.0)) return 0.0;
    const double along = 1.0 - gap_m / wake_length_m;
    const double across = 1.0 - std::fabs(lateral_m) / wake_half_width_m;
    if (!(across > 0.0)) return 0.0;
    return max_reduction * along * across;
}

double normalForce(double mass_kg, double grade_rad) {
    return mass_kg * kGravity * std::cos(grade_rad);
}

double slopeGravityForce(double mass_kg, double grade_rad) {
    return mass_kg * kGravity * std::sin(grade_rad);
}

double rollingResistanceForce(double mu_rr, double normal_force_n) { return mu_rr * normal_force_n; }

}  // namespace traction::physics
