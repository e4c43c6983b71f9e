#pragma once
// One tyre's force for one tick: the thesis's longitudinal and lateral
// forces, limited by its traction budget, with the decisions of
// docs/physics.md that make it well-behaved at low speed (1: no division by
// the forward speed, no overshoot) and that let a wheel lock or spin (3).
// Pure: no Box2D. The Box2D layer gathers TyreInput, calls solveTyre and
// applies TyreOutput::force at the tyre.
#include <algorithm>
#include <cmath>

#include "traction/vec2.hpp"

namespace traction::physics {

struct TyreInput {
    // Kinematics, in the tyre's frame (x along its heading, y to its left).
    double v_long_mps = 0.0;  ///< contact-patch velocity along the tyre, m/s
    double v_lat_mps = 0.0;   ///< contact-patch velocity across the tyre, m/s
    double load_n = 0.0;      ///< normal load, N (weight transfer included)
    double mass_share_kg = 0.0;  ///< the car's mass this tyre carries, kg
    /// The force that would stop the patch this tick, slope gravity included,
    /// tyre frame, N: about −m·(v/dt + g) (the caller corrects it for the
    /// car's yaw response, see VehicleRuntime). No force ever exceeds it in
    /// the direction that resists the patch's motion.
    Vec2 stick_n;
    /// Brakes and rolling resistance as one longitudinal force, N, already
    /// shared out among the wheels by shareResistance (it never pushes a
    /// car, only holds or slows it).
    double resistive_n = 0.0;
    // Ground.
    double mu_road = 0.85;            ///< μ_road of the surface under the tyre
    double rolling_resistance = 0.015;  ///< μ_rr of the surface
    double sink_drag_per_mps = 0.0;   ///< soft-ground drag, N per N of load per m/s
    /// μ_sliding / μ_road of the ground: where the slip curves fall to past
    /// their peak (1: no fall, the thesis's flat budget).
    double slide_fraction = 1.0;
    /// Rolling resistance and sinking drag of this tyre, N (≥ 0): the part of
    /// resistive_n that is not tyre friction. It acts outside the friction
    /// circle and on a sliding wheel too.
    double rolling_n = 0.0;
    // Tyre.
    double peak_mu = 1.2;             ///< μ_max of the slip curve
    double peak_slip_rad = 0.0872665;  ///< α_max, rad
    double peak_slip_ratio = 0.1;     ///< κ_max of the longitudinal curve
    double radius_m = 0.38;           ///< m
    /// Spin inertia seen at this wheel, kg·m²: tyre, plus the engine's
    /// reflected through the gearbox when the clutch is closed.
    double spin_inertia_kgm2 = 1.8;
    /// A driven wheel behind a slipping clutch: the spin at which the clutch
    /// closes (the engine's speed through the gear), rad/s, and the inertia
    /// the wheel has beyond it (its own plus its share of the engine's). A
    /// spin-up within a tick changes inertia there, so the launch does not
    /// depend on the tick length. Infinite: no slipping clutch.
    double clutch_spin_rad_s = 1.0 / 0.0;
    double coupled_inertia_kgm2 = 1.8;
    /// A driven wheel's spin past which its drive spins it no further this
    /// tick, rad/s (its magnitude, in the drive's direction): where the
    /// engine, through the gear and the differential, reaches the end of its
    /// limiter (issue 20). Infinite: no limit.
    double drive_spin_limit_rad_s = 1.0 / 0.0;
    // Torques, as forces at the contact patch.
    double drive_force_n = 0.0;       ///< drive torque / r, N (signed, + forward)
    double brake_capacity_n = 0.0;    ///< brake + handbrake torque / r, N (≥ 0), for a sliding wheel
    // Assists.
    bool abs = false;                 ///< keep braking inside the budget
    bool traction_control = false;    ///< keep driving inside the budget
    // State.
    double spin_rad_s = 0.0;          ///< wheel spin ω at the start of the tick, rad/s
    bool sliding = false;             ///< the wheel was spinning or locked
    /// Slip built up over saturated ticks while still rolling, m/s (from the
    /// last TyreOutput): so a wheel locks or spins after the same time at
    /// any tick rate.
    double rolling_slip_mps = 0.0;
    double dt_s = 1.0 / 60.0;         ///< tick length, s
};

struct TyreOutput {
    Vec2 force_n;             ///< force on the car in the tyre frame, N
    double budget_n = 0.0;    ///< radius of the friction circle, N
    double slip_angle_rad = 0.0;
    /// (ω·r − v_long) / max(|v_long|, 1 m/s): > 0 spinning, < 0 locking.
    double slip_ratio = 0.0;
    bool saturated = false;   ///< past the traction budget this tick
    bool sliding = false;     ///< spinning or locked: the next tick slides
    double spin_rad_s = 0.0;  ///< wheel spin ω at the end of the tick, rad/s
    /// Drive force the traction control let through, N (= drive_force_n without it).
    double drive_used_n = 0.0;
    double rolling_slip_mps = 0.0;  ///< feed back as TyreInput::rolling_slip_mps
};

/// Below this contact-patch speed a tyre holds like static friction rather
/// than following the slip curve (decision 1), m/s.
inline constexpr double kStaticGripSpeed = 1.0;
/// A wheel whose patch slips less than this is rolling again, m/s.
inline constexpr double kRegripSlip = 0.25;
/// The patch slip past which a wheel slides, and under which a sliding one
/// rolls again, m/s: kRegripSlip, or the longitudinal curve's peak slip
/// κ_max·|v| when that is more (issue 20: at speed a wheel spinning at a
/// slip ratio under the peak is on the curve's rising side, and held in the
/// sliding regime it found a balance there on grass, never gripping again).
inline double slideSlip(const TyreInput& in) {
    return std::max(kRegripSlip, in.peak_slip_ratio * std::fabs(in.v_long_mps));
}

TyreOutput solveTyre(const TyreInput& in);

/// Whether a wheel that was sliding still slides this tick (its patch slips
/// by kRegripSlip or more). The caller decides the wheel's share of the
/// brakes with this, and solveTyre uses the same test, so a wheel that grips
/// again keeps its brakes on that tick.
inline bool slidesThisTick(const TyreInput& in) {
    return in.sliding && std::fabs(in.spin_rad_s * in.radius_m - in.v_long_mps) >= slideSlip(in);
}

/// Wheel spin after `force_n` (a torque as a force at the patch, N) for dt:
/// with inertia `inertia` up to `lock_spin` (where a slipping clutch closes)
/// and `coupled_inertia` for the rest of the impulse beyond it.
double integrateSpin(double spin_rad_s, double force_n, double radius_m, double dt_s,
                     double inertia, double lock_spin, double coupled_inertia);

/// The drive force traction control lets a rolling tyre have, N: what the
/// friction circle leaves after the lateral demand, with a 5 % margin. The
/// caller applies it before sharing out the brakes (so a car held on the
/// brakes with the throttle open does not creep).
double tractionControlDrive(const TyreInput& in);
/// The brake force ABS lets a tyre have, N (≥ 0): what keeps its demand,
/// its drive included, within 0.95 of what the friction circle leaves after
/// the lateral demand; 0 for a wheel that slides this tick (ABS lets it go).
/// The caller uses it for select-low on an axle.
double absBrakeLimit(const TyreInput& in);

/// Resistive capacity of one rolling tyre, N: brakes plus rolling resistance
/// μ_rr·load plus soft-ground sinking drag.
inline double resistiveCapacity(double brake_capacity_n, double rolling_resistance,
                                double sink_drag_per_mps, double load_n, double v_long_mps) {
    const double load = std::max(load_n, 0.0);
    return brake_capacity_n + rolling_resistance * load + sink_drag_per_mps * load * std::fabs(v_long_mps);
}

/// Shares the car's brakes and rolling resistance among its wheels (decision
/// 1: no creep). hold_n[i] is the longitudinal force wheel i would need to
/// stop its patch this tick against slope gravity and its own drive; each
/// wheel first holds its own up to capacity_n[i], then wheels with capacity
/// to spare take what the others could not (a handbrake holds a parked car
/// on a slope with the rear wheels alone). out_n[i] gets each wheel's force.
void shareResistance(const double* hold_n, const double* capacity_n, double* out_n, int count);

}  // namespace traction::physics
