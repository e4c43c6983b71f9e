#pragma once
// The runtime side of one vehicle: its Box2D bodies and joints, and the
// mutable state the stages of World::step update. Internal (Box2D types).
#include <box2d/box2d.h>

#include <array>
#include <memory>

#include "traction/driver_input.hpp"
#include "traction/ground.hpp"
#include "traction/physics/drivetrain.hpp"
#include "traction/vehicle_def.hpp"
#include "traction/vehicle_state.hpp"
#include "traction/world.hpp"

namespace traction::detail {

/// Constants derived once from a VehicleDef (SI units, radians).
struct VehicleModel {
    explicit VehicleModel(const VehicleDef& def);

    physics::DrivetrainParams drivetrain;
    Vec2 drag_constant;           ///< N·s²/m², vehicle frame
    double mass_kg = 0.0;
    double brake_decel = 0.0;     ///< m/s² (positive)
    double handbrake_decel = 0.0; ///< m/s² (positive), rear wheels
    double max_steer_rad = 0.0;
    double steer_rate_rad_s = 0.0;
    double peak_slip_rad = 0.0;
    std::array<double, 2> axle_peak_slip_rad{};  ///< front, rear α_max, rad
    std::array<double, 4> static_load_n{};       ///< each tyre's load at rest on level ground, N
    double handbrake_force_n = 0.0;   ///< full handbrake at each rear wheel, N
    double wheel_rotating_mass = 0.0; ///< I_wheel/r², kg: what a rolling wheel adds to the car's mass
    std::array<Vec2, 4> tyre_offset;  ///< from the centre of mass, vehicle frame, m
    std::array<bool, 4> driven{};
    int driven_count = 0;
    double chassis_mass_kg = 0.0;
    Vec2 chassis_center;          ///< chassis's own centre of mass, vehicle frame, m
    double chassis_inertia = 0.0; ///< about the body origin (the car's centre of mass), kg·m²
    /// Σ m_i·|r_i|² / I_z with static mass shares: how many times over the
    /// tyres' stop-this-tick forces correct a yaw error (decision 1).
    double yaw_overcorrection = 1.0;
    double tyre_yaw_inertia = 0.0;
    Vec2 box_center;              ///< chassis collision box centre, vehicle frame, m
};

class VehicleRuntime {
public:
    VehicleRuntime(VehicleId id, b2World& world, std::shared_ptr<const VehicleDef> def, Pose pose);
    ~VehicleRuntime();
    VehicleRuntime(const VehicleRuntime&) = delete;
    VehicleRuntime& operator=(const VehicleRuntime&) = delete;

    // The stages of one tick, in World::step's order.
    void stageInputs(double dt);
    void stageSurfaces(const Ground& ground);
    void stageLoads();
    void stageDrivetrain(double dt);
    void stageTyreForces(double dt);
    void stageAfterStep(double dt);

    void reset(Pose pose);
    /// After reset(): the car moving at `velocity` (world frame, m/s) and
    /// turning at `yaw_rate` (rad/s), every body with the velocity of its
    /// point of the rigid car.
    void setMotion(Vec2 velocity, double yaw_rate);

    /// Whether every body's transform and velocity is finite.
    bool bodiesFinite() const;
    /// Whether the last stageTyreForces computed finite forces (it applies
    /// none otherwise).
    bool forcesFinite() const { return forces_finite_; }
    /// Takes the car out of the simulation where it last was finite: its
    /// bodies go back to the pose of the last finite tick (the state still
    /// holds it: World::step checks before reading the bodies), at rest, and
    /// are disabled (no contacts, no integration) until reset(); values the
    /// tick's stages made non-finite (tyre forces, engine) are zeroed.
    void hold();
    bool held = false;

    VehicleId id;
    std::shared_ptr<const VehicleDef> def;
    VehicleModel model;
    DriverInput input;
    VehicleState state;
    physics::DrivetrainState drivetrain;

    b2Body* chassis = nullptr;
    std::array<b2Body*, 4> tyres{};
    std::array<b2RevoluteJoint*, 4> joints{};

private:
    b2World& world_;
    // Per-tick scratch between stages (no allocation in the tick).
    std::array<GroundSample, 4> ground_{};
    double grade_rad_ = 0.0;              ///< mean slope under the tyres, rad
    double wheel_torque_nm_ = 0.0;        ///< drivetrain → driven wheels, together
    double reflected_inertia_ = 0.0;      ///< engine inertia at the driven wheels, together
    double clutch_spin_ = 1.0 / 0.0;      ///< where a slipping clutch closes, rad/s (∞: not slipping)
    double coupled_inertia_ = 0.0;        ///< engine inertia at the driven wheels once it has
    std::array<double, 2> front_angle_{}; ///< left, right steering angle (Ackermann), rad
    Vec2 force_accel_;                    ///< this tick's acceleration from the applied forces, vehicle frame
    Vec2 last_velocity_;                  ///< for the measured acceleration
    std::array<bool, 4> sliding_{};
    std::array<double, 4> rolling_slip_{};  ///< TyreOutput::rolling_slip_mps, fed back
    bool forces_finite_ = true;

public:
    /// For the state hash: the per-tyre state the next tick starts from.
    const std::array<double, 4>& rollingSlip() const { return rolling_slip_; }

private:
    void readState();
    void makeRigid();
};

}  // namespace traction::detail
