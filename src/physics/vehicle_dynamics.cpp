#include "traction/physics/vehicle_dynamics.hpp"

#include <algorithm>
#include <cmath>

#include "traction/physics/magic_formula.hpp"
#include "traction/physics/turning.hpp"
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
// A deflection this close to the peak (|q|² ≥ this) is held there: the tyre slides.
constexpr double kAtPeak = 1.0 - 1e-9;
// The Magic Formula's: a deflection this near its peak (|q|) slides when the
// steady slip is past the peak (the peak moves with the load: a load change
// of a tick moves it a few per cent at the most).
constexpr double kMfNearPeak = 0.95;

// What a wheel keeps for the whole tick (its setup turned into the
// sub-steps' factors).
struct Pre {
    double lx, ly;             // the patch's speed along and across the tyre per rad/s of yaw
    double ox, oy, cs, sn;     // offset and road-wheel angle
    double budget;             // μ_max·μ_road·F_z, N (the Magic Formula's: lateral, D_y)
    double budget_x;           // the longitudinal peak force, N (the thesis's: budget; the Magic Formula's D_x)
    double k0x, k0y;           // the force per unit normalised deflection at none, N (the thesis's 2·budget)
    double inv_x, inv_y;       // 1/(σ_x·κ_max), 1/(σ_y·tan α_max), 1/m
    double cap_x, cap_y;       // the deflections at the peak, σ·κ_max and σ·tan α_max, m
    double hs_x, hs_y;         // h/σ_x, h/σ_y
    double damp_x, damp_y;     // the deflection springs' damping at rest, N·s/m (when slow)
    double r, g, ghr, ghr2;    // radius; h/I; g·h·r; g·h·r²
    double slide, sink, inv_kx, inv_ty;  // slide fraction; sinking drag; 1/κ_max, 1/tan α_max
    double pedal, fixed, rolling;  // N·m
};

// The longitudinal slip ratio ABS and traction control aim at with the
// lateral normalised slip `qy`.
double assistSlipRatio(double peak_slip_ratio, double qy) {
    const double t2 = kAssistSlip * kAssistSlip;
    return peak_slip_ratio * std::sqrt(std::max(t2 - qy * qy, 0.09 * t2));
}

double signOf(double v) { return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0); }

}  // namespace

int substepsFor(double dt_s) {
    if (!(dt_s > 0.0)) return 1;
    return std::max(1, static_cast<int>(std::ceil(dt_s * kSubstepHz - 1e-9)));
}

namespace {

// The engine's link and the driven wheels of a tick, and the solve of one
// sub-step's drive: the engine's torque through the differentials to the
// half-shafts, with the engine's inertia J on the driven wheels' mean spin,
//   J·(mean' − mean) = h·(T − Σ),
// for the total Σ of the half-shaft torques. Every spin is affine in Σ
// (exactly, but for a limited slip that starts or stops slipping: then
// linearised between Σ = T and T + 1). The Coulomb torques of the brakes and
// rolling resistance act against the spin each wheel would have with the
// last sub-step's drive.
struct Drive {
    const CarSetup& car;
    double h;
    bool front, rear;          // which axles are driven
    double front_share;
    int count;
    double inv_count;
    bool one_open_axle;        // a single open axle: the closed form
    std::size_t dl, dr;        // its wheels

    double mean(const std::array<WheelMotion, 4>& wm) const {
        double sum = 0.0;
        for (std::size_t i = 0; i < 4; ++i)
            if (car.wheels[i].driven) sum += wm[i].spin_rad_s;
        return sum * inv_count;
    }

    // Fills drive[] (half-shaft torques) and spin[] (the driven wheels'
    // spins) for the engine torque T (at the driven wheels together) and
    // inertia J.
    void solve(double engine_t, double inertia, double cap, double mean_spin, const std::array<WheelResponse, 4>& resp,
               const std::array<double, 4>& friction, const std::array<double, 4>& spin_now,
               const std::array<double, 4>& v_long, const std::array<double, 4>& qy, std::array<double, 4>& drive) const {
        std::array<double, 4> sp{};
        std::array<AxleWheels, 2> axle;
        std::array<double, 4> a0{};
        double m0 = 0.0, m1 = 0.0;
        // The way each wheel turns, which its Coulomb torques act against (a
        // wheel at rest: the way this sub-step's drive would turn it).
        std::array<double, 4> turn{};
        for (std::size_t i = 0; i < 4; ++i) {
            if (!car.wheels[i].driven) continue;
            const double share = 0.5 * (i < 2 ? front_share : 1.0 - front_share);
            turn[i] = signOf(spin_now[i]);
            if (turn[i] == 0.0) turn[i] = signOf(resp[i].spin(share * engine_t));
        }
        if (one_open_axle) {
            a0[dl] = resp[dl].spin(-friction[dl] * turn[dl]);
            a0[dr] = resp[dr].spin(-friction[dr] * turn[dr]);
            m0 = 0.5 * (a0[dl] + a0[dr]);
            m1 = 0.25 * (resp[dl].w1 + resp[dr].w1);
        } else {
            for (std::size_t a = 0; a < 2; ++a) {
                const std::size_t l = 2 * a, r = l + 1;
                axle[a] = {resp[l], resp[r], friction[l], friction[r], turn[l], turn[r]};
            }
        }
        const auto spins = [&](double total) {  // the general case: mean spin for Σ = total
            double mean = 0.0;
            for (std::size_t a = 0; a < 2; ++a) {
                const std::size_t l = 2 * a, r = l + 1;
                if (!car.wheels[l].driven) continue;
                const double half = 0.5 * (a == 0 ? front_share : 1.0 - front_share) * total;
                const AxleSpins x = axleSpins(car.differential, axle[a], half);
                sp[l] = x.left, sp[r] = x.right;
                drive[l] = half + x.moved, drive[r] = half - x.moved;
                mean += x.left + x.right;
            }
            return mean * inv_count;
        };
        const auto total = [&](double t) {
            if (inertia <= 0.0) return t;
            double sum;
            if (one_open_axle) {
                sum = (h * t - inertia * (m0 - mean_spin)) / (h + inertia * m1);
            } else {
                m0 = spins(t), m1 = spins(t + 1.0) - m0;
                sum = (h * t - inertia * (m0 - mean_spin) + inertia * m1 * t) / (h + inertia * m1);
            }
            return std::clamp(sum, -cap, cap);  // past it the clutch slips
        };
        const auto apply = [&](double sum) {
            if (!one_open_axle) return void(spins(sum));
            drive[dl] = drive[dr] = 0.5 * sum;
            sp[dl] = a0[dl] + resp[dl].w1 * 0.5 * sum;
            sp[dr] = a0[dr] + resp[dr].w1 * 0.5 * sum;
        };
        double sum = total(engine_t);
        // Traction control: no more of the engine's drive than keeps every
        // driven wheel at its slip target (the spins are affine in the
        // drive: found from the drive and none).
        if (car.engine.traction_control && engine_t != 0.0) {
            apply(sum);
            const std::array<double, 4> with = sp;
            apply(total(0.0));
            const double d = engine_t > 0.0 ? 1.0 : -1.0;  // + drive forward
            double keep = 1.0;
            for (std::size_t i = 0; i < 4; ++i) {
                const WheelSetup& w = car.wheels[i];
                if (!w.driven) continue;
                const double kappa = assistSlipRatio(w.peak_slip_ratio, qy[i]);
                const double limit = (d * v_long[i] + kappa * std::max(std::fabs(v_long[i]), kSlipSpeedFloor)) / w.radius_m;
                const double hi = d * with[i], lo = d * sp[i];
                if (hi > limit && hi > lo) keep = std::min(keep, std::max(0.0, (limit - lo) / (hi - lo)));
            }
            if (keep < 1.0) sum = total(engine_t * keep);
        }
        apply(sum);
    }
};

}  // namespace

TickResult integrateTick(const CarSetup& car, ChassisMotion motion, std::array<WheelMotion, 4>& wm) {
    const int n = substepsFor(car.dt_s);
    const double h = car.dt_s / n;
    const double inv_h = 1.0 / h;
    const double inv_n = 1.0 / n;
    TickResult out;

    std::array<Pre, 4> pre;
    std::array<double, 4> friction0;  // brakes and rolling resistance without ABS, N·m
    // The tyre's curve: the thesis's (null) or the Magic Formula's tables.
    const MagicFormulaTables* const mf = car.magic_formula;
    int driven_count = 0;
    bool any_abs = false;
    Vec2 slope_sum;                // Σ m·g_slope, F0, N
    double slope_cross = 0.0, slope_dot = 0.0;  // Σ m·(o × g), Σ m·(o · g): the slope's torque at a rotation θ
    for (std::size_t i = 0; i < 4; ++i) {
        const WheelSetup& w = car.wheels[i];
        Pre& p = pre[i];
        p.ox = w.offset_m.x, p.oy = w.offset_m.y, p.cs = w.cos_steer, p.sn = w.sin_steer;
        p.lx = p.sn * p.ox - p.cs * p.oy;
        p.ly = p.cs * p.ox + p.sn * p.oy;
        // (A NaN grip stays NaN: the caller holds a car whose forces are not
        // finite, where std::max would have read it as no grip.)
        const double budget = w.peak_mu * w.mu_road * w.load_n;
        p.budget = budget < 0.0 ? 0.0 : budget;
        if (mf) {
            // The Magic Formula's longitudinal peak D_x and both slopes at
            // no slip (a share of D: C·z, magic_formula.hpp).
            const double bx = w.peak_mu_long * w.mu_road * w.load_n;
            p.budget_x = bx < 0.0 ? 0.0 : bx;
            p.k0x = mf->rise_at_zero[0] * p.budget_x;
            p.k0y = mf->rise_at_zero[1] * p.budget;
        } else {
            p.budget_x = p.budget;
            p.k0x = p.k0y = 2.0 * p.budget;  // Ming's curve: slope 2 in normalised slip
        }
        p.cap_x = w.relax_long_m * w.peak_slip_ratio;
        p.cap_y = w.relax_lat_m * w.tan_peak_slip;
        p.inv_x = 1.0 / p.cap_x;
        p.inv_y = 1.0 / p.cap_y;
        p.hs_x = h / w.relax_long_m;
        p.hs_y = h / w.relax_lat_m;
        p.damp_x = p.damp_y = -1.0;  // worked out when first needed
        p.r = w.radius_m;
        p.g = h / w.inertia_kgm2;
        p.ghr = p.g * h * p.r;
        p.ghr2 = p.ghr * p.r;
        p.slide = w.slide_fraction;
        p.sink = w.sink_drag_n_per_mps;
        p.inv_kx = 1.0 / w.peak_slip_ratio, p.inv_ty = 1.0 / w.tan_peak_slip;
        p.pedal = w.pedal_brake_nm, p.fixed = w.fixed_brake_nm, p.rolling = w.rolling_nm;
        friction0[i] = p.pedal + p.fixed + p.rolling;
        driven_count += w.driven ? 1 : 0;
        any_abs = any_abs || (w.abs && w.pedal_brake_nm > 0.0);
        const Vec2 fg = w.slope_accel * w.mass_share_kg;
        slope_sum = slope_sum + fg;
        slope_cross += cross(w.offset_m, fg);
        slope_dot += dot(w.offset_m, fg);
    }
    const EngineLink& eng = car.engine;
    bool slipping = eng.mode == EngineLink::Mode::Slipping && driven_count > 0;
    bool coupled = eng.mode == EngineLink::Mode::Coupled && driven_count > 0;
    Drive dv{car, h, car.wheels[0].driven, car.wheels[2].driven, 0.0, driven_count,
             driven_count > 0 ? 1.0 / driven_count : 0.0, false, 0, 1};
    dv.front_share = dv.front && dv.rear ? car.front_share : (dv.front ? 1.0 : 0.0);
    dv.one_open_axle = car.differential.type == DifferentialType::Open && driven_count == 2 && dv.front != dv.rear;
    dv.dl = dv.front ? 0 : 2, dv.dr = dv.dl + 1;
    CoupledTorque engine_curve;
    if (eng.params && driven_count > 0)
        engine_curve = coupledTorque(*eng.params, eng.gear, eng.throttle, coupled ? dv.mean(wm) : eng.close_spin_rad_s);
    const double engine_dir = eng.gear < 0 ? -1.0 : 1.0;
    const Vec2 outside{slope_sum.x + car.external_force_n.x, slope_sum.y + car.external_force_n.y};
    const double hm = h / car.mass_kg, hi = h / car.yaw_inertia_kgm2;

    Vec2 vel = motion.velocity;  // in F0, the vehicle frame at the tick's start
    double yaw = motion.yaw_rate;
    double c = 1.0, s = 0.0, theta = 0.0;  // the body's rotation from F0
    Vec2 mean_vel, ground;
    double mean_yaw = 0.0;
    std::array<double, 4> drive_prev{}, v_long{}, v_lat{}, qy_last{};
    std::array<double, 4> force_x{}, force_y{}, drive_sum{}, brake_sum{};
    // The wheels' state, local for the tick (written back at its end: the
    // compiler need not fear that a store to it changes the setup).
    std::array<WheelMotion, 4> wl = wm;

    for (int k = 0; k < n; ++k) {
        const double vbx = c * vel.x + s * vel.y, vby = c * vel.y - s * vel.x;  // body frame

        // Each tyre: its patch's velocity, its curve at the sub-step's
        // start, its lateral deflection (implicit relaxation) and the
        // response of its wheel and longitudinal deflection.
        std::array<WheelResponse, 4> resp;
        std::array<double, 4> fy, gain, gain_x;  // the force per unit normalised deflection, N: across, along
        for (std::size_t i = 0; i < 4; ++i) {
            Pre& p = pre[i];
            const double vl = p.cs * vbx + p.sn * vby + yaw * p.lx;
            const double vt = p.cs * vby - p.sn * vbx + yaw * p.ly;
            v_long[i] = vl, v_lat[i] = vt;
            double ux = wl[i].deflection_m.x;
            const double uy0 = wl[i].deflection_m.y;
            double qx = ux * p.inv_x, qy = uy0 * p.inv_y;
            qy_last[i] = qy;
            const double q2 = qx * qx + qy * qy;
            const double speed = std::fabs(vl);
            // The force per unit normalised deflection: the curve's rising
            // side, and past the peak (the deflection held there) its fall
            // with the steady slip.
            // (The Magic Formula's: each direction's curve at the
            // combined normalised slip, its ellipse; the thesis's one
            // curve for both, its circle.)
            double g, gx;
            if (mf) {
                const double sq = std::sqrt(q2);
                g = p.budget * mf->riseGain(1, sq);
                gx = p.budget_x * mf->riseGain(0, sq);
            } else {
                g = gx = p.budget * thesisRisingGain(q2);
            }
            double uy, f_y, ke = 0.0, f0;
            // The Magic Formula's peak slips follow the load from tick to
            // tick, so a deflection held at last tick's peak may sit just
            // inside this tick's: near it (|q| ≥ kMfNearPeak) with the
            // steady slip past the peak, the patch is still sliding.
            const bool near_peak = q2 >= kAtPeak || (mf && q2 >= kMfNearPeak * kMfNearPeak);
            double spin_slip = 0.0, inv_speed = 0.0, p2 = 0.0;
            if (near_peak) {
                spin_slip = wl[i].spin_rad_s * p.r - vl;
                inv_speed = 1.0 / std::max(speed, kSlipSpeedFloor);
                const double px = spin_slip * inv_speed * p.inv_kx, py = vt * inv_speed * p.inv_ty;
                p2 = px * px + py * py;
            }
            if (q2 >= kAtPeak || (near_peak && p2 > 1.0)) {
                // At the peak. Sliding (the steady slip past it): the force
                // falls with the steady slip and acts against the patch's
                // slip velocity (a sliding tyre's friction opposes its
                // sliding: a locked wheel does not steer), the deflection
                // held at the peak along it; else the deflection relaxes
                // back. The wheel turns against that force (explicit: it no
                // longer grows with the slip).
                if (p2 > 1.0) {
                    if (mf) {
                        // The Magic Formula's own fall past the peak (its
                        // C and E; the ground's sliding adhesion is the
                        // thesis curve's), from the peak's force.
                        const double inv_p = 1.0 / std::sqrt(p2);
                        g = p.budget * mf->slideFactor(1, inv_p);
                        gx = p.budget_x * mf->slideFactor(0, inv_p);
                    } else {
                        g *= thesisSlidingFactor(p2, p.slide);
                        gx = g;
                    }
                    const double slip = std::sqrt(spin_slip * spin_slip + vt * vt);
                    if (slip > 0.0) qx = spin_slip / slip, qy = -vt / slip;
                    ux = qx * p.cap_x;
                    uy = qy * p.cap_y;
                    f_y = g * qy;
                } else {
                    uy = (uy0 - h * vt) / (1.0 + p.hs_y * speed);
                    f_y = g * p.inv_y * uy;
                }
                f0 = gx * qx;
            } else {
                // Within the peak the wheel and its deflection are solved
                // together with the curve's secant stiffness at the
                // sub-step's start (implicit: the wheel is stiff against its
                // tyre there). Lateral: du/dt = −v_lat − |v_long|·u/σ,
                // implicit (the combined deflection is held at the peak
                // after the solve).
                uy = (uy0 - h * vt) / (1.0 + p.hs_y * speed);
                f_y = g * p.inv_y * uy;
                ke = gx * p.inv_x, f0 = 0.0;
                if (speed < kDampingFadeSpeed) {
                    // Low-speed damping of the deflection springs: this share
                    // of their critical damping with the tyre's mass share,
                    // against the car's motion on them: across the tyre, and
                    // along it only while the wheel is braked (its spin held,
                    // the car rocks on the spring; a free wheel turns with
                    // it, and a damper there would hold the wheel to the road
                    // like a brake).
                    if (p.damp_x < 0.0) {
                        const double m = std::max(car.wheels[i].mass_share_kg, 0.0);
                        p.damp_x = p.pedal + p.fixed > 0.0 ? 2.0 * kDampingRatio * std::sqrt(p.k0x * p.inv_x * m) : 0.0;
                        p.damp_y = 2.0 * kDampingRatio * std::sqrt(p.k0y * p.inv_y * m);
                    }
                    const double fade = (1.0 - speed / kDampingFadeSpeed) * inv_h;
                    f_y += p.damp_y * fade * (uy - uy0);
                    ke += p.damp_x * fade;
                    f0 = -p.damp_x * fade * ux;
                }
            }
            gain[i] = g;
            gain_x[i] = gx;
            fy[i] = f_y;
            wl[i].deflection_m.y = uy;
            resp[i] = wheelResponse(wl[i].spin_rad_s, ux, vl, ke, f0, p.hs_x, p.r, p.g, h);
        }

        // Brakes: the pedal's torque through ABS (select-low on a split rear
        // axle), the fixed brakes and rolling resistance.
        std::array<double, 4> friction = friction0;
        std::array<double, 4> pedal{pre[0].pedal, pre[1].pedal, pre[2].pedal, pre[3].pedal};
        if (any_abs) {
            for (std::size_t i = 0; i < 4; ++i) {
                const WheelSetup& w = car.wheels[i];
                const Pre& p = pre[i];
                if (!w.abs || !(p.pedal > 0.0) || !(std::fabs(v_long[i]) > kAbsMinSpeed)) continue;
                const double kappa = assistSlipRatio(w.peak_slip_ratio, qy_last[i]);
                const double target = v_long[i] * (1.0 - kappa) / p.r;
                pedal[i] = absPedalTorque(resp[i], drive_prev[i], p.fixed + p.rolling, p.pedal, target);
            }
            if (car.rear_select_low && car.wheels[2].abs && car.wheels[3].abs) pedal[2] = pedal[3] = std::min(pedal[2], pedal[3]);
            for (std::size_t i = 0; i < 4; ++i) friction[i] = pedal[i] + pre[i].fixed + pre[i].rolling;
        }

        // The engine's torque this sub-step, from the driven wheels' mean
        // spin (a slipping clutch closes where the wheels reach the engine).
        std::array<double, 4> drive{};
        const std::array<double, 4> spin_now{wl[0].spin_rad_s, wl[1].spin_rad_s, wl[2].spin_rad_s, wl[3].spin_rad_s};
        const bool driving = slipping || coupled;
        double engine_t = 0.0, inertia = 0.0, mean_spin = 0.0;
        if (driving) {
            mean_spin = dv.mean(wl);
            if (slipping && (eng.close_spin_rad_s >= 0.0 ? mean_spin >= eng.close_spin_rad_s
                                                          : mean_spin <= eng.close_spin_rad_s)) {
                slipping = false;
                coupled = true;
                out.clutch_closed = true;
            }
            if (slipping) {
                engine_t = eng.slip_torque_nm * eng.drive_scale;
            } else {
                engine_t = engine_curve.at(mean_spin);
                if (engine_t * engine_dir > 0.0) engine_t *= eng.drive_scale;
                inertia = eng.inertia_kgm2;
            }
            dv.solve(engine_t, inertia, eng.clutch_capacity_nm, mean_spin, resp, friction, spin_now, v_long, qy_last, drive);
        }

        // Each wheel's spin and deflection for its torques (the Coulomb
        // torque holding a wheel exactly at rest where it can). A gripping
        // tyre whose deflection this takes past the peak slides within the
        // sub-step: its force is the peak's, and the wheel turns against
        // that (a driven one's drive is solved again with what the wheels
        // really do: an open axle's wheel that grips and one that spins must
        // share the engine's torque as they will turn).
        std::array<double, 4> spin_new, ux_new;
        const auto settle = [&](std::size_t i) {
            const WheelResponse& r = resp[i];
            const double free_spin = r.spin(drive[i]);
            const bool held = std::fabs(free_spin) <= r.w1 * friction[i];
            const double net = held ? -r.w0 / r.w1 : drive[i] - friction[i] * signOf(free_spin);
            spin_new[i] = held ? 0.0 : r.spin(net);
            ux_new[i] = r.deflection(net);
        };
        bool resolve = false;
        for (std::size_t i = 0; i < 4; ++i) {
            settle(i);
            if (!(resp[i].ke > 0.0)) continue;
            const Pre& p = pre[i];
            const double qx = ux_new[i] * p.inv_x, qy = wl[i].deflection_m.y * p.inv_y, s2 = qx * qx + qy * qy;
            if (s2 <= 1.0) continue;
            const double back = 1.0 / std::sqrt(s2);
            fy[i] = gain[i] * qy * back;
            resp[i] = wheelResponse(wl[i].spin_rad_s, wl[i].deflection_m.x, v_long[i], 0.0, gain_x[i] * qx * back, p.hs_x,
                                    p.r, p.g, h);
            if (car.wheels[i].driven) resolve = true;
            else settle(i);
        }
        if (driving && resolve) {
            dv.solve(engine_t, inertia, eng.clutch_capacity_nm, mean_spin, resp, friction, spin_now, v_long, qy_last, drive);
            for (std::size_t i = 0; i < 4; ++i)
                if (car.wheels[i].driven) settle(i);
        }

        // The tyres' forces and the chassis's.
        double fbx_sum = 0.0, fby_sum = 0.0, torque = 0.0;
        for (std::size_t i = 0; i < 4; ++i) {
            const Pre& p = pre[i];
            const WheelResponse& r = resp[i];
            double spin = spin_new[i], ux = ux_new[i], uy = wl[i].deflection_m.y;
            double fx = r.ke * ux + r.f0, f_y = fy[i];
            // The deflection never past the curve's peak (|q| ≤ 1): held
            // there (a gripping tyre's force the held deflection's, and the
            // wheel turning against that bounded force; a sliding one's as it was).
            const double qx = ux * p.inv_x, qy = uy * p.inv_y, s2 = qx * qx + qy * qy;
            if (s2 > 1.0) {
                const double back = 1.0 / std::sqrt(s2);
                ux *= back, uy *= back;
                wl[i].deflection_m.y = uy;
                if (r.ke > 0.0) {
                    f_y = gain[i] * qy * back;
                    fx = gain_x[i] * qx * back;
                    const double turned = wl[i].spin_rad_s + p.g * (drive[i] - p.r * fx);
                    spin = std::fabs(turned) <= p.g * friction[i] ? 0.0 : turned - p.g * friction[i] * signOf(turned);
                }
            }
            // Never past the friction circle (the low-speed damping could
            // ask for more): what is cut from the longitudinal force goes
            // back into the wheel's spin.
            // (The Magic Formula's: its friction ellipse, D_x along, D_y across.)
            const double f2 = fx * fx + f_y * f_y;
            double cut = 1.0;
            if (mf) {
                const double ex = p.budget_x > 0.0 ? fx / p.budget_x : 0.0, ey = p.budget > 0.0 ? f_y / p.budget : 0.0;
                const double e2 = ex * ex + ey * ey;
                if (e2 > 1.0) cut = 1.0 / std::sqrt(e2);
            } else if (f2 > p.budget * p.budget && f2 > 0.0) {
                cut = p.budget / std::sqrt(f2);
            }
            if (cut < 1.0) {
                spin += p.g * p.r * fx * (1.0 - cut);
                fx *= cut, f_y *= cut;
            }
            wl[i].spin_rad_s = spin;
            wl[i].deflection_m.x = ux;
            drive_prev[i] = drive[i];
            // Soft ground's sinking drag acts on the car, outside the circle.
            const double fx_all = fx - p.sink * v_long[i];
            const double fbx = p.cs * fx_all - p.sn * f_y, fby = p.sn * fx_all + p.cs * f_y;
            fbx_sum += fbx, fby_sum += fby;
            torque += p.ox * fby - p.oy * fbx;
            force_x[i] += fx_all, force_y[i] += f_y;
            drive_sum[i] += drive[i];
            brake_sum[i] += pedal[i] + p.fixed;
        }
        ground.x += fbx_sum, ground.y += fby_sum;
        // Slope gravity on each tyre's mass share, at the tyre (a car
        // straddling a slope's edge feels part of it), the outside push;
        // drag per axis of the vehicle frame (thesis §4.2).
        const double fx_body = fbx_sum + c * outside.x + s * outside.y + car.drag_constant.x * vbx * std::fabs(vbx);
        const double fy_body = fby_sum + c * outside.y - s * outside.x + car.drag_constant.y * vby * std::fabs(vby);
        torque += c * slope_cross - s * slope_dot + car.external_torque_nm;

        // The chassis, semi-implicitly: velocity first, then the rotation.
        vel.x += hm * (c * fx_body - s * fy_body);
        vel.y += hm * (s * fx_body + c * fy_body);
        yaw += hi * torque;
        const double d = h * yaw;
        theta += d;
        // Rotate (c, s) by d: second order, |d| ≤ a few hundredths.
        const double cd = 1.0 - 0.5 * d * d;
        const double c2 = c * cd - s * d, s2 = s * cd + c * d;
        c = c2, s = s2;
        mean_vel = mean_vel + vel;
        mean_yaw += yaw;
    }

    wm = wl;
    out.end = {vel, yaw};
    out.mean = {mean_vel * inv_n, mean_yaw * inv_n};
    out.heading_change_rad = theta;
    for (std::size_t i = 0; i < 4; ++i) {
        const Pre& p = pre[i];
        WheelTick& o = out.wheels[i];
        o.force_n = {force_x[i] * inv_n, force_y[i] * inv_n};
        o.drive_nm = drive_sum[i] * inv_n;
        o.brake_nm = brake_sum[i] * inv_n;
        out.drive_nm += o.drive_nm;
        const double vl = v_long[i], vt = v_lat[i];
        o.slip_angle_rad = tyreSlipAngle(vl, vt);
        const double slip = wm[i].spin_rad_s * p.r - vl;
        o.slip_ratio = slip / std::max(std::fabs(vl), 1.0);
        o.slip_speed_mps = std::sqrt(slip * slip + vt * vt);
        const double qx = wm[i].deflection_m.x * p.inv_x, qy = wm[i].deflection_m.y * p.inv_y;
        o.normalised_slip = std::sqrt(qx * qx + qy * qy);
        // Spinning or locking: the steady slip ratio past the curve's peak.
        o.long_past_peak = std::fabs(slip) * p.inv_kx > std::max(std::fabs(vl), kSlipSpeedFloor);
    }
    // The tyres' forces over the mass, in the body's frame (the mean over
    // the sub-steps): what the weight transfer works from.
    out.ground_accel = ground * (inv_n / car.mass_kg);
    return out;
}

}  // namespace traction::physics
