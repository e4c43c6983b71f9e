#pragma once
// A car's planar motion, its wheels' spins and its tyres' deflections over
// one World tick, in sub-steps of at most 1/kSubstepHz s (physics v4, issue
// 34; docs/physics.md, "Wheel and tyre dynamics"). The chassis is one rigid
// body (the car's mass and yaw inertia); the wheels spin against their tyres
// implicitly (wheel_dynamics.hpp), the tyres' deflections relax implicitly,
// the chassis moves explicitly with the sub-step's forces. The Box2D layer
// hands the result's velocities to Box2D, which moves the bodies and
// resolves contacts. What a tick computes once (loads, surfaces, the engine's
// gear and clutch, the steering angle) is in CarSetup; what carries from tick
// to tick is the wheels' WheelMotion and the Box2D bodies' velocities.
// Pure: no Box2D.
#include <array>
#include <vector>

#include "traction/physics/drivetrain.hpp"
#include "traction/physics/differential.hpp"
#include "traction/vec2.hpp"

namespace traction::physics {

struct MagicFormulaTables;  // magic_formula.hpp

/// The sub-steps' rate: a tick of dt s takes ceil(dt·kSubstepHz) of them
/// (30 Hz: 4, 60 Hz: 2, 120 Hz and faster: 1). The stiff parts (a wheel
/// against its tyre, the deflections' relaxation) are implicit, so the
/// sub-steps are for the chassis's motion at the limit: at 120 Hz a sine
/// with dwell's yaw ratios stay within 8 points of 480 Hz sub-steps', at
/// half the cost of 240 Hz (docs/physics.md, "Wheel and tyre dynamics").
inline constexpr double kSubstepHz = 120.0;
/// Sub-steps of a tick of `dt_s` seconds.
int substepsFor(double dt_s);

/// One wheel for one tick: where it is, what it stands on, what brakes it.
struct WheelSetup {
    Vec2 offset_m;                 ///< from the centre of mass, vehicle frame, m
    double cos_steer = 1.0, sin_steer = 0.0;  ///< road-wheel angle to the chassis
    double load_n = 0.0;           ///< normal load, N
    double mass_share_kg = 0.0;    ///< the car's mass it carries, kg (for its damping and slope)
    Vec2 slope_accel;              ///< gravity along the slope under it, vehicle frame at the tick's start, m/s²
    // Tyre and ground.
    double mu_road = 0.85;         ///< the ground's μ_road (grip scales in)
    double slide_fraction = 1.0;   ///< μ_sliding/μ_road of the ground
    double peak_mu = 1.2;          ///< μ_max at this load (the Magic Formula's: lateral, D_y/(μ_road·F_z))
    double peak_mu_long = 1.2;     ///< the Magic Formula's longitudinal peak μ at this load (the thesis's curve: unused)
    double peak_slip_ratio = 0.1;  ///< κ_max (the Magic Formula's: at this load)
    double tan_peak_slip = 0.0875; ///< tan α_max (the Magic Formula's: at this load)
    double relax_long_m = 0.15;    ///< σ_x, m
    double relax_lat_m = 0.4;      ///< σ_y, m
    double radius_m = 0.38;
    double inertia_kgm2 = 1.8;     ///< the wheel's own spin inertia (the engine's is the axle's)
    double sink_drag_n_per_mps = 0.0;  ///< soft ground's sinking drag, N per m/s of the patch
    // Torques, N·m ≥ 0.
    double pedal_brake_nm = 0.0;   ///< the brake pedal's: ABS modulates it
    double fixed_brake_nm = 0.0;   ///< handbrake and stability control: never modulated
    double rolling_nm = 0.0;       ///< rolling resistance μ_rr·F_z·r: against the wheel's spin
    bool abs = false;
    bool driven = false;
};

/// What the engine gives the driven wheels this tick (from stepDrivetrain).
struct EngineLink {
    enum class Mode { Free, Slipping, Coupled };
    Mode mode = Mode::Free;
    /// Slipping: the torque at the driven wheels together, N·m, until their
    /// mean spin reaches close_spin_rad_s (signed as the gear turns them),
    /// where the clutch closes and the link is Coupled for the rest of the tick.
    double slip_torque_nm = 0.0;
    double close_spin_rad_s = 0.0;
    /// Coupled: the engine's inertia at the driven wheels' mean spin, kg·m²,
    /// and its torque from that spin (coupledWheelTorque).
    double inertia_kgm2 = 0.0;
    /// The most torque the closed clutch carries, N·m at the driven wheels
    /// together (≥ 0; infinite: no limit): past it the clutch slips, so the
    /// engine's inertia cannot drive the wheels harder than this when the
    /// car stops short (a wall).
    double clutch_capacity_nm = 1.0 / 0.0;
    const DrivetrainParams* params = nullptr;
    int gear = 1;
    double throttle = 0.0;
    /// The engine's driving torque times this (stability control's cut, a
    /// stage hook's change), ≥ 0; engine braking is never scaled.
    double drive_scale = 1.0;
    bool traction_control = false;
};

struct CarSetup {
    double mass_kg = 0.0;
    double yaw_inertia_kgm2 = 0.0;
    Vec2 drag_constant;            ///< −½ρAC per axis of the vehicle frame, N·s²/m² (≤ 0)
    std::array<WheelSetup, 4> wheels{};  ///< front left, front right, rear left, rear right
    DifferentialParams differential;
    double front_share = 0.5;      ///< all-wheel drive: the front axle's share of the drive
    /// Forces on the chassis from outside the model for the tick (a game's
    /// push, an arcade assist's yaw torque): at the centre of mass, vehicle
    /// frame at the tick's start, N, and about it, N·m.
    Vec2 external_force_n;
    double external_torque_nm = 0.0;
    EngineLink engine;
    /// ABS select-low on the rear axle (its wheels on split μ): both get
    /// the pedal torque the one with less grip takes.
    bool rear_select_low = false;
    double dt_s = 1.0 / 60.0;
    /// The tyres' curve: null, the thesis's (Ming's curve in normalised
    /// combined slip, its friction circle); else the Magic Formula's
    /// normalised curves (magic_formula.hpp: each direction its own, the
    /// friction ellipse of D_x = peak_mu_long·μ_road·F_z and D_y =
    /// peak_mu·μ_road·F_z). Not owned.
    const MagicFormulaTables* magic_formula = nullptr;
};

/// What carries from tick to tick for each wheel.
struct WheelMotion {
    double spin_rad_s = 0.0;       ///< ω, rad/s (+ rolling forward)
    Vec2 deflection_m;             ///< the contact patch's deflection u, tyre frame, m
};

/// The chassis's motion in the vehicle frame at the tick's start: velocity
/// of the centre of mass, m/s, and yaw rate, rad/s.
struct ChassisMotion {
    Vec2 velocity;
    double yaw_rate = 0.0;
};

struct WheelTick {
    Vec2 force_n;            ///< the tyre's force, tyre frame, the tick's mean, N
    double drive_nm = 0.0;   ///< half-shaft torque, the tick's mean, N·m
    double brake_nm = 0.0;   ///< brake torque applied (ABS's share of the pedal, fixed brakes), mean, N·m
    double slip_angle_rad = 0.0;  ///< kinematic, of the last sub-step: atan2(v_lat, |v_long|)
    double slip_ratio = 0.0;      ///< (ω·r − v)/max(|v|, 1), last sub-step
    double slip_speed_mps = 0.0;  ///< |(v_long − ω·r, v_lat)|, last sub-step
    double normalised_slip = 0.0; ///< |q| of the deflection, last sub-step (1: at the curve's peak)
    /// Spinning or locking: the steady slip ratio (ω·r − v)/max(|v|, 1 m/s)
    /// past κ_max.
    bool long_past_peak = false;
};

struct TickResult {
    ChassisMotion end;        ///< at the tick's end, in the vehicle frame at its start
    double heading_change_rad = 0.0;
    /// The mean velocity and yaw rate over the tick (Σh·v/dt): what moves
    /// the body to where the sub-steps took it.
    ChassisMotion mean;
    std::array<WheelTick, 4> wheels{};
    /// The tyres' forces over the mass, the tick's mean, vehicle frame at
    /// its start (what the weight transfer works from), m/s².
    Vec2 ground_accel;
    /// The mean driven spin's torque, N·m at the wheels together, the tick's mean.
    double drive_nm = 0.0;
    bool clutch_closed = false;  ///< a slipping clutch closed within the tick
};

/// Advances one tick. `wheels` carries in and out.
TickResult integrateTick(const CarSetup& car, ChassisMotion motion, std::array<WheelMotion, 4>& wheels);

}  // namespace traction::physics
