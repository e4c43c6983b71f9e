#pragma once
// Vehicle and engine definitions: plain data with a default and a unit for
// every field, loaded from JSON (traction/vehicle_io.hpp) and kept const while
// a simulation runs. Field names carry their unit as in the files; the
// defaults are the thesis's buggy (a Volvo XC90 3.2 body, see docs/physics.md).
#include <string>
#include <vector>

#include "traction/physics/torque_curve.hpp"

namespace traction {

struct EngineDef {
    std::string name = "xc90_b6324s";
    /// Full-throttle torque curve, (rev/min, N·m), rpm strictly increasing
    /// (thesis §4.5: the Volvo XC90 3.2 reduced to three points).
    std::vector<physics::TorquePoint> torque_curve = {{1650, 220}, {3200, 268}, {6500, 215}};
    double idle_rpm = 800.0;        ///< rev/min; the clutch slips below it
    double redline_rpm = 6500.0;    ///< rev/min; the limiter cuts fuel above it
    double inertia_kgm2 = 0.2;      ///< crank + flywheel, kg·m²
    /// Drag of a closed throttle, N·m at redline (engine braking), scaled by rpm/redline.
    double engine_brake_nm = 40.0;
};

enum class DriveLayout { Rear, Front, All };

struct BodyDef {
    double mass_kg = 2200.0;            ///< whole vehicle incl. tyres, kg
    double length_m = 4.8;              ///< bumper to bumper, m
    double width_m = 2.1;               ///< m
    double height_m = 1.7;              ///< m
    double cg_to_front_axle_m = 1.371;  ///< b_front, m
    double cg_to_rear_axle_m = 1.486;   ///< b_rear, m (b_front + b_rear = wheelbase 2.857)
    double cg_height_m = 0.72;          ///< centre of mass above ground, m
    double track_width_m = 1.63;        ///< between left and right tyre centres, m
    /// Yaw moment of inertia, kg·m²; 0 → a uniform box of length × width.
    double yaw_inertia_kgm2 = 0.0;
    double frontal_area_m2 = 3.57;      ///< A_x, m² (thesis §4.2)
    double side_area_m2 = 8.16;         ///< A_y, m²
    double drag_coefficient_front = 0.36;  ///< C_x (thesis §4.2)
    double drag_coefficient_side = 0.8;    ///< C_y
    double air_density_kg_m3 = 1.29;       ///< ρ, kg/m³

    double wheelbase() const { return cg_to_front_axle_m + cg_to_rear_axle_m; }
};

struct TransmissionDef {
    std::vector<double> gears = {4.15, 2.37, 1.56, 1.16, 0.86, 0.67};  ///< forward, falling
    double reverse_ratio = 3.20;   ///< magnitude; reverse turns the wheels backwards
    double final_drive = 4.06;     ///< G
    double shift_up_rpm = 6000.0;  ///< automatic: shift up above this, rev/min
    double shift_down_rpm = 1650.0;  ///< automatic: shift down below this, rev/min
    /// Engine speed while the clutch slips pulling away at full throttle, rev/min.
    double launch_rpm = 2000.0;
    bool automatic = true;         ///< false: the driver shifts (DriverInput::shift)
};

struct TyreDef {
    double radius_m = 0.38;         ///< rolling radius, m
    double width_m = 0.28;          ///< m (drawing only)
    double mass_kg = 25.0;          ///< each tyre body, kg (part of body.mass_kg)
    double inertia_kgm2 = 1.8;      ///< spin inertia of tyre + rim + axle, kg·m²
    double peak_mu = 1.2;           ///< μ_max of the slip curve (thesis §4.8)
    double peak_slip_deg = 5.0;     ///< α_max, degrees
    double rolling_resistance = 0.015;  ///< μ_rr on a hard road (thesis §4.4)
};

struct BrakeDef {
    /// Stopping distance measured from stopping_speed_mps, m (thesis §4.6).
    double stopping_distance_m = 42.06;
    double stopping_speed_mps = 27.72;  ///< m/s
    /// Deceleration, m/s² (positive); 0 → derived from the stopping distance.
    double deceleration_mps2 = 0.0;
    /// Handbrake deceleration on the rear wheels, as a fraction of deceleration().
    double handbrake_scale = 1.0;

    /// The braking deceleration, m/s² (positive).
    double deceleration() const;
};

struct SteeringDef {
    double max_angle_deg = 15.0;    ///< thesis §4.8
    double rate_deg_per_s = 60.0;   ///< ramp toward the input and back to 0, °/s
};

struct AssistsDef {
    bool abs = false;               ///< off for the buggy (thesis §5)
    bool traction_control = false;  ///< off for the buggy (thesis §5)
};

struct VehicleDef {
    std::string name = "buggy";
    /// How the file named its engine (a bundled name or a relative path);
    /// empty when the engine was written inline.
    std::string engine_ref;
    EngineDef engine;
    BodyDef body;
    TransmissionDef transmission;
    TyreDef tyres;
    BrakeDef brakes;
    SteeringDef steering;
    DriveLayout drive = DriveLayout::Rear;
    AssistsDef assists;
};

bool operator==(const EngineDef& a, const EngineDef& b);
inline bool operator!=(const EngineDef& a, const EngineDef& b) { return !(a == b); }
bool operator==(const VehicleDef& a, const VehicleDef& b);
inline bool operator!=(const VehicleDef& a, const VehicleDef& b) { return !(a == b); }

/// "rear", "front" or "all".
const char* toString(DriveLayout d);

}  // namespace traction
