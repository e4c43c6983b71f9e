#include "traction/physics/weight_transfer.hpp"

#include <algorithm>

#include "traction/physics/resistance.hpp"

namespace traction::physics {

AxleLoads axleLoads(double mass_kg, double b_front_m, double b_rear_m, double cg_height_m,
                    double accel_mps2, double grade_rad) {
    const double weight = normalForce(mass_kg, grade_rad);
    const double wheelbase = b_front_m + b_rear_m;
    const double transfer = cg_height_m / wheelbase * mass_kg * accel_mps2;
    // Clamp to [0, W]: past that an axle lifts off and the model no longer holds.
    const double front = std::clamp(b_rear_m / wheelbase * weight - transfer, 0.0, weight);
    return {front, weight - front};
}

WheelLoads wheelLoads(double mass_kg, double b_front_m, double b_rear_m, double cg_height_m,
                      double track_m, double long_accel_mps2, double lat_accel_mps2,
                      double grade_rad, double front_roll_share) {
    const AxleLoads axles =
        axleLoads(mass_kg, b_front_m, b_rear_m, cg_height_m, long_accel_mps2, grade_rad);
    const double weight = axles.front_n + axles.rear_n;
    // Total lateral transfer to the right side (a_y > 0 means the car turns
    // left, so its body leans right). Each axle takes its share of the load.
    const double lateral = cg_height_m / track_m * mass_kg * lat_accel_mps2;
    auto split = [&](double axle_n, double& left, double& right, bool front) {
        double share = weight > 0.0 ? axle_n / weight : 0.5;
        if (front_roll_share > 0.0) share = front ? front_roll_share : 1.0 - front_roll_share;
        const double d = std::clamp(lateral * share, -0.5 * axle_n, 0.5 * axle_n);
        left = 0.5 * axle_n - d;
        right = 0.5 * axle_n + d;
    };
    WheelLoads w;
    split(axles.front_n, w.front_left_n, w.front_right_n, true);
    split(axles.rear_n, w.rear_left_n, w.rear_right_n, false);
    return w;
}

}  // namespace traction::physics
