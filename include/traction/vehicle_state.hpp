#pragma once
// What a game reads of a vehicle after a tick. Plain data, SI units.
#include <array>
#include <cstdint>

#include "traction/vec2.hpp"

namespace traction {

struct SurfaceDef;

enum TyreIndex : int { kFrontLeft = 0, kFrontRight = 1, kRearLeft = 2, kRearRight = 3 };

struct TyreState {
    const SurfaceDef* surface = nullptr;  ///< under the tyre this tick (owned by the ground)
    int region = -1;                      ///< the ground's region index there
    Vec2 position;                        ///< tyre centre, world, m
    double angle_rad = 0.0;               ///< tyre heading, world, rad
    double steer_rad = 0.0;               ///< relative to the chassis, rad (+ left)
    double load_n = 0.0;                  ///< normal load, N
    double slip_angle_rad = 0.0;          ///< rad (+ when the patch slides left)
    double slip_ratio = 0.0;              ///< (ω·r − v)/max(|v|, 1): + spinning, − locking
    double spin_rad_s = 0.0;              ///< wheel spin ω, rad/s
    Vec2 force_n;                         ///< applied force, tyre frame (x along, y left), N
    double budget_n = 0.0;                ///< friction-circle radius, N
    bool saturated = false;               ///< past its traction budget this tick
    bool sliding = false;                 ///< wheel spinning or locked
    /// How fast the contact patch slides over the ground, m/s: |(v_long −
    /// ω·r, v_lat)| this tick. What a game scales tyre squeal, smoke and
    /// skid marks with (issue 20).
    double slip_speed_mps = 0.0;
    /// The contact patch's deflection (tyre frame, m): the tyre's state
    /// between ticks, which its force comes from through the relaxation
    /// length (physics v4, issue 34; docs/physics.md).
    Vec2 deflection_m;
    /// Torque on the wheel this tick (its mean over the sub-steps), N·m:
    /// the drive through its half-shaft (+ forward) and the brakes applied
    /// (≥ 0: the pedal's share ABS lets through, the handbrake, stability
    /// control).
    double drive_torque_nm = 0.0;
    double brake_torque_nm = 0.0;
    /// Self-aligning moment about the tyre's vertical axis, N·m (+ counter-
    /// clockwise from above): its lateral force at the brush model's
    /// pneumatic trail (physics/aligning_moment.hpp). A diagnostic (the
    /// steering is kinematic); what force feedback would play. Not in the
    /// state bytes (a World restored from them reads 0 until its next tick).
    double aligning_moment_nm = 0.0;
};

struct VehicleState {
    Vec2 position;            ///< centre of mass, world, m
    double heading_rad = 0.0; ///< 0 faces +x, counter-clockwise
    Vec2 velocity;            ///< of the centre of mass, world, m/s
    Vec2 local_velocity;      ///< vehicle frame (x forward, y left), m/s
    double yaw_rate = 0.0;    ///< rad/s, + counter-clockwise
    double speed_mps = 0.0;   ///< |velocity|
    /// Filtered acceleration the tyres give, vehicle frame, m/s²: the ground
    /// forces over the mass, without drag or slope gravity (they make no
    /// pitch or roll moment), what the weight transfer works from.
    Vec2 local_accel;
    double engine_rpm = 0.0;
    int gear = 1;             ///< −1 reverse, 0 neutral, 1..n
    int shifts = 0;           ///< gear changes so far
    bool clutch_slipping = false;
    double steer_rad = 0.0;   ///< front wheels' steering angle, rad (+ left)
    /// The steering wheel's angle, rad (+ left): steer_rad times the
    /// vehicle's steering ratio (steering.ratio).
    double steering_wheel_rad = 0.0;
    std::array<TyreState, 4> tyres{};  ///< indexed by TyreIndex
    /// Off a ramp (docs/physics.md, "Jumps"): flying, its body this high
    /// above the ground, m, rising at vertical_speed_mps (falling: < 0). No
    /// tyre touches the ground meanwhile (no surface, no tyre forces).
    bool airborne = false;
    double height_m = 0.0;
    double vertical_speed_mps = 0.0;
};

}  // namespace traction
