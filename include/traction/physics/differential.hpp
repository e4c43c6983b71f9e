#pragma once
// The differential of a driven axle (issue 20; solved with the wheels since
// issue 34). An open differential balances torque: both half-shafts carry
// the same, so the wheel that grips gets what the spinning one reacts (and
// the engine's inertia, solved with them, what spins them up). A locked axle
// is a solid shaft; a limited slip locks up to its locking torque (preload
// plus a share of the torque through it: a clutch pack's or a Torsen's
// bias) and slips with that torque between the wheels past it, between open
// and locked; a viscous coupling moves torque in proportion to the wheels'
// spin difference. Pure: no Box2D.
#include "traction/physics/wheel_dynamics.hpp"

namespace traction::physics {

enum class DifferentialType { Open, LimitedSlip, Locked, Viscous };

/// A driven axle: its differential and what its two wheels do.
struct AxleWheels {
    WheelResponse left, right;
    double left_friction = 0.0, right_friction = 0.0;  ///< brakes + rolling resistance, N·m ≥ 0
    /// The signs the wheels' Coulomb torques act with this sub-step: of the
    /// spin each would reach with the last sub-step's drive.
    double left_sign = 0.0, right_sign = 0.0;
};

struct DifferentialParams {
    DifferentialType type = DifferentialType::Open;
    double locking_ratio = 0.0;  ///< limited slip: its locking torque per N·m through it
    double preload_nm = 0.0;     ///< limited slip: its locking torque at no torque, N·m
    double viscous_nm_s = 0.0;   ///< viscous: N·m per rad/s of the wheels' spin difference
};

/// The spins an axle's wheels reach when each half-shaft carries `half`
/// (N·m, the axle's torque over two) and the differential moves `moved`
/// between them: left gets half + moved, right half − moved.
struct AxleSpins {
    double left = 0.0, right = 0.0, moved = 0.0;
};

/// The wheels' spins for the axle torque `half` per side through the
/// differential: open (nothing moved), locked (as much as keeps them
/// together), limited slip (the locked case's, up to its locking torque
/// `preload + locking_ratio·|2·half|`), viscous (its coupling's torque,
/// solved with the spins). The wheels' Coulomb torques act with the signs
/// in `w`.
AxleSpins axleSpins(const DifferentialParams& d, const AxleWheels& w, double half);

}  // namespace traction::physics
