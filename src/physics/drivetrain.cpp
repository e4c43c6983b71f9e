#include "traction/physics/drivetrain.hpp"

#include <algorithm>
#include <cmath>

#include "traction/physics/gearbox.hpp"

namespace traction::physics {

double overallRatio(const DrivetrainParams& p, int gear) {
    if (gear == 0) return 0.0;
    if (gear < 0) return -p.reverse_ratio * p.final_drive;
    return (*p.gears)[static_cast<std::size_t>(gear - 1)] * p.final_drive;
}

namespace {

// Engine speed the wheels would turn the engine at in `gear`, rev/min
// (negative when the car rolls against the gear's direction).
double tiedRpm(const DrivetrainParams& p, int gear, double spin) {
    return rpmFromWheelSpeed(spin, overallRatio(p, gear), 1.0);
}

void selectGear(const DrivetrainParams& p, DrivetrainState& s, const DrivetrainInput& in) {
    const int top = static_cast<int>(p.gears->size());
    s.lockout_s = std::max(0.0, s.lockout_s - in.dt_s);
    auto shiftTo = [&](int g) {
        if (g == s.gear) return;
        s.gear = g;
        s.lockout_s = p.shift_lockout_s;
        ++s.shifts;
    };
    const bool slow = std::fabs(in.forward_speed_mps) < kSelectSpeed;
    if (!p.automatic) {
        if (in.shift_request != 0) s.pending_shift = in.shift_request > 0 ? 1 : -1;
        if (s.lockout_s > 0.0 || s.pending_shift == 0) return;
        const int request = s.pending_shift;
        s.pending_shift = 0;
        int g = s.gear + request;
        if (g == 0) g = request > 0 ? 1 : -1;  // no neutral between R and 1
        if (g < 0 && !slow) return;                     // reverse only near standstill
        if (s.gear < 0 && g > 0 && !slow) return;
        shiftTo(std::clamp(g, -1, top));
        return;
    }
    // Automatic: the selector (drive or reverse) near standstill, then the
    // thesis's thresholds on the engine speed the wheels give.
    if (slow && in.reverse != (s.gear < 0)) {
        shiftTo(in.reverse ? -1 : 1);
        return;
    }
    if (s.gear < 1 || s.lockout_s > 0.0) return;
    // Shift on the road speed, not on the driven wheels' spin: an automatic
    // does not change up because its wheels spin on ice (thesis §2.1.2.3:
    // watch the rpm and the car's velocity).
    const double road_spin = in.forward_speed_mps / p.wheel_radius_m;
    const double rpm = tiedRpm(p, s.gear, road_spin);
    if (rpm < p.idle_rpm) {
        // Crawling or stopped: pull away in first.
        shiftTo(1);
        return;
    }
    int d = autoShiftDecision(rpm, s.gear, top, p.shift_up_rpm, p.shift_down_rpm);
    // Never shift down into a gear that would over-rev.
    if (d < 0 && tiedRpm(p, s.gear - 1, road_spin) > p.shift_up_rpm) d = 0;
    if (d != 0) shiftTo(s.gear + d);
}

}  // namespace

DrivetrainOutput stepDrivetrain(const DrivetrainParams& p, DrivetrainState& s,
                                const DrivetrainInput& in) {
    selectGear(p, s, in);
    DrivetrainOutput out;
    const double ratio = overallRatio(p, s.gear);
    const double throttle = std::clamp(in.throttle, 0.0, 1.0);
    if (ratio == 0.0) {
        s.clutch_slipping = true;
        s.rpm = p.idle_rpm + throttle * (p.redline_rpm - p.idle_rpm);
        return out;
    }
    const double tied = tiedRpm(p, s.gear, in.driven_spin_rad_s);
    double engine_torque = 0.0;
    if (tied >= p.idle_rpm) {
        // Clutch closed: the engine turns with the wheels.
        s.clutch_slipping = false;
        s.rpm = tied;
        engine_torque = throttle > 0.0 ? torqueAt(*p.torque_curve, s.rpm) * throttle
                                       : -p.engine_brake_nm * s.rpm / p.redline_rpm;
        if (s.rpm >= p.redline_rpm) engine_torque = std::min(engine_torque, 0.0);  // limiter
        out.reflected_inertia_kgm2 = p.engine_inertia_kgm2 * ratio * ratio;
    } else {
        // Clutch slipping (launch): the engine runs at its launch speed and
        // passes its torque; with the throttle closed the clutch is open.
        s.clutch_slipping = true;
        s.rpm = p.idle_rpm + throttle * (std::max(p.launch_rpm, p.idle_rpm) - p.idle_rpm);
        engine_torque = torqueAt(*p.torque_curve, s.rpm) * throttle;
    }
    out.wheel_torque_nm = engine_torque * ratio;
    return out;
}

}  // namespace traction::physics
