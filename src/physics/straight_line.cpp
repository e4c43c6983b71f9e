#include "traction/physics/straight_line.hpp"

#include <algorithm>
#include <cmath>

#include "traction/physics/constants.hpp"
#include "traction/physics/gearbox.hpp"

namespace traction::physics {

double stoppingDeceleration(double brake_decel_mps2, double tyre_peak_mu, double mu_road) {
    return std::min(brake_decel_mps2, tyre_peak_mu * mu_road * kGravity);
}

double straightLineResistance(double speed_mps, double drag_constant_x, double mu_rr,
                              double mass_kg) {
    return -drag_constant_x * speed_mps * speed_mps + mu_rr * mass_kg * kGravity;
}

double bestGearTraction(const PowertrainData& p, double speed_mps) {
    double best = 0.0;
    const double wheel_rad_s = speed_mps / p.wheel_radius_m;
    for (double g : *p.gears) {
        const double rpm = rpmFromWheelSpeed(wheel_rad_s, g, p.final_drive);
        if (rpm > p.redline_rpm) continue;
        const double f =
            tractionForce(wheelTorque(torqueAt(*p.torque_curve, rpm), g, p.final_drive),
                          p.wheel_radius_m) * p.efficiency;
        best = std::max(best, f);
    }
    return best;
}

double resistanceLimitedTopSpeed(const PowertrainData& p, double drag_constant_x, double mu_rr,
                                 double mass_kg) {
    double v = 0.0;
    // 0.01 m/s steps up to 200 m/s: cheap, and exact enough for a table.
    for (int i = 1; i <= 20000; ++i) {
        const double s = 0.01 * i;
        if (bestGearTraction(p, s) < straightLineResistance(s, drag_constant_x, mu_rr, mass_kg))
            break;
        v = s;
    }
    return v;
}

}  // namespace traction::physics
