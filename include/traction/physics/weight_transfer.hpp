#pragma once
// Dynamic weight transfer (thesis §2.1.6, §4.7; lateral transfer is ours).

namespace traction::physics {

struct AxleLoads {
    double front_n = 0.0;  ///< load on the front axle, N
    double rear_n = 0.0;   ///< load on the rear axle, N
};

/// Axle loads under longitudinal acceleration, N (thesis §2.1.6):
/// W_f = (b_r/L)·W − (h/L)·m·a, W_r = (b_f/L)·W + (h/L)·m·a with W = m·g·cos θ.
/// b_front/b_rear: centre of mass to front/rear axle, m; h: centre-of-mass
/// height, m; accel: forward acceleration, m/s² (negative when braking).
/// A load is never negative: an axle that would lift carries 0 and the other
/// carries all of W (the sum stays W).
AxleLoads axleLoads(double mass_kg, double b_front_m, double b_rear_m, double cg_height_m,
                    double accel_mps2, double grade_rad = 0.0);

struct WheelLoads {
    double front_left_n = 0.0;
    double front_right_n = 0.0;
    double rear_left_n = 0.0;
    double rear_right_n = 0.0;
    double total() const { return front_left_n + front_right_n + rear_left_n + rear_right_n; }
};

/// Wheel loads with longitudinal (thesis) and lateral (ours) transfer, N.
/// The lateral transfer m·a_y·h/track moves load to the outside of a turn;
/// each axle takes its static share of it. lat_accel: leftward acceleration,
/// m/s² (a left turn has a_y > 0 and loads the right wheels). Loads are never
/// negative and always sum to m·g·cos θ.
/// front_roll_share in (0, 1] gives the front axle that share of the lateral
/// transfer instead (the roll stiffness distribution: a stiffer front
/// anti-roll bar moves more of it to the front, which costs the front grip
/// through load sensitivity and makes the car understeer); 0 keeps the load share.
WheelLoads wheelLoads(double mass_kg, double b_front_m, double b_rear_m, double cg_height_m,
                      double track_m, double long_accel_mps2, double lat_accel_mps2,
                      double grade_rad = 0.0, double front_roll_share = 0.0);

}  // namespace traction::physics
