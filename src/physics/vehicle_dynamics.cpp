#include "traction/physics/vehicle_dynamics.hpp"

#include <algorithm>
#include <cmath>

#include "traction/physics/tyre_model.hpp"

namespace traction::physics {

namespace {

// Below this speed of the patch along the tyre the steady slips divide by it
// instead (they bound how far the deflection may go past the curve's peak:
// at rest the deflection is a spring, and a spring holds), m/s.
constexpr double kSlipSpeedFloor = 1.0;
// The low-speed damping of the tyres' deflection springs: this share of the
// critical damping at rest (with the tyre's mass share), fading to none at
// kDampingFadeSpeed. At speed the relaxation itself damps them.
constexpr double kDampingRatio = 0.7;
constexpr double kDampingFadeSpeed = 3.0;
// ABS and traction control hold the normalised combined slip at this (0.95
// of the peak force on Ming's curve, its rising side) and never let the
// longitudinal one fall below 0.3 of it while the tyre corners.
constexpr double kAssistSlip = 0.72;
// ABS works above this speed of the patch, m/s (about 5 km/h, as a road
// car's: below it the wheels may lock).
constexpr double kAbsMinSpeed = 1.5;

struct Pre {
    double budget;          // μ_max·μ_road·F_z, N
    double inv_x, inv_y;    // 1/(σ_x·κ_max), 1/(σ_y·tan α_max), 1/m
    double cap_x, cap_y;    // the deflections at the peak, σ·κ_max and σ·tan α_max, m
    double damp_x, damp_y;  // critical-share damping at rest, N·s/m
};

// The longitudinal slip ratio ABS and traction control aim at with the
// lateral normalised slip `qy`.
double assistSlipRatio(double peak_slip_ratio, double qy) {
    const double t2 = kAssistSlip * kAssistSlip;
    return peak_slip_ratio * std::sqrt(std::max(t2 - qy * qy, 0.09 * t2));
}

}  // namespace

int substepsFor(double dt_s) {
    if (!(dt_s > 0.0)) return 1;
    return std::max(1, static_cast<int>(std::ceil(dt_s * kSubstepHz - 1e-9)));
}

TickResult integrateTick(const CarSetup& car, ChassisMotion motion, std::array<WheelMotion, 4>& wm) {
    const int n = substepsFor(car.dt_s);
    const double h = car.dt_s / n;
    const double inv_n = 1.0 / n;
    TickResult out;

    std::array<Pre, 4> pre{};
    int driven_count = 0;
    for (std::size_t i = 0; i < 4; ++i) {
        const WheelSetup& w = car.wheels[i];
        Pre& p = pre[i];
        p.budget = std::max(0.0, w.peak_mu * w.mu_road * w.load_n);
        p.cap_x = w.relax_long_m * w.peak_slip_ratio;
        p.cap_y = w.relax_lat_m * w.tan_peak_slip;
        p.inv_x = 1.0 / p.cap_x;
        p.inv_y = 1.0 / p.cap_y;
        // The deflection springs' stiffness at rest is 2·budget per unit
        // normalised slip (Ming's slope), N/m.
        const double m = std::max(w.mass_share_kg, 0.0);
        p.damp_x = 2.0 * kDampingRatio * std::sqrt(2.0 * p.budget * p.inv_x * m);
        p.damp_y = 2.0 * kDampingRatio * std::sqrt(2.0 * p.budget * p.inv_y * m);
        driven_count += w.driven ? 1 : 0;
    }
    const EngineLink& eng = car.engine;
    bool slipping = eng.mode == EngineLink::Mode::Slipping && driven_count > 0;
    bool coupled = eng.mode == EngineLink::Mode::Coupled && driven_count > 0;
    const bool front_driven = car.wheels[0].driven, rear_driven = car.wheels[2].driven;
    const double front_share = front_driven && rear_driven ? car.front_share : (front_driven ? 1.0 : 0.0);

    Vec2 vel = motion.velocity;  // in F0, the vehicle frame at the tick's start
    double yaw = motion.yaw_rate;
    double c = 1.0, s = 0.0, theta = 0.0;  // the body's rotation from F0
    Vec2 mean_vel;
    double mean_yaw = 0.0;
    std::array<double, 4> drive_prev{};  // last sub-step's half-shaft torques (ABS on driven wheels)
    std::array<double, 4> v_long{}, v_lat{};
    std::array<double, 4> qx_last{}, qy_last{};

    for (int k = 0; k < n; ++k) {
        const Vec2 vb{c * vel.x + s * vel.y, -s * vel.x + c * vel.y};  // body frame
        // The engine's torque this sub-step, from the driven wheels' mean spin.
        double mean_spin = 0.0;
        for (std::size_t i = 0; i < 4; ++i)
            if (car.wheels[i].driven) mean_spin += wm[i].spin_rad_s;
        if (driven_count > 0) mean_spin /= driven_count;
        if (slipping && (eng.close_spin_rad_s >= 0.0 ? mean_spin >= eng.close_spin_rad_s
                                                      : mean_spin <= eng.close_spin_rad_s)) {
            slipping = false;
            coupled = true;
            out.clutch_closed = true;
        }
        double engine_t = 0.0, inertia = 0.0;
        if (slipping) {
            engine_t = eng.slip_torque_nm * eng.drive_scale;
        } else if (coupled) {
            engine_t = coupledWheelTorque(*eng.params, eng.gear, eng.throttle, mean_spin);
            if (engine_t * (eng.gear < 0 ? -1.0 : 1.0) > 0.0) engine_t *= eng.drive_scale;
            inertia = eng.inertia_kgm2;
        }

        // Each tyre: its patch's velocity, its curve at the sub-step's
        // start, its lateral deflection (implicit relaxation) and the
        // response of its wheel and longitudinal deflection.
        std::array<WheelResponse, 4> resp{};
        std::array<double, 4> fy{}, cap_x_now{}, gain{};
        for (std::size_t i = 0; i < 4; ++i) {
            const WheelSetup& w = car.wheels[i];
            const Pre& p = pre[i];
            const double px = vb.x - yaw * w.offset_m.y, py = vb.y + yaw * w.offset_m.x;
            const double vl = w.cos_steer * px + w.sin_steer * py;
            const double vt = -w.sin_steer * px + w.cos_steer * py;
            v_long[i] = vl, v_lat[i] = vt;
            const Vec2 u = wm[i].deflection_m;
            const double qx = u.x * p.inv_x, qy = u.y * p.inv_y;
            const double g = p.budget * thesisCurveGain(qx * qx + qy * qy, w.slide_fraction);
            gain[i] = g;
            const double fade = std::max(0.0, 1.0 - std::fabs(vl) / kDampingFadeSpeed);
            const double speed = std::max(std::fabs(vl), kSlipSpeedFloor);
            // Lateral: du/dt = −v_lat − |v_long|·u/σ, implicit; no further
            // past the peak than the steady slip says.
            double uy = (u.y - h * vt) / (1.0 + h * std::fabs(vl) / w.relax_lat_m);
            const double lim_y = std::max(p.cap_y, w.relax_lat_m * std::fabs(vt) / speed);
            uy = std::clamp(uy, -lim_y, lim_y);
            const double cy = p.damp_y * fade;
            fy[i] = g * p.inv_y * uy + cy * (uy - u.y) / h;
            wm[i].deflection_m.y = uy;
            cap_x_now[i] = std::max(p.cap_x, w.relax_long_m * std::fabs(wm[i].spin_rad_s * w.radius_m - vl) / speed);
            resp[i] = wheelResponse(wm[i].spin_rad_s, u.x, vl, g * p.inv_x, p.damp_x * fade, w.relax_long_m,
                                    w.radius_m, w.inertia_kgm2, h);
            qx_last[i] = qx, qy_last[i] = qy;
        }

        // Brakes: the pedal's torque through ABS (select-low on a split
        // rear axle), the fixed brakes and rolling resistance.
        std::array<double, 4> friction{}, brake{};
        for (std::size_t i = 0; i < 4; ++i) {
            const WheelSetup& w = car.wheels[i];
            const double fixed = w.fixed_brake_nm + w.rolling_nm;
            double pedal = w.pedal_brake_nm;
            if (w.abs && pedal > 0.0 && std::fabs(v_long[i]) > kAbsMinSpeed) {
                const double kappa = assistSlipRatio(w.peak_slip_ratio, qy_last[i]);
                const double target = v_long[i] * (1.0 - kappa) / w.radius_m;
                pedal = absPedalTorque(resp[i], drive_prev[i], fixed, pedal, target);
            }
            brake[i] = pedal + w.fixed_brake_nm;
            friction[i] = pedal + fixed;
        }
        if (car.rear_select_low && car.wheels[2].abs && car.wheels[3].abs) {
            const double low = std::min(brake[2] - car.wheels[2].fixed_brake_nm, brake[3] - car.wheels[3].fixed_brake_nm);
            for (std::size_t i : {std::size_t{2}, std::size_t{3}}) {
                brake[i] = low + car.wheels[i].fixed_brake_nm;
                friction[i] = brake[i] + car.wheels[i].rolling_nm;
            }
        }

        // The driven wheels: the engine's torque through the differentials,
        // with the engine's inertia on their mean spin:
        //   J·(mean' − mean) = h·(T − Σ)
        // for the total Σ of the half-shaft torques, each axle's share of it
        // split by its differential. Every spin is affine in Σ (exactly, but
        // for a limited slip that starts or stops slipping: linearised
        // between Σ = T and T + 1).
        std::array<double, 4> drive{};
        if (driven_count > 0) {
            std::array<AxleWheels, 2> axle{};
            for (int a = 0; a < 2; ++a) {
                const std::size_t l = 2 * a, r = 2 * a + 1;
                AxleWheels& x = axle[a];
                x.left = resp[l], x.right = resp[r];
                x.left_friction = friction[l], x.right_friction = friction[r];
                // The Coulomb torques act against the spin they would have.
                const double sl = resp[l].spin(drive_prev[l]), sr = resp[r].spin(drive_prev[r]);
                x.left_sign = sl > 0.0 ? 1.0 : (sl < 0.0 ? -1.0 : 0.0);
                x.right_sign = sr > 0.0 ? 1.0 : (sr < 0.0 ? -1.0 : 0.0);
            }
            const auto spins = [&](double total, std::array<double, 4>& sp, std::array<double, 4>& half) {
                double mean = 0.0;
                for (int a = 0; a < 2; ++a) {
                    const std::size_t l = 2 * a, r = 2 * a + 1;
                    if (!car.wheels[l].driven) continue;
                    const double share = a == 0 ? front_share : 1.0 - front_share;
                    const AxleSpins x = axleSpins(car.differential, axle[a], 0.5 * share * total);
                    sp[l] = x.left, sp[r] = x.right;
                    half[l] = 0.5 * share * total + x.moved, half[r] = 0.5 * share * total - x.moved;
                    mean += x.left + x.right;
                }
                return mean / driven_count;
            };
            std::array<double, 4> sp{}, half{};
            const auto solve = [&](double t) {
                if (inertia <= 0.0) return t;
                const double m0 = spins(t, sp, half), m1 = spins(t + 1.0, sp, half) - m0;
                return (h * t - inertia * (m0 - mean_spin) + inertia * m1 * t) / (h + inertia * m1);
            };
            double total = solve(engine_t);
            // Traction control: no more of the engine's drive than keeps
            // every driven wheel at its slip target (the torque the spins are
            // affine in is found from the drive and none).
            if (eng.traction_control && engine_t != 0.0) {
                spins(total, sp, half);
                const std::array<double, 4> with = sp;
                const double none = solve(0.0);
                spins(none, sp, half);
                double keep = 1.0;
                for (std::size_t i = 0; i < 4; ++i) {
                    const WheelSetup& w = car.wheels[i];
                    if (!w.driven) continue;
                    const double d = engine_t > 0.0 ? 1.0 : -1.0;  // + drive forward
                    const double kappa = assistSlipRatio(w.peak_slip_ratio, qy_last[i]);
                    const double limit = (d * v_long[i] + kappa * std::max(std::fabs(v_long[i]), kSlipSpeedFloor)) / w.radius_m;
                    const double hi = d * with[i], lo = d * sp[i];
                    if (hi > limit && hi > lo) keep = std::min(keep, std::max(0.0, (limit - lo) / (hi - lo)));
                }
                if (keep < 1.0) total = solve(engine_t * keep);
            }
            spins(total, sp, half);
            for (std::size_t i = 0; i < 4; ++i) drive[i] = car.wheels[i].driven ? half[i] : 0.0;
        }

        // Each wheel's spin and deflection for its torques, its tyre's
        // force, the chassis's forces.
        Vec2 force;
        double torque = 0.0;
        for (std::size_t i = 0; i < 4; ++i) {
            const WheelSetup& w = car.wheels[i];
            const Pre& p = pre[i];
            const WheelResponse& r = resp[i];
            double net = coulombNetTorque(r, drive[i], friction[i]);
            double spin = r.spin(net);
            double ux = r.deflection(net);
            double fx = r.ke * ux + r.f0;
            // No further past the peak than the steady slip says: a capped
            // deflection's force is what the curve gives there, and the wheel
            // turns against that force (explicitly: it no longer depends on
            // the spin).
            if (std::fabs(ux) > cap_x_now[i]) {
                ux = std::clamp(ux, -cap_x_now[i], cap_x_now[i]);
                fx = gain[i] * p.inv_x * ux;
                const double g = h / w.inertia_kgm2;
                const double free_spin = wm[i].spin_rad_s + g * (drive[i] - w.radius_m * fx);
                spin = std::fabs(free_spin) <= g * friction[i] ? 0.0 : free_spin - g * friction[i] * (free_spin > 0.0 ? 1.0 : -1.0);
            }
            double f_y = fy[i];
            // Never past the friction circle (the low-speed damping could
            // ask for more): what is cut from the longitudinal force goes
            // back into the wheel's spin.
            const double f2 = fx * fx + f_y * f_y;
            if (f2 > p.budget * p.budget && f2 > 0.0) {
                const double cut = p.budget / std::sqrt(f2);
                spin += h / w.inertia_kgm2 * w.radius_m * fx * (1.0 - cut);
                fx *= cut, f_y *= cut;
            }
            wm[i].spin_rad_s = spin;
            wm[i].deflection_m.x = ux;
            drive_prev[i] = drive[i];
            // Soft ground's sinking drag acts on the car, outside the circle.
            const double fx_all = fx - w.sink_drag_n_per_mps * v_long[i];
            const Vec2 fb{w.cos_steer * fx_all - w.sin_steer * f_y, w.sin_steer * fx_all + w.cos_steer * f_y};
            force = force + fb;
            torque += cross(w.offset_m, fb);
            WheelTick& o = out.wheels[i];
            o.force_n = o.force_n + Vec2{fx_all, f_y} * inv_n;
            const Vec2 f0{c * fb.x - s * fb.y, s * fb.x + c * fb.y};
            o.ground_force_n = o.ground_force_n + f0 * inv_n;
            o.drive_nm += drive[i] * inv_n;
            o.brake_nm += brake[i] * inv_n;
            // Slope gravity on its mass share, at the tyre (a car straddling
            // a slope's edge feels part of it).
            const Vec2 g_body{c * w.slope_accel.x + s * w.slope_accel.y, -s * w.slope_accel.x + c * w.slope_accel.y};
            const Vec2 fg = g_body * w.mass_share_kg;
            force = force + fg;
            torque += cross(w.offset_m, fg);
            out.drive_nm += drive[i] * inv_n;
        }
        // Drag per axis of the vehicle frame (thesis §4.2).
        force = force + Vec2{car.drag_constant.x * vb.x * std::fabs(vb.x), car.drag_constant.y * vb.y * std::fabs(vb.y)};

        // The chassis, semi-implicitly: velocity first, then the rotation.
        const Vec2 a0{(c * force.x - s * force.y) / car.mass_kg, (s * force.x + c * force.y) / car.mass_kg};
        vel = vel + a0 * h;
        yaw += h * torque / car.yaw_inertia_kgm2;
        const double d = h * yaw;
        theta += d;
        // Rotate (c, s) by d: second order, |d| ≤ a few hundredths.
        const double cd = 1.0 - 0.5 * d * d;
        const double c2 = c * cd - s * d, s2 = s * cd + c * d;
        c = c2, s = s2;
        mean_vel = mean_vel + vel * inv_n;
        mean_yaw += yaw * inv_n;
    }

    out.end = {vel, yaw};
    out.mean = {mean_vel, mean_yaw};
    out.heading_change_rad = theta;
    Vec2 ground;
    for (std::size_t i = 0; i < 4; ++i) {
        const WheelSetup& w = car.wheels[i];
        WheelTick& o = out.wheels[i];
        ground = ground + o.ground_force_n;
        const double vl = v_long[i], vt = v_lat[i];
        o.slip_angle_rad = (vl == 0.0 && vt == 0.0) ? 0.0 : std::atan2(vt, std::fabs(vl));
        const double slip = wm[i].spin_rad_s * w.radius_m - vl;
        o.slip_ratio = slip / std::max(std::fabs(vl), 1.0);
        o.slip_speed_mps = std::sqrt(slip * slip + vt * vt);
        const Pre& p = pre[i];
        const double qx = wm[i].deflection_m.x * p.inv_x, qy = wm[i].deflection_m.y * p.inv_y;
        o.normalised_slip = std::sqrt(qx * qx + qy * qy);
        o.long_past_peak = std::fabs(qx) > 1.0;
    }
    out.ground_accel = ground * (1.0 / car.mass_kg);
    return out;
}

}  // namespace traction::physics
