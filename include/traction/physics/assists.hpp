#pragma once
// Driver assists beyond ABS and traction control (issue 20): stability
// control, the thesis's cars have none, and an arcade drift assist. Pure
// functions of the car's state; the World applies what they ask.
#include "traction/vec2.hpp"

namespace traction::physics {

/// The yaw rate a car following its front wheels would have, rad/s
/// (+ counter-clockwise): v·tan δ / L (the kinematic, neutral car), never
/// more than the grip allows, μ·g/v.
double referenceYawRate(double forward_speed_mps, double steer_rad, double wheelbase_m, double grip_accel_mps2);

/// What stability control asks for this tick.
struct StabilityAction {
    /// Extra brake force at each wheel (front left, front right, rear left,
    /// rear right), N ≥ 0.
    double brake_n[4] = {0.0, 0.0, 0.0, 0.0};
    double throttle_scale = 1.0;  ///< the engine's torque times this, [0, 1]
};

/// Stability control: against a yaw rate past the reference by more than a
/// dead band (oversteer) it brakes the outer front wheel, short of it
/// (understeer) the inner rear, with a force proportional to the error
/// (`gain_n_per_rad_s`, N per rad/s, at most `max_brake_n`), and holds the
/// throttle back meanwhile. Nothing below 5 m/s or in reverse.
StabilityAction stabilityControl(double forward_speed_mps, double yaw_rate, double reference_yaw_rate,
                                 double gain_n_per_rad_s, double max_brake_n);

/// Arcade drift assist: a yaw torque on the chassis, N·m, that holds the
/// body slip β (rad, atan2 of the car's own velocity) near the drift the
/// driver's steer asks for, β* = steer_input·max_slip (steer +1 right), with
/// a spring on β − β* and a damper on β̇, both scaled by `strength` [0, 1]
/// and the yaw inertia; only while the car slides (|β| past 5°), moves
/// forward above 5 m/s and the throttle is open; at most `max_torque_nm`.
/// `slip_rate` is β̇ = (turn rate of the velocity) − (yaw rate), rad/s.
double driftAssistTorque(double strength, double yaw_inertia_kgm2, double slip_rad, double slip_rate_rad_s,
                         double steer_input, double throttle, double forward_speed_mps, double max_torque_nm);

/// The drift assist's widest drift, rad (35°), and its spring and damper,
/// 1/s² and 1/s (a well-damped 6 rad/s response at full strength).
inline constexpr double kDriftMaxSlipRad = 0.6108652381980153;
inline constexpr double kDriftSpring = 36.0;
inline constexpr double kDriftDamper = 8.4;

}  // namespace traction::physics
