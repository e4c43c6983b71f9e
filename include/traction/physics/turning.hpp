#pragma once
// Turning kinematics and slip angles (thesis §2.2, §4.8).

namespace traction::physics {

/// Radius of a low-speed turn, m: L / sin δ (thesis §2.2.1). wheelbase_m: L;
/// steer_rad: δ ≠ 0 (δ = 0 gives +∞).
double turnRadius(double wheelbase_m, double steer_rad);

/// Yaw rate of a low-speed turn, rad/s: v·sin δ / L (thesis §2.2.1).
double lowSpeedYawRate(double speed_mps, double wheelbase_m, double steer_rad);

/// Body side-slip angle β, rad: the angle of the velocity to the heading,
/// atan2(v_y, v_x) in (−π, π] (thesis §2.2.2.1 writes atan(v_y / v_x), which
/// folds a car sliding backwards onto one going forwards: a 172° spin read
/// 8°, so a summary could not see it; issue 20). 0 at rest.
double bodySideSlip(double vx_mps, double vy_mps);

/// The thesis's small-angle slip angle of the front axle, rad (§2.2.2.1):
/// (v_y + ω·b_front)/|v_x| − δ·sign(v_x). Singular at v_x = 0 (decision 1 in
/// docs/physics.md): the caller must keep |v_x| away from 0.
double thesisSlipAngleFront(double vx_mps, double vy_mps, double yaw_rate, double b_front_m,
                            double steer_rad);

/// The thesis's small-angle slip angle of the rear axle, rad (§2.2.2.1):
/// (v_y − ω·b_rear)/|v_x|. Singular at v_x = 0 like the front one.
double thesisSlipAngleRear(double vx_mps, double vy_mps, double yaw_rate, double b_rear_m);

/// Slip angle of one tyre from its own contact-patch velocity in the tyre's
/// frame (x along its heading, y to its left), rad: atan2(v_y, |v_x|). Equal
/// to the thesis's formulas for small angles, exact at large ones, in
/// (−π/2, π/2], and 0 at rest. Positive when the patch slides to the left.
double tyreSlipAngle(double v_long_mps, double v_lat_mps);


struct FrontAngles {
    double left_rad = 0.0, right_rad = 0.0;
};
/// Ackermann steering: the front wheels' angles for a steering angle δ of
/// the axle's centre (the low-speed turn's centre on the rear axle's line at
/// L/tan δ): tan δ_i = L/(L/tan δ ∓ f·track/2), the inner wheel turning
/// more. f = 1 full Ackermann, 0 both at δ (parallel).
FrontAngles ackermannAngles(double steer_rad, double wheelbase_m, double track_m, double factor);

}  // namespace traction::physics
