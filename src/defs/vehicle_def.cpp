#include "traction/vehicle_def.hpp"

#include "traction/physics/braking.hpp"

namespace traction {

double BrakeDef::deceleration() const {
    if (deceleration_mps2 > 0.0) return deceleration_mps2;
    return -physics::brakingDeceleration(stopping_speed_mps, stopping_distance_m);
}

const char* toString(DriveLayout d) {
    switch (d) {
        case DriveLayout::Front: return "front";
        case DriveLayout::All: return "all";
        case DriveLayout::Rear: break;
    }
    return "rear";
}

bool operator==(const EngineDef& a, const EngineDef& b) {
    return a.name == b.name && a.torque_curve == b.torque_curve && a.idle_rpm == b.idle_rpm &&
           a.redline_rpm == b.redline_rpm && a.inertia_kgm2 == b.inertia_kgm2 &&
           a.engine_brake_nm == b.engine_brake_nm;
}

bool operator==(const VehicleDef& a, const VehicleDef& b) {
    const auto& x = a.body;
    const auto& y = b.body;
    const bool body = x.mass_kg == y.mass_kg && x.length_m == y.length_m &&
                      x.width_m == y.width_m && x.height_m == y.height_m &&
                      x.cg_to_front_axle_m == y.cg_to_front_axle_m &&
                      x.cg_to_rear_axle_m == y.cg_to_rear_axle_m &&
                      x.cg_height_m == y.cg_height_m && x.track_width_m == y.track_width_m &&
                      x.yaw_inertia_kgm2 == y.yaw_inertia_kgm2 &&
                      x.frontal_area_m2 == y.frontal_area_m2 && x.side_area_m2 == y.side_area_m2 &&
                      x.drag_coefficient_front == y.drag_coefficient_front &&
                      x.drag_coefficient_side == y.drag_coefficient_side &&
                      x.air_density_kg_m3 == y.air_density_kg_m3;
    const auto& t = a.transmission;
    const auto& u = b.transmission;
    const bool trans = t.gears == u.gears && t.reverse_ratio == u.reverse_ratio &&
                       t.final_drive == u.final_drive && t.shift_up_rpm == u.shift_up_rpm &&
                       t.shift_down_rpm == u.shift_down_rpm && t.launch_rpm == u.launch_rpm &&
                       t.automatic == u.automatic;
    const auto& p = a.tyres;
    const auto& q = b.tyres;
    const bool tyres = p.radius_m == q.radius_m && p.width_m == q.width_m &&
                       p.mass_kg == q.mass_kg && p.inertia_kgm2 == q.inertia_kgm2 &&
                       p.peak_mu == q.peak_mu && p.peak_slip_deg == q.peak_slip_deg &&
                       p.rolling_resistance == q.rolling_resistance;
    const bool brakes = a.brakes.stopping_distance_m == b.brakes.stopping_distance_m &&
                        a.brakes.stopping_speed_mps == b.brakes.stopping_speed_mps &&
                        a.brakes.deceleration_mps2 == b.brakes.deceleration_mps2 &&
                        a.brakes.handbrake_scale == b.brakes.handbrake_scale;
    const bool steering = a.steering.max_angle_deg == b.steering.max_angle_deg &&
                          a.steering.rate_deg_per_s == b.steering.rate_deg_per_s;
    return a.name == b.name && a.engine == b.engine && body && trans && tyres && brakes &&
           steering && a.drive == b.drive && a.assists.abs == b.assists.abs &&
           a.assists.traction_control == b.assists.traction_control;
}

}  // namespace traction
