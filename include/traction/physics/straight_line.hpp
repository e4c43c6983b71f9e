#pragma once
// Straight-line figures built from the thesis's formulas: what a car's data
// predicts before any simulation (used by `traction demo` and as the
// reference the Box2D tests compare against).
#include <vector>

#include "traction/physics/torque_curve.hpp"

namespace traction::physics {

/// Deceleration a braking car reaches on a road, m/s² (positive): its brakes'
/// deceleration, unless the traction budget μ_peak·μ_road·g is smaller
/// (thesis §2.1.7 with decision 2: the budget's radius is the peak μ).
double stoppingDeceleration(double brake_decel_mps2, double tyre_peak_mu, double mu_road);

/// Sum of drag (forward axis) and rolling resistance at a forward speed on
/// level ground, N (positive, against the motion). drag_constant_x: N·s²/m²
/// (negative, from dragConstant).
double straightLineResistance(double speed_mps, double drag_constant_x, double mu_rr,
                              double mass_kg);

struct PowertrainData {
    const std::vector<TorquePoint>* torque_curve = nullptr;
    double redline_rpm = 0.0;
    const std::vector<double>* gears = nullptr;
    double final_drive = 0.0;
    double wheel_radius_m = 0.0;
    /// The transmission's share of the engine's torque that reaches the
    /// wheels (the vehicle's transmission.efficiency), (0, 1].
    double efficiency = 1.0;
};

/// Full-throttle traction force at a road speed in the best gear whose rpm
/// stays at or below redline, N; 0 when no gear can reach that speed.
double bestGearTraction(const PowertrainData& p, double speed_mps);

/// Top speed on level ground where full-throttle traction in the best gear
/// meets drag and rolling resistance, m/s (to 0.01 m/s).
double resistanceLimitedTopSpeed(const PowertrainData& p, double drag_constant_x, double mu_rr,
                                 double mass_kg);

}  // namespace traction::physics
