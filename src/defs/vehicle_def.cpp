#include "traction/vehicle_def.hpp"

#include "traction/physics/braking.hpp"
#include "traction/physics/constants.hpp"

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

const char* toString(DifferentialType d) {
    switch (d) {
        case DifferentialType::LimitedSlip: return "limited_slip";
        case DifferentialType::Locked: return "locked";
        case DifferentialType::Viscous: return "viscous";
        case DifferentialType::Open: break;
    }
    return "open";
}

const char* toString(TyreModel m) { return m == TyreModel::MagicFormula ? "magic_formula" : "thesis"; }

std::array<physics::MagicFormulaAxle, 2> magicFormulaAxles(const VehicleDef& d) {
    const MagicFormulaDef& m = d.tyres.magic_formula;
    std::array<physics::MagicFormulaAxle, 2> out{};
    for (std::size_t a = 0; a < 2; ++a) {
        physics::MagicFormulaAxle& x = out[a];
        x.nominal_load_n = m.nominal_load_n;
        x.mu_x = m.peak_mu_x > 0.0 ? m.peak_mu_x : d.tyres.peak_mu;
        x.mu_y = m.peak_mu_y > 0.0 ? m.peak_mu_y : d.tyres.peak_mu;
        x.mu_load_x = m.peak_mu_load_x, x.mu_load_y = m.peak_mu_load_y;
        x.k_x = m.long_stiffness, x.k_x_load = m.long_stiffness_load;
        x.c_y = physics::radToDeg(a == 0 ? m.front_cornering_stiffness_per_deg : m.rear_cornering_stiffness_per_deg);
        x.c_y_peak_load = m.cornering_stiffness_peak_load;
        x.cz_x = m.shape_x * physics::magicFormulaPeakInput(m.shape_x, m.curvature_x);
        x.cz_y = m.shape_y * physics::magicFormulaPeakInput(m.shape_y, m.curvature_y);
    }
    return out;
}

double magicFormulaUndersteerDegPerG(const VehicleDef& d, double mu_road) {
    const auto axles = magicFormulaAxles(d);
    const BodyDef& b = d.body;
    const double weight = b.mass_kg * physics::kGravity;
    const double front = 0.5 * weight * b.cg_to_rear_axle_m / b.wheelbase();
    const double rear = 0.5 * weight * b.cg_to_front_axle_m / b.wheelbase();
    const auto c = [&](const physics::MagicFormulaAxle& x, double load) {
        return mu_road * physics::corneringStiffnessPerLoad(x.c_y, x.c_y_peak_load, load, x.nominal_load_n);
    };
    return physics::radToDeg(physics::understeerGradient(c(axles[0], front), c(axles[1], rear)));
}

physics::DrivetrainParams drivetrainParams(const VehicleDef& d) {
    physics::DrivetrainParams p;
    p.torque_curve = &d.engine.torque_curve;
    p.idle_rpm = d.engine.idle_rpm;
    p.redline_rpm = d.engine.redline_rpm;
    p.launch_rpm = d.transmission.launch_rpm;
    p.engine_inertia_kgm2 = d.engine.inertia_kgm2;
    p.engine_brake_nm = d.engine.engine_brake_nm;
    p.gears = &d.transmission.gears;
    p.reverse_ratio = d.transmission.reverse_ratio;
    p.final_drive = d.transmission.final_drive;
    p.shift_up_rpm = d.transmission.shift_up_rpm;
    p.shift_down_rpm = d.transmission.shift_down_rpm;
    p.automatic = d.transmission.automatic;
    p.clutch_shifts = d.transmission.clutch_shifts;
    p.wheel_radius_m = d.tyres.radius_m;
    p.efficiency = d.transmission.efficiency;
    p.shift_time_s = d.transmission.shift_time_s;
    p.reverse_limit_share = d.transmission.reverse_limit_share;
    return p;
}

// Each section's numbers, from the field tables in vehicle_def.hpp.
#define TRACTION_EQUAL_NUMBER(name, def, range, doc) && x.name == y.name

namespace {
bool sameNumbers(const EngineDef& x, const EngineDef& y) {
    return true TRACTION_ENGINE_NUMBERS(TRACTION_EQUAL_NUMBER);
}
bool sameNumbers(const BodyDef& x, const BodyDef& y) {
    return true TRACTION_BODY_NUMBERS(TRACTION_EQUAL_NUMBER);
}
bool sameNumbers(const TransmissionDef& x, const TransmissionDef& y) {
    return true TRACTION_TRANSMISSION_NUMBERS(TRACTION_EQUAL_NUMBER);
}
bool sameNumbers(const MagicFormulaDef& x, const MagicFormulaDef& y) {
    return true TRACTION_MAGIC_FORMULA_NUMBERS(TRACTION_EQUAL_NUMBER);
}
bool sameNumbers(const TyreDef& x, const TyreDef& y) {
    return x.model == y.model && sameNumbers(x.magic_formula, y.magic_formula) TRACTION_TYRE_NUMBERS(TRACTION_EQUAL_NUMBER);
}
bool sameNumbers(const BrakeDef& x, const BrakeDef& y) {
    return true TRACTION_BRAKE_NUMBERS(TRACTION_EQUAL_NUMBER);
}
bool sameNumbers(const SteeringDef& x, const SteeringDef& y) {
    return true TRACTION_STEERING_NUMBERS(TRACTION_EQUAL_NUMBER);
}
bool sameNumbers(const DifferentialDef& x, const DifferentialDef& y) {
    return x.type == y.type TRACTION_DIFFERENTIAL_NUMBERS(TRACTION_EQUAL_NUMBER);
}
bool sameNumbers(const AssistsDef& x, const AssistsDef& y) {
    return x.abs == y.abs && x.traction_control == y.traction_control &&
           x.stability_control == y.stability_control TRACTION_ASSIST_NUMBERS(TRACTION_EQUAL_NUMBER);
}
}  // namespace

#undef TRACTION_EQUAL_NUMBER

bool operator==(const EngineDef& a, const EngineDef& b) {
    return a.name == b.name && a.torque_curve == b.torque_curve && sameNumbers(a, b);
}

bool operator==(const MagicFormulaDef& a, const MagicFormulaDef& b) { return sameNumbers(a, b); }

bool operator==(const VehicleDef& a, const VehicleDef& b) {
    return a.name == b.name && a.engine == b.engine && sameNumbers(a.body, b.body) &&
           a.transmission.gears == b.transmission.gears &&
           a.transmission.automatic == b.transmission.automatic &&
           a.transmission.clutch_shifts == b.transmission.clutch_shifts &&
           sameNumbers(a.transmission, b.transmission) && sameNumbers(a.tyres, b.tyres) &&
           sameNumbers(a.brakes, b.brakes) && sameNumbers(a.steering, b.steering) &&
           a.drive == b.drive && sameNumbers(a.differential, b.differential) &&
           sameNumbers(a.assists, b.assists);
}

}  // namespace traction
