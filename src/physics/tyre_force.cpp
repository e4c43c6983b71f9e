#include "traction/physics/tyre_force.hpp"

#include <algorithm>
#include <cmath>

#include "traction/physics/constants.hpp"
#include "traction/physics/traction_budget.hpp"
#include "traction/physics/turning.hpp"
#include "traction/physics/tyre_curve.hpp"

namespace traction::physics {

namespace {

// The budget, the lateral force and the room the circle leaves for the
// longitudinal one, for a rolling tyre with slip angle `alpha`
// (tyreSlipAngle of its patch velocity: the caller has it already).
struct Lateral {
    double budget, fy, room;
};

Lateral lateralDemand(const TyreInput& in, double alpha) {
    const double load = std::max(in.load_n, 0.0);
    const double budget = maxTyreForce(adhesion(in.peak_mu, in.mu_road), load);  // decision 2
    const double speed = std::sqrt(in.v_long_mps * in.v_long_mps + in.v_lat_mps * in.v_lat_mps);
    // The slip curve, times μ_road and load (decision 6); near rest it fades
    // into static grip, and never past the stick force.
    const double curve =
        std::fabs(lateralCurve(alpha, in.peak_mu, in.peak_slip_rad, in.slide_fraction)) * in.mu_road * load;
    const double limit = std::max(curve, budget * std::max(0.0, 1.0 - speed / kStaticGripSpeed));
    const double fy = sign(in.stick_n.y) * std::min(std::fabs(in.stick_n.y), limit);
    return {budget, fy, std::sqrt(std::max(0.0, budget * budget - fy * fy))};
}

// Caps a component of a sliding tyre's force that resists the patch's motion
// at the force that stops the patch: a locked wheel must not push a car
// backwards at the end of a slide. A component that drives (a spinning
// wheel's traction) is not capped.
double capResisting(double f, double stick, double v) {
    const bool resists = (v > 0.0 && f < 0.0) || (v < 0.0 && f > 0.0);
    return resists && std::fabs(f) > std::fabs(stick) ? sign(f) * std::fabs(stick) : f;
}

}  // namespace


double integrateSpin(double spin, double force, double r, double dt, double inertia, double lock,
                     double coupled) {
    const double dspin = force * r * dt / inertia;
    if (!(force > 0.0) || !(lock > 0.0) || spin >= lock || spin + dspin <= lock) return spin + dspin;
    const double used = (lock - spin) / dspin;  // the impulse's share that reaches the lock
    return lock + (1.0 - used) * force * r * dt / coupled;
}

double tractionControlDrive(const TyreInput& in) {
    const double room = lateralDemand(in, tyreSlipAngle(in.v_long_mps, in.v_lat_mps)).room * 0.95;
    return std::clamp(in.drive_force_n, -room, room);
}

double absBrakeLimit(const TyreInput& in) {
    if (slidesThisTick(in)) return 0.0;
    const double room = lateralDemand(in, tyreSlipAngle(in.v_long_mps, in.v_lat_mps)).room * 0.95;
    // Braking acts against the patch's motion; a drive the same way as that
    // motion leaves the brakes more room, one against it less.
    const double along = in.v_long_mps >= 0.0 ? 1.0 : -1.0;
    return std::max(0.0, room + along * in.drive_force_n);
}

TyreOutput solveTyre(const TyreInput& in) {
    TyreOutput out;
    const double r = in.radius_m;
    const double step = r * in.dt_s / in.spin_inertia_kgm2;  // spin change per N of torque force, rad/s
    out.slip_angle_rad = tyreSlipAngle(in.v_long_mps, in.v_lat_mps);
    double drive = in.drive_force_n;

    const bool sliding = slidesThisTick(in);
    const double slip = in.spin_rad_s * r - in.v_long_mps;  // + spinning, − locking
    const double rolling_n = std::max(in.rolling_n, 0.0);
    const auto spinAfter = [&](double spin0, double force) {
        return integrateSpin(spin0, force, r, in.dt_s, in.spin_inertia_kgm2, in.clutch_spin_rad_s,
                             in.coupled_inertia_kgm2);
    };
    // The rev limiter cuts as the engine reaches its limit, within the tick:
    // a spin the drive raised in its own direction stops at the limit spin
    // (or where it started, if it was past it already: the road, not the
    // engine, turns it there).
    const auto limited = [&](double spin0, double spin) {
        const double d = sign(drive);
        if (d == 0.0 || !(in.drive_spin_limit_rad_s < 1.0 / 0.0) || d * spin <= d * spin0) return spin;
        const double cap = std::max(in.drive_spin_limit_rad_s, d * spin0);
        return d * std::min(d * spin, cap);
    };

    if (!sliding) {
        // Rolling: the wheel turns with the road; the thesis's demands.
        const Lateral lat = lateralDemand(in, out.slip_angle_rad);
        out.budget_n = lat.budget;
        if (in.traction_control) drive = std::clamp(drive, -lat.room * 0.95, lat.room * 0.95);
        // Brakes and rolling resistance (shared out by shareResistance) only
        // resist, as much as keeps the patch from moving. Rolling resistance
        // (and mud's sinking drag) is not tyre friction: it takes the first
        // share and acts outside the friction circle; the brakes are the rest.
        const double rolling = std::clamp(in.resistive_n, -rolling_n, rolling_n);
        double resistive = in.resistive_n - rolling;
        if (in.abs && in.brake_capacity_n > 0.0) {
            // ABS: release the brakes just enough to stay inside the circle,
            // so the wheel keeps rolling and the tyre keeps its lateral grip.
            // The brake force that would put the demand on the circle; ABS
            // only ever lets the brakes off (same direction, never more).
            const double lim = lat.room * 0.95;
            const double wanted = std::clamp(drive + resistive, -lim, lim) - drive;
            resistive = sign(wanted) == sign(resistive)
                            ? sign(resistive) * std::min(std::fabs(wanted), std::fabs(resistive))
                            : 0.0;
        }
        const double fx = drive + resistive;
        const BudgetResult b = applyFrictionCircle({fx, lat.fy}, lat.budget);
        out.force_n = {b.force.x + rolling, b.force.y};
        out.saturated = b.saturated;
        double spin = in.v_long_mps / r;
        if (b.saturated) {
            // What the road could not take goes into the wheel's spin: it
            // speeds up (drive) or slows down (brakes) relative to the road,
            // building up over the saturated ticks.
            const double excess = fx - b.force.x;
            // A wheel that slid last tick and regrips (its slip under
            // kRegripSlip) starts from the slip it really has, not from none:
            // otherwise a wheel braked just past its budget loses the slip it
            // built each time the car's own deceleration closes the gap, and
            // at 60 Hz it flickers between locked and rolling every tick.
            const double carried = in.sliding ? in.spin_rad_s * r - in.v_long_mps : in.rolling_slip_mps;
            const double kept = sign(carried) == sign(excess) ? carried : 0.0;
            double built = spinAfter((in.v_long_mps + kept) / r, excess) * r - in.v_long_mps;
            // Brakes stop a wheel; they never turn it backwards.
            if (sign(excess) == -sign(in.v_long_mps) && std::fabs(built) > std::fabs(in.v_long_mps))
                built = -in.v_long_mps;
            spin = (in.v_long_mps + built) / r;
            if (excess * drive > 0.0) {
                spin = limited(in.v_long_mps / r, spin);
                built = spin * r - in.v_long_mps;
            }
            out.sliding = std::fabs(built) >= slideSlip(in);
            out.rolling_slip_mps = out.sliding ? 0.0 : built;
        }
        out.spin_rad_s = spin;
    } else {
        // Sliding: the patch slips over the ground at (v_long − ω·r, v_lat);
        // the combined slip curve, past its peak, acts against that slip
        // (the friction circle of a sliding tyre). A locked wheel therefore
        // has no steering, a spinning one little lateral grip, and both get
        // less than the peak: the sliding adhesion.
        const double load = std::max(in.load_n, 0.0);
        out.budget_n = maxTyreForce(adhesion(in.peak_mu, in.mu_road), load);
        const double kappa = slip / std::max(std::fabs(in.v_long_mps), 1.0);
        const double mu = combinedSlipMu(kappa, std::fabs(out.slip_angle_rad), in.peak_mu,
                                         in.peak_slip_ratio, in.peak_slip_rad, in.slide_fraction);
        const double budget = mu * in.mu_road * load;
        const Vec2 s{in.v_long_mps - in.spin_rad_s * r, in.v_lat_mps};
        const double s_len = s.length();
        Vec2 f = s_len > 0.0 ? s * (-budget / s_len) : Vec2{};
        const double road_x = f.x;  // what turns the wheel: friction, not rolling resistance
        const double rolling_x = std::clamp(in.resistive_n, -rolling_n, rolling_n);
        f.x += rolling_x;
        // Only a wheel locked or turning with the ground (ω·v ≥ 0) has its
        // resisting force capped: one spinning against the car's motion drives
        // it (a burnout while rolling back, or a car against a wall bouncing
        // back at 10⁻⁵ m/s), and capping that at the tiny stop force took
        // its traction away every other tick, which let the spinning wheel
        // run on past the limiter.
        const bool drives = in.spin_rad_s * in.v_long_mps < 0.0;
        out.force_n = {drives ? f.x : capResisting(f.x, in.stick_n.x, in.v_long_mps),
                       capResisting(f.y, in.stick_n.y, in.v_lat_mps)};
        out.saturated = true;
        if (in.traction_control) drive = 0.0;  // cut the engine until the wheel grips
        // Wheel spin: drive torque against the road's reaction, then brakes,
        // which stop the wheel but never turn it backwards. ABS lets go.
        // Rolling resistance is a moment against the wheel's own spin (the
        // tyre's hysteresis): it slows a spinning wheel as its friction
        // does. (It was taken off the friction instead, which helped a
        // wheel spin: on grass a spinning wheel found its balance with the
        // drive at 0.26 μ and never gripped again; issue 20.)
        const double brake = in.abs ? 0.0 : in.brake_capacity_n;
        const double friction_x = std::clamp(out.force_n.x - rolling_x, -std::fabs(road_x), std::fabs(road_x));
        const double free_spin = limited(
            in.spin_rad_s, spinAfter(in.spin_rad_s, drive - friction_x - sign(in.spin_rad_s) * std::fabs(rolling_x)));
        const double brake_step = brake * step;
        double spin = std::fabs(free_spin) <= brake_step
                          ? 0.0
                          : free_spin - sign(free_spin) * brake_step;
        const double slip_after = spin * r - in.v_long_mps;
        const bool regrip = sign(slip_after) != sign(slip) || std::fabs(slip_after) < slideSlip(in);
        if (regrip) spin = in.v_long_mps / r;
        out.sliding = !regrip;
        out.spin_rad_s = spin;
    }
    out.drive_used_n = drive;
    out.slip_ratio = (out.spin_rad_s * r - in.v_long_mps) / std::max(std::fabs(in.v_long_mps), 1.0);
    return out;
}

void shareResistance(const double* hold_n, const double* capacity_n, double* out_n, int count) {
    double leftover = 0.0;
    for (int i = 0; i < count; ++i) {
        out_n[i] = std::clamp(hold_n[i], -capacity_n[i], capacity_n[i]);
        leftover += hold_n[i] - out_n[i];
    }
    if (leftover == 0.0) return;
    // Spare capacity in the leftover's direction.
    double spare_total = 0.0;
    for (int i = 0; i < count; ++i)
        spare_total += std::max(0.0, capacity_n[i] - sign(leftover) * out_n[i]);
    if (spare_total <= 0.0) return;
    const double take = std::min(std::fabs(leftover), spare_total) / spare_total;
    for (int i = 0; i < count; ++i)
        out_n[i] += sign(leftover) * take * std::max(0.0, capacity_n[i] - sign(leftover) * out_n[i]);
}

}  // namespace traction::physics
