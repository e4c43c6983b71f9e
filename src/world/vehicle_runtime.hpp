#pragma once
// The runtime side of one vehicle: its Box2D bodies and joints, and the
// mutable state the stages of World::step update. Internal (Box2D types).
#include <box2d/box2d.h>

#include <array>
#include <memory>

#include "traction/driver_input.hpp"
#include "traction/ground.hpp"
#include "traction/physics/drivetrain.hpp"
#include "traction/physics/magic_formula.hpp"
#include "traction/physics/vehicle_dynamics.hpp"
#include "traction/vehicle_def.hpp"
#include "traction/vehicle_state.hpp"
#include "traction/world.hpp"

namespace traction::detail {

/// The centre of a car's chassis collision box in the vehicle frame, m
/// (equal overhangs front and rear).
inline Vec2 chassisBoxCenter(const VehicleDef& def) {
    return {0.5 * (def.body.cg_to_front_axle_m - def.body.cg_to_rear_axle_m), 0.0};
}

/// Constants derived once from a VehicleDef (SI units, radians).
struct VehicleModel {
    explicit VehicleModel(const VehicleDef& def);

    physics::DrivetrainParams drivetrain;
    physics::DifferentialParams differential;  ///< the driven axles' differentials
    /// What a tick's CarSetup takes from the definition alone (the wheels'
    /// offsets and tyres, the mass, the differential); the tyre stage copies
    /// it and fills in the tick's loads, grip, brakes and steering.
    physics::CarSetup setup;
    Vec2 drag_constant;           ///< N·s²/m², vehicle frame
    double mass_kg = 0.0;
    double brake_decel = 0.0;     ///< m/s² (positive)
    double handbrake_decel = 0.0; ///< m/s² (positive), rear wheels
    double max_steer_rad = 0.0;
    double max_engine_torque_nm = 0.0;  ///< the torque curve's highest point, N·m
    double steer_rate_rad_s = 0.0;
    double peak_slip_rad = 0.0;
    std::array<double, 2> axle_peak_slip_rad{};  ///< front, rear α_max, rad
    std::array<double, 2> axle_tan_peak_slip{};  ///< their tangents (the curve's normalised lateral slip)
    std::array<double, 4> static_load_n{};       ///< each tyre's load at rest on level ground, N
    double handbrake_force_n = 0.0;   ///< full handbrake at each rear wheel, N
    double wheel_rotating_mass = 0.0; ///< I_wheel/r², kg: what a rolling wheel adds to the car's mass
    std::array<Vec2, 4> tyre_offset;  ///< from the centre of mass, vehicle frame, m
    std::array<bool, 4> driven{};
    int driven_count = 0;
    double chassis_mass_kg = 0.0;
    Vec2 chassis_center;          ///< chassis's own centre of mass, vehicle frame, m
    double chassis_inertia = 0.0; ///< about the body origin (the car's centre of mass), kg·m²
    double tyre_yaw_inertia = 0.0;
    /// The five bodies' yaw inertia about the car's centre of mass, kg·m²
    /// (yaw_inertia but where the chassis's own had to be raised to stay
    /// positive): the rigid car the sub-steps turn.
    double rigid_yaw_inertia = 0.0;
    double yaw_inertia = 0.0;     ///< the whole car's, about its centre of mass, kg·m²
    Vec2 box_center;              ///< chassis collision box centre, vehicle frame, m
    /// The Magic Formula tyre (tyres.model "magic_formula"): each axle's
    /// numbers (front, rear) and the curves' tables, shared by the model's
    /// copies; null for the thesis's curve.
    std::array<physics::MagicFormulaAxle, 2> mf_axle{};
    std::shared_ptr<const physics::MagicFormulaTables> mf_tables;
};

/// A Box2D body's motion, bit for bit: what a snapshot gives back. The
/// transform is (position, angle): Box2D keeps its rotation as the sine and
/// cosine of that angle, so the pair is the whole transform.
struct BodyMotion {
    b2Vec2 position;
    float angle = 0.0f;
    b2Vec2 velocity;
    float angular_velocity = 0.0f;
    bool awake = true;
    bool enabled = true;
};
BodyMotion motionOf(const b2Body* body);
/// Sets a body to `m` after its mass data is final (SetMassData moves the
/// velocity with the centre of mass; SetAwake(false) zeroes it).
void applyMotion(b2Body* body, const BodyMotion& m);

/// What the game asked of a car for the next tick (World::applyForce),
/// about the chassis's centre of mass: N and N·m.
struct GameLoad {
    Vec2 force_n;
    double torque_nm = 0.0;
};

/// A car's flight off a ramp and its landing (World's flight stage): the
/// height and rising speed are in VehicleState too, what the HUD reads.
struct Flight {
    /// The ramp region its centre was on after the last tick (-1: none).
    int ramp_region = -1;
    /// A landing's load spike on the tyres together, N, for landing_left_s more.
    double landing_load_n = 0.0;
    double landing_left_s = 0.0;
    bool operator==(const Flight& o) const {
        return ramp_region == o.ramp_region && landing_load_n == o.landing_load_n && landing_left_s == o.landing_left_s;
    }
};

/// Everything a World snapshot keeps of one car: its definition, input and
/// state, the stages' carried values, and the exact motion of its bodies and
/// the geometry of its joints.
struct VehicleSnapshot {
    VehicleId id = 0;
    std::shared_ptr<const VehicleDef> def;
    DriverInput input;
    VehicleState state;
    physics::DrivetrainState drivetrain;
    bool held = false;
    bool forces_finite = true;
    GameLoad game_load;
    Vec2 last_velocity;
    BodyMotion chassis;
    std::array<BodyMotion, 4> tyres{};
    std::array<b2Vec2, 4> anchor_chassis{}, anchor_tyre{};  ///< joints' local anchors, m
    std::array<float, 4> reference_angle{}, lower{}, upper{};
    CollisionFilter filter{kCategoryVehicle, kMaskAll};  ///< World::setCollisionFilter
    std::uint64_t user_data = 0;                         ///< World::setUserData
    Flight flight;
};

class VehicleRuntime {
public:
    VehicleRuntime(VehicleId id, b2World& world, std::shared_ptr<const VehicleDef> def, Pose pose);
    /// The car of a snapshot, in `world`: every body at its snapshot motion
    /// and every joint with its anchors, bit for bit.
    /// `model_of_def`: the snapshot's definition's model, when the caller
    /// has it (a restore of a hundred cars of one definition works it out once).
    VehicleRuntime(b2World& world, const VehicleSnapshot& snapshot, const VehicleModel* model_of_def = nullptr);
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

    VehicleSnapshot save() const;
    /// The drivetrain's torque at the driven wheels this tick, N·m.
    double wheelTorque() const { return wheel_torque_nm_; }
    /// A stage hook's changes for this tick's tyre forces; false (nothing
    /// taken) for a value out of its range or not finite.
    bool takeControl(const StageControl& c);
    /// The world is going away with its bodies: the destructor leaves them.
    void detach() { detached_ = true; }
    /// New bodies in `world` (the same or another) at the snapshot's motion
    /// and joint geometry, this object and its state staying (references to
    /// it stay good); the old bodies destroyed first when `destroy_old`
    /// (else they go with their world). The definition and model must be
    /// the ones the bodies are for.
    void rebuildBodies(b2World& world, const VehicleSnapshot& s, bool destroy_old);
    /// Reads the pose, velocities and gearbox into `state` from the bodies.
    void refreshState();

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
    GameLoad game_load;  ///< applied at the next tyre-force stage, then cleared
    /// The share of its frontal drag it feels this tick (1 − the slipstream's
    /// reduction behind another car; World::Impl::stageWake sets it).
    double drag_scale = 1.0;
    /// The chassis fixture's collision filter (World::setCollisionFilter).
    CollisionFilter filter{kCategoryVehicle, kMaskAll};
    std::uint64_t user_data = 0;  ///< the game's (World::setUserData)
    Flight flight;                ///< off a ramp (state.airborne and its height too)
    /// Sets the filter, on the chassis's fixture too.
    void setFilter(const CollisionFilter& f);
    /// Box2D asks its contact filter again about the chassis's contacts
    /// (its height changed: World's height filter).
    void refilter();
    std::shared_ptr<const VehicleDef> def;
    VehicleModel model;
    DriverInput input;
    VehicleState state;
    physics::DrivetrainState drivetrain;

    b2Body* chassis = nullptr;
    std::array<b2Body*, 4> tyres{};
    std::array<b2RevoluteJoint*, 4> joints{};

private:
    b2World* world_;
    // Per-tick scratch between stages (no allocation in the tick).
    std::array<GroundSample, 4> ground_{};
    double grade_rad_ = 0.0;              ///< mean slope under the tyres, rad
    physics::DrivetrainOutput drive_out_; ///< this tick's stepDrivetrain
    double wheel_torque_nm_ = 0.0;        ///< drivetrain → driven wheels, together, N·m (a hook may change it)
    std::array<double, 2> front_angle_{}; ///< left, right steering angle (Ackermann), rad
    std::array<double, 2> front_cos_{1.0, 1.0}, front_sin_{};  ///< their cosines and sines
    // The last ackermannAngles call's arguments and result: a cache, not
    // state (the same arguments give the same angles), so not in snapshots.
    struct AckermannKey {
        double steer = 0.0 / 0.0, wheelbase = 0.0, track = 0.0, factor = 0.0;  // NaN: nothing cached
        bool operator==(const AckermannKey& o) const {
            return steer == o.steer && wheelbase == o.wheelbase && track == o.track && factor == o.factor;
        }
    };
    AckermannKey ackermann_key_;
    std::array<double, 2> ackermann_angle_{};
    std::array<double, 2> ackermann_cos_{1.0, 1.0}, ackermann_sin_{};
    // The sub-steps' motion for this tick's Box2D step, world frame: the
    // mean velocity and yaw rate Box2D moves the bodies with, and the end
    // ones they have after it (stageAfterStep adds the difference, which
    // keeps what Box2D's contacts did). Scratch between the two stages.
    Vec2 mean_velocity_, end_velocity_;
    double mean_yaw_rate_ = 0.0, end_yaw_rate_ = 0.0;
    bool moved_ = false;                  ///< the sub-steps set the bodies' velocities this tick
    Vec2 force_accel_;                    ///< this tick's acceleration from the applied forces, vehicle frame
    Vec2 last_velocity_;                  ///< for the measured acceleration
    bool forces_finite_ = true;
    bool detached_ = false;
    // A stage hook's scales for this tick (1 without one; back to 1 after use).
    std::array<double, 4> brake_scale_{1.0, 1.0, 1.0, 1.0};
    std::array<double, 4> grip_scale_{1.0, 1.0, 1.0, 1.0};
    bool controlled_ = false;

    /// The steering wheel's angle from the road wheels' (steer_rad × the steering ratio), rad.
    double steeringWheelAngle() const { return state.steer_rad * def->steering.ratio; }
    void readState();
    void makeRigid();
    /// Sets every body's velocity to the rigid car's motion (world frame,
    /// about the car's centre of mass) plus `add` of it.
    void setRigidVelocity(Vec2 velocity, double yaw_rate, bool add);
    void createBodies(const VehicleSnapshot* from, Pose pose);
    void destroyBodies();
};

}  // namespace traction::detail
