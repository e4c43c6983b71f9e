#pragma once
// The differential of a driven axle: how the drive torque is split between
// its two wheels (issue 20). Pure: no Box2D.
//
// An open differential gives each wheel half, whatever they spin at, so an
// unloaded wheel that spins takes its share with it. A limited-slip one can
// move torque from the faster wheel to the slower, up to a bias: its preload
// plus a locking ratio of the torque through it (a clutch-pack or Torsen
// differential's locking torque). A locked axle is a solid shaft: it moves
// as much as keeps the wheels turning together.
//
// The torque moved is what the wheels' speed difference asks for, never more
// than the bias and, when a wheel slides, never more than brings the two
// spins together within the tick. For wheels that both grip, the speed
// difference is the kinematic one
// (the outer wheel in a turn), and what it asks for is the tyres'
// longitudinal stiffness times the slip difference it makes: the
// tick-independent force a real locked axle fights a turn with.

namespace traction::physics {

enum class DifferentialType { Open, LimitedSlip, Locked };

struct DifferentialParams {
    DifferentialType type = DifferentialType::Open;
    double locking_ratio = 0.0;  ///< limited slip: share of |T| it can move, [0, 1]
    double preload_nm = 0.0;     ///< limited slip: torque it can always move, N·m (at the wheels)
};

struct AxleSide {
    double spin_rad_s = 0.0;     ///< wheel spin ω, rad/s
    double inertia_kgm2 = 1.8;   ///< what a torque spins up at this wheel, kg·m²
    /// The tyre's longitudinal stiffness, N per unit slip ratio: about
    /// μ·μ_road·load / κ_peak for a rolling tyre.
    double stiffness_n = 0.0;
    /// The wheel slides (spins or locks): its spin is its own, not the
    /// road's, and a torque changes it through its inertia.
    bool sliding = false;
};

struct AxleTorques {
    double left_nm = 0.0;
    double right_nm = 0.0;
};

/// Splits `torque_nm` (the axle's share of the drive, N·m at the wheels,
/// signed) between its wheels. `speed_mps` is the car's speed along its
/// heading (for the slip a spin difference makes), `radius_m` the wheels'
/// rolling radius, `dt_s` the tick. left + right == torque_nm always.
AxleTorques splitAxleTorque(const DifferentialParams& p, double torque_nm, const AxleSide& left,
                            const AxleSide& right, double speed_mps, double radius_m, double dt_s);

}  // namespace traction::physics
