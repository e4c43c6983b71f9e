#include "traction/physics/drivetrain.hpp"

#include <algorithm>
#include <cmath>

#include "traction/physics/constants.hpp"
#include "traction/physics/gearbox.hpp"

namespace traction::physics {

double limiterFactor(double rpm, double redline) {
    return std::clamp((redline * (1.0 + kLimiterBand) - rpm) / (redline * kLimiterBand), 0.0, 1.0);
}

double revLimit(const DrivetrainParams& p, int gear) {
    return gear < 0 ? p.redline_rpm * p.reverse_limit_share : p.redline_rpm;
}

double gearPull(const DrivetrainParams& p, int gear, double speed) {
    const double ratio = overallRatio(p, gear);
    const double rpm = std::max(rpmFromWheelSpeed(speed / p.wheel_radius_m, ratio, 1.0), p.idle_rpm);
    return torqueAt(*p.torque_curve, rpm) * limiterFactor(rpm, p.redline_rpm) * ratio;
}

namespace {

// Engine speed the wheels would turn the engine at in `gear`, rev/min
// (negative when the car rolls against the gear's direction).
double tiedRpm(const DrivetrainParams& p, int gear, double spin) {
    return rpmFromWheelSpeed(spin, overallRatio(p, gear), 1.0);
}

// Whether `gear` would turn the engine past its redline at the road speed
// or at the driven wheels' spin, whichever is faster.
bool overRevs(const DrivetrainParams& p, int gear, const DrivetrainInput& in) {
    const double spin = std::max(std::fabs(in.forward_speed_mps) / p.wheel_radius_m,
                                 std::fabs(in.driven_spin_rad_s));
    return gear != 0 && tiedRpm(p, gear, spin) * (gear < 0 ? -1.0 : 1.0) > p.redline_rpm;
}

void selectGear(const DrivetrainParams& p, DrivetrainState& s, const DrivetrainInput& in) {
    const int top = static_cast<int>(p.gears->size());
    s.lockout_s = std::max(0.0, s.lockout_s - in.dt_s);
    auto shiftTo = [&](int g) {
        if (g == s.gear) return;
        s.gear = g;
        // A manual's clutch opens for the shift (an automated manual's too);
        // a converter automatic carries the torque through it (issue 20).
        const double cut = p.automatic && !p.clutch_shifts ? 0.0 : p.shift_time_s;
        s.lockout_s = std::max(p.shift_lockout_s, cut);
        s.shifting_s = cut;
        ++s.shifts;
    };
    const bool slow = std::fabs(in.forward_speed_mps) < kSelectSpeed;
    if (!p.automatic) {
        if (in.shift_request != 0) s.pending_shift = in.shift_request > 0 ? 1 : -1;
        if (s.lockout_s > 0.0 || s.pending_shift == 0) return;
        const int request = s.pending_shift;
        s.pending_shift = 0;
        // R, N, 1 … top: neutral sits between reverse and first.
        const int g = std::clamp(s.gear + request, -1, top);
        if (g < 0 && !slow) return;  // reverse only near standstill
        // Never into a gear that would over-rev (the road or the wheels).
        if (g > 0 && g < s.gear && overRevs(p, g, in)) return;
        shiftTo(g);
        return;
    }
    // Automatic: the selector (drive or reverse) near standstill, then the
    // thesis's thresholds on the engine speed the wheels give.
    if (slow && in.reverse != (s.gear < 0)) {
        shiftTo(in.reverse ? -1 : 1);
        return;
    }
    if (s.gear < 1 || s.lockout_s > 0.0) return;
    // Shift on the engine's speed: that of the driven wheels, or of the road
    // when it is faster (locked wheels at speed must not shift it down
    // through the box). It was the road's alone (thesis §2.1.2.3: "watch the
    // rpm and the car's velocity"), and in a corner the unloaded inner wheel
    // spun the engine onto its limiter while the road speed never reached
    // the shift point: 100 % of the ticks on the limiter (issue 20). A
    // converter automatic's output shaft turns with the driven wheels, so
    // spinning wheels shift it up as in a road car, which takes torque off
    // them.
    const double road_spin = std::max(in.forward_speed_mps / p.wheel_radius_m, in.driven_spin_rad_s);
    const double rpm = tiedRpm(p, s.gear, road_spin);
    const double speed = road_spin * p.wheel_radius_m;
    if (rpm < p.idle_rpm) {
        // Crawling or stopped: pull away in first, unless the driven wheels
        // still spin too fast for it (after a crash): then one gear at a time.
        if (!overRevs(p, 1, in)) shiftTo(1);
        else if (s.gear > 1 && !overRevs(p, s.gear - 1, in)) shiftTo(s.gear - 1);
        return;
    }
    // Load: with the throttle part open it shifts up early, as a road car's
    // automatic does, but never so early that the next gear lands below the
    // shift-down point (with 15 % to spare: no hunting).
    const double throttle = std::clamp(in.throttle, 0.0, 1.0);
    double up_rpm = p.shift_down_rpm + (p.shift_up_rpm - p.shift_down_rpm) * throttle;
    if (s.gear < top) {
        const double step = (*p.gears)[static_cast<std::size_t>(s.gear - 1)] /
                            (*p.gears)[static_cast<std::size_t>(s.gear)];
        up_rpm = std::min(p.shift_up_rpm, std::max(up_rpm, 1.15 * p.shift_down_rpm * step));
    }
    int d = autoShiftDecision(rpm, s.gear, top, up_rpm, p.shift_down_rpm);
    // Kick-down: at full throttle, down a gear that pulls harder at this
    // speed without taking the engine past 90 % of the shift-up point. It
    // cannot hunt with the upshift above: that one needs the higher gear to
    // pull at least as hard at the same speed.
    if (d == 0 && throttle > 0.9 && s.gear > 1 && tiedRpm(p, s.gear - 1, road_spin) < 0.9 * p.shift_up_rpm &&
        gearPull(p, s.gear - 1, speed) > gearPull(p, s.gear, speed))
        d = -1;
    // Never up while braking: the car is slowing into a corner.
    if (d > 0 && in.brake > 0.0 && rpm < p.redline_rpm) d = 0;
    // At full throttle up only when the next gear pulls at least as hard at
    // this speed, the limiter's cut included (at the engine's speed: a
    // spinning inner wheel in a corner has this gear on the limiter, pulling
    // nothing, so the next one wins), so a car tops out in the gear that
    // gives it most.
    if (d > 0 && throttle > 0.9 && gearPull(p, s.gear + 1, speed) < gearPull(p, s.gear, speed)) d = 0;
    // On the limiter because the driven wheels spin (5 % faster than the
    // road), not because the car is at its top speed in this gear: up, as a
    // converter automatic's output shaft tells it (the unloaded inner wheel
    // in a corner; the lug rule below keeps it from climbing the box on ice).
    const double road_only = in.forward_speed_mps / p.wheel_radius_m;
    if (d == 0 && s.gear < top && (s.limited || rpm >= p.redline_rpm) && road_spin > 1.05 * road_only) d = 1;
    // Never up into a gear the road speed would lug below the shift-down
    // point: wheels spinning on ice must not take it up through the box
    // (a burnout in 5th at 270 km/h of wheel speed).
    if (d > 0 && tiedRpm(p, s.gear + 1, in.forward_speed_mps / p.wheel_radius_m) < p.shift_down_rpm) d = 0;
    // Never shift down into a gear that would over-rev.
    if (d < 0 && (tiedRpm(p, s.gear - 1, road_spin) > p.shift_up_rpm || overRevs(p, s.gear - 1, in))) d = 0;
    if (d != 0) shiftTo(s.gear + d);
}

}  // namespace

CoupledTorque coupledTorque(const DrivetrainParams& p, int gear, double throttle, double near_spin) {
    CoupledTorque c;
    c.ratio = overallRatio(p, gear);
    c.rpm_per_spin = rpmFromWheelSpeed(1.0, c.ratio, 1.0);
    c.throttle = std::clamp(throttle, 0.0, 1.0);
    c.limit_rpm = revLimit(p, gear);
    c.efficiency = p.efficiency;
    c.brake_per_rpm = p.engine_brake_nm / p.redline_rpm;
    // The curve's straight piece around this engine speed (flat outside
    // its points, as torqueAt).
    const std::vector<TorquePoint>& pts = *p.torque_curve;
    const double rpm = std::max(0.0, near_spin * c.rpm_per_spin);
    c.curve_nm = torqueAt(pts, rpm);
    if (pts.size() >= 2 && rpm > pts.front().rpm && rpm < pts.back().rpm) {
        std::size_t k = 1;
        while (pts[k].rpm <= rpm) ++k;
        c.curve_slope = (pts[k].torque_nm - pts[k - 1].torque_nm) / (pts[k].rpm - pts[k - 1].rpm);
        c.curve_nm = pts[k - 1].torque_nm - c.curve_slope * pts[k - 1].rpm;
    }
    return c;
}

double CoupledTorque::at(double spin) const {
    if (ratio == 0.0) return 0.0;
    const double rpm = std::max(0.0, spin * rpm_per_spin);
    double torque = 0.0;
    if (throttle > 0.0) torque = (curve_nm + curve_slope * rpm) * throttle * limiterFactor(rpm, limit_rpm);
    // Closed throttle (or past the limiter's band): engine braking. The
    // driveline's losses take from the drive and add to the braking.
    torque = torque > 0.0 ? torque * efficiency : -brake_per_rpm * rpm / efficiency;
    return torque * ratio;
}

double coupledWheelTorque(const DrivetrainParams& p, int gear, double throttle, double spin) {
    return coupledTorque(p, gear, throttle, spin).at(spin);
}

DrivetrainOutput stepDrivetrain(const DrivetrainParams& p, DrivetrainState& s,
                                const DrivetrainInput& in) {
    selectGear(p, s, in);
    DrivetrainOutput out;
    const double ratio = overallRatio(p, s.gear);
    const double throttle = std::clamp(in.throttle, 0.0, 1.0);
    const double dt = in.dt_s;
    const double tied = ratio == 0.0 ? 0.0 : tiedRpm(p, s.gear, in.driven_spin_rad_s);
    const bool shifting = s.shifting_s > 0.0;
    s.shifting_s = std::max(0.0, s.shifting_s - dt);
    const bool declutched = in.brake > 0.0 && throttle == 0.0;
    if (ratio == 0.0 || shifting || declutched || (tied < p.idle_rpm && throttle == 0.0)) {
        // Neutral, a shift under way, or the clutch open: the engine turns
        // free, toward the speed its throttle holds (idle closed, the
        // redline open) at the rate its torque over its inertia allows; the
        // limiter holds it below the redline.
        s.clutch_slipping = true;
        const double target = p.idle_rpm + throttle * (p.redline_rpm - p.idle_rpm);
        const double torque = throttle > 0.0 ? torqueAt(*p.torque_curve, s.rpm) * throttle
                                             : p.engine_brake_nm;
        const double step = torque / p.engine_inertia_kgm2 * dt * 60.0 / (2.0 * kPi);
        s.rpm += std::clamp(target - s.rpm, -step, step);
        // A shift is rev-matched: the engine meets the new gear's speed.
        if (shifting && tied >= p.idle_rpm) s.rpm = tied;
        s.rpm = std::clamp(s.rpm, p.idle_rpm, p.redline_rpm);
        s.limited = false;
        return out;
    }
    double engine_torque = 0.0;
    s.limited = false;
    if (tied >= p.idle_rpm) {
        // Clutch closed: the engine turns with the wheels.
        s.clutch_slipping = false;
        s.rpm = tied;
        if (throttle > 0.0) {
            const double limit = revLimit(p, s.gear);
            s.limited = limiterFactor(s.rpm, limit) < 1.0;
            // Halfway into the band: the soft limiter's torque there is half.
            out.limit_spin_rad_s = wheelSpeedFromRpm(limit * (1.0 + 0.5 * kLimiterBand), ratio, 1.0);
        }
        out.reflected_inertia_kgm2 = p.engine_inertia_kgm2 * ratio * ratio;
        out.wheel_torque_nm = coupledWheelTorque(p, s.gear, throttle, in.driven_spin_rad_s);
        return out;
    } else {
        // Clutch slipping (launch): the engine runs at its launch speed and
        // passes its torque until the wheels reach it through the gear.
        s.clutch_slipping = true;
        s.rpm = p.idle_rpm + throttle * (std::max(p.launch_rpm, p.idle_rpm) - p.idle_rpm);
        engine_torque = torqueAt(*p.torque_curve, s.rpm) * throttle;
        if (s.gear > 0) {
            out.clutch_spin_rad_s = wheelSpeedFromRpm(s.rpm, ratio, 1.0);
            out.coupled_inertia_kgm2 = p.engine_inertia_kgm2 * ratio * ratio;
        }
    }
    // Driveline losses: the wheels get less of the engine's drive, and the
    // engine's braking reaches them increased by the friction.
    engine_torque = engine_torque > 0.0 ? engine_torque * p.efficiency : engine_torque / p.efficiency;
    out.wheel_torque_nm = engine_torque * ratio;
    return out;
}

}  // namespace traction::physics
