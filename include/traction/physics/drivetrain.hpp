#pragma once
// Engine, clutch and gearbox for one tick (decision 3 in docs/physics.md):
// with the clutch closed the engine turns with the driven wheels through the
// gearbox; below idle the clutch slips, holding the engine at a launch speed
// and passing its torque, so a car pulls away from standstill. Pure: no Box2D.
#include <cstddef>
#include <vector>

#include "traction/physics/torque_curve.hpp"

namespace traction::physics {

struct DrivetrainParams {
    const std::vector<TorquePoint>* torque_curve = nullptr;
    double idle_rpm = 800.0;
    double redline_rpm = 6500.0;
    double launch_rpm = 2000.0;       ///< engine speed while the clutch slips at full throttle
    double engine_inertia_kgm2 = 0.2;
    double engine_brake_nm = 40.0;    ///< closed-throttle drag at redline, N·m
    const std::vector<double>* gears = nullptr;  ///< forward ratios, falling
    double reverse_ratio = 3.2;       ///< magnitude
    double final_drive = 4.06;
    double shift_up_rpm = 6000.0;
    double shift_down_rpm = 1650.0;
    bool automatic = true;
    double shift_lockout_s = 0.3;     ///< no new shift this soon after one, s
    double wheel_radius_m = 0.38;     ///< for the road speed the automatic shifts on
    double efficiency = 1.0;          ///< driveline efficiency (0, 1]: drive torque × it, engine braking ÷ it
    /// A manual's clutch is open this long after a shift, s. An automatic
    /// shifts through its torque converter without a cut (issue 20), unless
    /// it is an automated manual (clutch_shifts).
    double shift_time_s = 0.0;
    bool clutch_shifts = false;
    /// Reverse's rev limit as a share of the redline (0, 1].
    double reverse_limit_share = 1.0;
};

/// The rev limiter: full torque up to the redline, none at this fraction
/// above it, engine braking beyond (a soft cut, not bang-bang).
inline constexpr double kLimiterBand = 0.01;

struct DrivetrainState {
    int gear = 1;                ///< −1 reverse, 0 neutral, 1..n forward
    double rpm = 800.0;          ///< engine speed, rev/min
    double lockout_s = 0.0;      ///< time until the next shift is allowed, s
    bool clutch_slipping = true;
    int shifts = 0;              ///< shifts so far (for tests and telemetry)
    /// Manual: a request made during the lockout, carried out when it ends.
    int pending_shift = 0;
    double shifting_s = 0.0;     ///< time left of the current shift (clutch open), s
    /// The limiter took torque away in the last tick: an automatic whose
    /// driven wheels spin shifts up (in a corner the unloaded inner wheel
    /// spins the engine to its limit while the road speed is far from it;
    /// issue 20).
    bool limited = false;
};

struct DrivetrainInput {
    double throttle = 0.0;          ///< 0..1
    bool reverse = false;           ///< driver wants reverse (engaged below kSelectSpeed)
    int shift_request = 0;          ///< manual: +1 up, −1 down, 0 none
    double driven_spin_rad_s = 0.0;  ///< mean spin of the driven wheels, rad/s (signed)
    double forward_speed_mps = 0.0;  ///< the car's speed along its heading, m/s
    /// Brake pedal 0..1: with the throttle closed the clutch opens (as a
    /// driver declutches and an automatic's converter slips in a stop), so
    /// the brakes alone stop the car, as when its stopping distance was measured.
    double brake = 0.0;
    double dt_s = 1.0 / 60.0;
};

struct DrivetrainOutput {
    /// Torque at the driven wheels together, N·m (signed: + drives forward).
    double wheel_torque_nm = 0.0;
    /// Engine inertia seen at the driven wheels together, kg·m² (0 while the clutch slips).
    double reflected_inertia_kgm2 = 0.0;
    /// While the clutch slips in gear: the driven wheels' spin at which it
    /// closes (the engine's speed through the gear), rad/s, and the engine
    /// inertia they then carry together; infinite when it does not slip.
    double clutch_spin_rad_s = 1.0 / 0.0;
    double coupled_inertia_kgm2 = 0.0;
    /// With the clutch closed and the engine driving: the driven wheels'
    /// mean spin at which the engine is halfway into its limiter's band,
    /// rad/s (signed as the gear turns them); the drive cannot spin them past
    /// it within a tick (the limiter cuts as the engine gets there, not a
    /// tick later: it overshot by 2.3 % at 60 Hz; issue 20). Infinite: none.
    double limit_spin_rad_s = 1.0 / 0.0;
};

/// Below this speed the selector may switch between forward and reverse, m/s.
inline constexpr double kSelectSpeed = 1.0;

/// The rev limiter's torque factor at `rpm`: 1 up to the redline, falling
/// linearly to 0 at (1 + kLimiterBand)·redline, 0 beyond.
double limiterFactor(double rpm, double redline_rpm);

/// The rev limit in `gear`: the redline, reverse's share of it in reverse.
double revLimit(const DrivetrainParams& p, int gear);

/// The drive force at the wheels in `gear` at road speed `speed` (m/s) and
/// full throttle, N·m of wheel torque (the limiter included): what the
/// automatic compares to choose a gear.
double gearPull(const DrivetrainParams& p, int gear, double speed_mps);

/// Signed overall ratio of a gear: g_k·G forward, −g_R·G reverse, 0 neutral.
inline double overallRatio(const DrivetrainParams& p, int gear) {
    if (gear == 0) return 0.0;
    if (gear < 0) return -p.reverse_ratio * p.final_drive;
    return (*p.gears)[static_cast<std::size_t>(gear - 1)] * p.final_drive;
}

/// With the clutch closed in a gear: the torque at the driven wheels
/// together as a function of their mean spin (signed as the gear turns
/// them), N·m: the curve at that engine speed × throttle × the limiter ×
/// efficiency × the ratio, or, with the throttle closed or past the
/// limiter's band, engine braking ÷ efficiency × the ratio. Made for one
/// piece of the torque curve (the straight line between the points around
/// the engine speed it is made at, which a tick does not leave by more
/// than a few rev/min): what the sub-steps (vehicle_dynamics.hpp) evaluate
/// at each of theirs.
struct CoupledTorque {
    double rpm_per_spin = 0.0;   ///< engine rev/min per rad/s of the mean spin
    double curve_nm = 0.0;       ///< the curve's piece: curve_nm + curve_slope·rpm, N·m
    double curve_slope = 0.0;    ///< N·m per rev/min
    double throttle = 0.0;       ///< [0, 1]
    double limit_rpm = 0.0;      ///< the gear's rev limit
    double efficiency = 1.0;
    double ratio = 0.0;          ///< signed overall ratio
    double brake_per_rpm = 0.0;  ///< engine braking, N·m per rev/min
    double at(double spin_rad_s) const;
};
CoupledTorque coupledTorque(const DrivetrainParams& p, int gear, double throttle, double near_spin_rad_s);
/// coupledTorque made at `spin_rad_s` and evaluated there.
double coupledWheelTorque(const DrivetrainParams& p, int gear, double throttle, double spin_rad_s);

/// Advances shifting, clutch and engine speed by one tick and returns the
/// torque for the driven wheels.
DrivetrainOutput stepDrivetrain(const DrivetrainParams& p, DrivetrainState& s,
                                const DrivetrainInput& in);

}  // namespace traction::physics
