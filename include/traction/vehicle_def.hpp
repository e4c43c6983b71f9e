#pragma once
// Vehicle and engine definitions: plain data with a default and a unit for
// every field, loaded from JSON (traction/vehicle_io.hpp) and kept const while
// a simulation runs. Field names carry their unit as in the files; the
// defaults are the thesis's buggy (a Volvo XC90 3.2 body, see docs/physics.md).
#include <string>
#include <vector>

#include "traction/physics/differential.hpp"
#include "traction/physics/drivetrain.hpp"
#include "traction/physics/magic_formula.hpp"
#include "traction/physics/torque_curve.hpp"

namespace traction {

// ---- the field tables -------------------------------------------------------
// Every number of every section, one line each: X(name, default, range, doc).
// The structs below, the file reader, validateVehicle, saveVehicle and
// operator== all expand these lists (src/defs/vehicle_io.cpp and
// vehicle_def.cpp), so a new parameter is one line here plus its line in
// docs/vehicle-format.md. `range` names a Range in vehicle_io.cpp (the same
// check for a file and for a definition built in code). A field added later
// must be optional in files: its default keeps older files meaning what they
// meant (docs/vehicle-format.md). Names carry their unit as in the files.

#define TRACTION_ENGINE_NUMBERS(X)                                                        \
    X(idle_rpm, 800.0, kRpm, "rev/min; the clutch slips below it")                        \
    X(redline_rpm, 6500.0, kRpm, "rev/min; the limiter cuts fuel above it")               \
    X(inertia_kgm2, 0.2, kSpinInertia, "crank + flywheel, kg·m²")                         \
    X(engine_brake_nm, 40.0, kTorque,                                                     \
      "drag of a closed throttle, N·m at redline (engine braking), scaled by rpm/redline")

#define TRACTION_BODY_NUMBERS(X)                                                          \
    X(mass_kg, 2200.0, kMass, "whole vehicle incl. tyres, kg")                            \
    X(length_m, 4.8, kSize, "bumper to bumper, m")                                        \
    X(width_m, 2.1, kSize, "m")                                                           \
    X(height_m, 1.7, kSize, "m")                                                          \
    X(cg_to_front_axle_m, 1.371, kSize, "b_front, m")                                     \
    X(cg_to_rear_axle_m, 1.486, kSize, "b_rear, m (b_front + b_rear = wheelbase 2.857)")  \
    X(cg_height_m, 0.72, kHeight, "centre of mass above ground, m")                      \
    X(track_width_m, 1.63, kSize, "between left and right tyre centres, m")               \
    X(yaw_inertia_kgm2, 0.0, kYawInertia, "yaw moment of inertia, kg·m²; 0: a uniform box") \
    X(frontal_area_m2, 3.57, kArea, "A_x, m² (thesis §4.2)")                              \
    X(side_area_m2, 8.16, kArea, "A_y, m²")                                               \
    X(drag_coefficient_front, 0.36, kDrag, "C_x (thesis §4.2)")                           \
    X(drag_coefficient_side, 0.8, kDrag, "C_y")                                           \
    X(air_density_kg_m3, 1.29, kAirDensity, "ρ, kg/m³")                                   \
    X(wake_length_m, 30.0, kWakeLength, "how far behind it the air it pushes aside lowers a following car's drag, m (0: no slipstream; docs/physics.md)") \
    X(wake_drag_reduction, 0.35, kShare, "a following car's frontal drag reduction right behind it, a share (falls linearly to 0 at wake_length_m and at the width either side)") \
    X(front_roll_share, 0.0, kShare,                                                      \
      "the front axle's share of the lateral load transfer (roll stiffness); 0: its share of the load") \
    X(friction, 0.4, kFriction, "the body's contact friction against walls, cars and props (Box2D: sqrt of the two)") \
    X(restitution, 0.1, kShare, "the bounciness of its contacts, [0, 1] (Box2D: the larger of the two)") \
    X(landing_s, 0.1, kLanding, "how long its suspension takes a landing off a ramp, s: the load spike lasts this long (docs/physics.md)")

#define TRACTION_TRANSMISSION_NUMBERS(X)                                                  \
    X(reverse_ratio, 3.20, kRatio, "magnitude; reverse turns the wheels backwards")       \
    X(final_drive, 4.06, kRatio, "G")                                                     \
    X(shift_up_rpm, 6000.0, kRpm, "automatic: shift up above this (if the next gear pulls harder), rev/min") \
    X(shift_down_rpm, 1650.0, kRpm, "automatic: shift down below this, rev/min")          \
    X(launch_rpm, 2000.0, kRpm, "engine speed while the clutch slips at full throttle, rev/min") \
    X(efficiency, 0.9, kEfficiency, "driveline efficiency, engine to wheels (0, 1]")      \
    X(shift_time_s, 0.25, kShiftTime, "manual and automated_manual: drive interrupted while a gear changes, s (a converter automatic shifts without a cut)") \
    X(reverse_limit_share, 0.5, kEfficiency, "reverse's rev limit, a share of the redline (0, 1]")

#define TRACTION_TYRE_NUMBERS(X)                                                          \
    X(radius_m, 0.38, kTyreSize, "rolling radius, m")                                     \
    X(width_m, 0.28, kTyreSize, "m (drawing only)")                                       \
    X(mass_kg, 25.0, kTyreMass, "each tyre body, kg (part of body.mass_kg)")              \
    X(inertia_kgm2, 1.8, kSpinInertia, "spin inertia of tyre + rim + axle, kg·m²")        \
    X(peak_mu, 1.2, kPeakMu, "μ_max of the slip curve (thesis §4.8)")                     \
    X(peak_slip_deg, 5.0, kPeakSlip, "α_max, degrees")                                    \
    X(rolling_resistance, 0.015, kRolling, "μ_rr on a hard road (thesis §4.4)")           \
    X(peak_slip_ratio, 0.1, kSlipRatio, "κ where the longitudinal slip curve peaks")      \
    X(load_sensitivity, 0.1, kShare,                                                      \
      "fraction of μ lost per 100 % of load above the static wheel load")                 \
    X(front_peak_slip_deg, 0.0, kPeakSlipOrZero, "front tyres' α_max, degrees; 0: peak_slip_deg") \
    X(rear_peak_slip_deg, 0.0, kPeakSlipOrZero, "rear tyres' α_max, degrees; 0: peak_slip_deg") \
    X(grip_scale, 1.0, kGripScale, "arcade: every surface's μ_road times this for this car (1: as the ground is)") \
    X(relaxation_length_m, 0.4, kRelaxation, "lateral relaxation length σ_y: the distance rolled to build the steady slip angle's force, m") \
    X(longitudinal_relaxation_m, 0.15, kRelaxation, "longitudinal relaxation length σ_x, m")

// The Magic Formula tyre's numbers (tyres.model "magic_formula", the
// "magic_formula" object inside "tyres"; physics/magic_formula.hpp and
// docs/physics.md, "The Magic Formula tyre"). Pacejka 2002's pure-slip
// coefficients without shifts, given at the nominal load F_z0; dfz =
// F_z/F_z0 − 1. The defaults: a passenger-car radial of the order of
// Pacejka's example tyre (Tyre and Vehicle Dynamics, 205/60 R15 at 4 kN).
#define TRACTION_MAGIC_FORMULA_NUMBERS(X)                                                 \
    X(nominal_load_n, 4000.0, kNominalLoad, "F_z0, the load the numbers below are given at, N")  \
    X(peak_mu_x, 0.0, kPeakMuOrZero, "longitudinal peak μ at F_z0 (D_x/F_z on a road of μ_road 1, p_Dx1); 0: tyres.peak_mu") \
    X(peak_mu_y, 0.0, kPeakMuOrZero, "lateral peak μ at F_z0 (D_y/F_z, p_Dy1); 0: tyres.peak_mu") \
    X(peak_mu_load_x, -0.1, kMfLoad, "the longitudinal peak μ's change per unit dfz, a share of it (p_Dx2/p_Dx1; < 0: less grip per newton under more load)") \
    X(peak_mu_load_y, -0.1, kMfLoad, "the lateral peak μ's change per unit dfz, a share of it (p_Dy2/p_Dy1)") \
    X(shape_x, 1.65, kMfShape, "C_x, the longitudinal curve's shape, [1.05, 1.95] (p_Cx1)")   \
    X(shape_y, 1.3, kMfShape, "C_y, the lateral curve's shape, [1.05, 1.95] (p_Cy1)")        \
    X(curvature_x, 0.3, kMfCurvature, "E_x, the longitudinal curve's curvature at and past its peak, [−10, 0.9] (p_Ex1)") \
    X(curvature_y, -1.0, kMfCurvature, "E_y, the lateral curve's curvature, [−10, 0.9] (p_Ey1)") \
    X(long_stiffness, 20.0, kMfStiffness, "K_x/F_z at F_z0 on a road of μ_road 1: the longitudinal slip stiffness per newton of load, N/N per unit slip ratio (p_Kx1)") \
    X(long_stiffness_load, 0.0, kMfLoad, "K_x/F_z's change per unit dfz, a share of it (p_Kx2/p_Kx1)") \
    X(front_cornering_stiffness_per_deg, 0.2, kMfCornering, "the front tyres' C_α/F_z at F_z0 on a road of μ_road 1, 1/deg (passenger radials 0.15-0.25 on the road; the ground's μ scales it)") \
    X(rear_cornering_stiffness_per_deg, 0.2, kMfCornering, "the rear tyres' C_α/F_z at F_z0 on a road of μ_road 1, 1/deg") \
    X(cornering_stiffness_peak_load, 2.0, kMfPeakLoad, "p_Ky2: the load, in F_z0, where C_α is the largest; C_α = c·F_z·(p²+1)/(p²+(F_z/F_z0)²)")

#define TRACTION_BRAKE_NUMBERS(X)                                                         \
    X(stopping_distance_m, 42.06, kStoppingDistance,                                      \
      "whole car's stopping distance measured from stopping_speed_mps, m (thesis §4.6)")  \
    X(stopping_speed_mps, 27.72, kStoppingSpeed, "m/s")                                   \
    X(deceleration_mps2, 0.0, kDeceleration,                                              \
      "whole car's deceleration, m/s² (positive); 0: from the stopping distance")         \
    X(handbrake_scale, 1.0, kHandbrake, "handbrake torque, a fraction of handbrake_decel_mps2's") \
    X(handbrake_decel_mps2, 0.0, kDeceleration,                                           \
      "handbrake torque as a deceleration of the rear wheels' static mass, m/s²; 0: 1.5·peak_mu·g (locks on any ground)") \
    X(front_bias, 0.0, kShare,                                                            \
      "the front axle's fixed share of the brake force; 0: each wheel by its load (the thesis's a·m_wheel)")

#define TRACTION_STEERING_NUMBERS(X)                                                      \
    X(max_angle_deg, 15.0, kSteerAngle, "thesis §4.8")                                    \
    X(rate_deg_per_s, 60.0, kSteerRate, "ramp toward the input and back to 0, °/s")       \
    X(ackermann, 1.0, kShare, "0: both front wheels at one angle, 1: full Ackermann")     \
    X(lock_halved_at_kmh, 0.0, kSpeedKmhOrZero,                                           \
      "speed-sensitive steering: the lock is max_angle_deg/(1 + v/this); 0: the full lock at every speed") \
    X(ratio, 16.0, kSteeringRatio,                                                        \
      "steering ratio: the steering wheel's angle over the road wheels' (their mean), [1, 40] (a road car's 14-20)")

#define TRACTION_DIFFERENTIAL_NUMBERS(X)                                                  \
    X(locking_ratio, 0.0, kShare, "limited_slip: the share of the torque through it that it can move to the slower wheel") \
    X(preload_nm, 0.0, kTorque, "limited_slip: the torque it can always move, N·m at the wheels") \
    X(front_share, 0.5, kShare, "all-wheel drive: the front axle's share of the drive torque") \
    X(viscous_nm_per_rad_s, 0.0, kViscous, "viscous: N·m moved to the slower wheel per rad/s of the wheels' spin difference")

#define TRACTION_ASSIST_NUMBERS(X)                                                        \
    X(counter_steer, 0.0, kShare,                                                         \
      "arcade: steers the front wheels toward the car's motion by this share of the body slip") \
    X(drift_assist, 0.0, kShare,                                                          \
      "arcade: holds a drift: damps the yaw rate past the slip the driver's steer asks for, a share of what stops it")

#define TRACTION_DECLARE_NUMBER(name, def, range, doc) double name = def;

struct EngineDef {
    std::string name = "xc90_b6324s";
    /// Full-throttle torque curve, (rev/min, N·m), rpm strictly increasing
    /// (thesis §4.5: the Volvo XC90 3.2 reduced to three points).
    std::vector<physics::TorquePoint> torque_curve = {{1650, 220}, {3200, 268}, {6500, 215}};
    TRACTION_ENGINE_NUMBERS(TRACTION_DECLARE_NUMBER)
};

enum class DriveLayout { Rear, Front, All };

struct BodyDef {
    TRACTION_BODY_NUMBERS(TRACTION_DECLARE_NUMBER)

    double wheelbase() const { return cg_to_front_axle_m + cg_to_rear_axle_m; }
};

struct TransmissionDef {
    std::vector<double> gears = {4.15, 2.37, 1.56, 1.16, 0.86, 0.67};  ///< forward, falling
    TRACTION_TRANSMISSION_NUMBERS(TRACTION_DECLARE_NUMBER)
    bool automatic = true;         ///< false: the driver shifts (DriverInput::shift)
    /// An automatic whose clutch opens for shift_time_s at each shift (mode
    /// "automated_manual": a manual gearbox shifted at the automatic's
    /// points, as a road test's driver shifts it); false: a torque-converter
    /// automatic, which shifts without a cut.
    bool clutch_shifts = false;
};

/// The tyres' force model: the thesis's curve (Ming's, in normalised
/// combined slip, with its friction circle) or the Magic Formula.
enum class TyreModel { Thesis, MagicFormula };

struct MagicFormulaDef {
    TRACTION_MAGIC_FORMULA_NUMBERS(TRACTION_DECLARE_NUMBER)
};

struct TyreDef {
    TRACTION_TYRE_NUMBERS(TRACTION_DECLARE_NUMBER)
    /// "thesis" (the default: the thesis's buggy keeps it) or
    /// "magic_formula" (its numbers below; peak_slip_deg, peak_slip_ratio,
    /// load_sensitivity and the axles' peak slips are then unused).
    TyreModel model = TyreModel::Thesis;
    MagicFormulaDef magic_formula;
};

struct BrakeDef {
    TRACTION_BRAKE_NUMBERS(TRACTION_DECLARE_NUMBER)

    /// The whole car's braking deceleration, m/s² (positive).
    double deceleration() const;
};

struct SteeringDef {
    TRACTION_STEERING_NUMBERS(TRACTION_DECLARE_NUMBER)
};

struct AssistsDef {
    bool abs = false;               ///< off for the buggy (thesis §5)
    bool traction_control = false;  ///< off for the buggy (thesis §5)
    /// Brakes single wheels against a yaw rate past what the steering asks
    /// for and the grip allows (oversteer: the outer front; understeer: the
    /// inner rear), and holds the throttle back meanwhile.
    bool stability_control = false;
    TRACTION_ASSIST_NUMBERS(TRACTION_DECLARE_NUMBER)
};

using physics::DifferentialType;  // open, limited_slip, locked

/// The driven axles' differentials (physics/differential.hpp) and, with all
/// wheels driven, the split between the axles.
struct DifferentialDef {
    DifferentialType type = DifferentialType::Open;
    TRACTION_DIFFERENTIAL_NUMBERS(TRACTION_DECLARE_NUMBER)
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
    DifferentialDef differential;
    AssistsDef assists;
};

bool operator==(const EngineDef& a, const EngineDef& b);
inline bool operator!=(const EngineDef& a, const EngineDef& b) { return !(a == b); }
bool operator==(const MagicFormulaDef& a, const MagicFormulaDef& b);
bool operator==(const VehicleDef& a, const VehicleDef& b);
inline bool operator!=(const VehicleDef& a, const VehicleDef& b) { return !(a == b); }

/// "rear", "front" or "all".
const char* toString(DriveLayout d);
/// "open", "limited_slip" or "locked".
const char* toString(DifferentialType d);
/// "thesis" or "magic_formula".
const char* toString(TyreModel m);

/// The Magic Formula's numbers of the front and the rear tyres in SI
/// (physics/magic_formula.hpp), what the World steps with: μ 0 taken from
/// tyres.peak_mu, C_α/F_z per radian.
std::array<physics::MagicFormulaAxle, 2> magicFormulaAxles(const VehicleDef& d);

/// The Magic Formula car's linear understeer gradient on a road of
/// `mu_road`, degrees per g: the bicycle model of its axles' cornering
/// stiffnesses at their static loads (physics::understeerGradient).
double magicFormulaUndersteerDegPerG(const VehicleDef& d, double mu_road);

/// The vehicle's engine, clutch and gearbox as the drivetrain's pure
/// functions take them (physics/drivetrain.hpp): what the World steps and a
/// speed plan predicts with, from one place. Points into `d` (its torque
/// curve and gears), which must outlive the result.
physics::DrivetrainParams drivetrainParams(const VehicleDef& d);

}  // namespace traction
