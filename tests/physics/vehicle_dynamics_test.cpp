#include "traction/physics/vehicle_dynamics.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "traction/physics/constants.hpp"
#include "traction/physics/magic_formula.hpp"

using namespace traction;
using namespace traction::physics;

namespace {

// A 1500 kg car, 2.6 m wheelbase, 1.5 m track, 50/50, on asphalt.
CarSetup car(double dt = 1.0 / 60.0) {
    CarSetup c;
    c.mass_kg = 1500.0;
    c.yaw_inertia_kgm2 = 2500.0;
    c.dt_s = dt;
    const Vec2 at[4] = {{1.3, 0.75}, {1.3, -0.75}, {-1.3, 0.75}, {-1.3, -0.75}};
    for (int i = 0; i < 4; ++i) {
        WheelSetup& w = c.wheels[i];
        w.offset_m = at[i];
        w.load_n = 1500.0 * kGravity / 4.0;
        w.mass_share_kg = 375.0;
        w.mu_road = 0.85;
        w.slide_fraction = 0.75 / 0.85;
        w.peak_mu = 1.2;
        w.peak_slip_ratio = 0.1;
        w.tan_peak_slip = std::tan(degToRad(5.0));
        w.radius_m = 0.3;
        w.inertia_kgm2 = 1.2;
    }
    return c;
}

std::array<WheelMotion, 4> rolling(double v, double r = 0.3) {
    std::array<WheelMotion, 4> w{};
    for (auto& m : w) m.spin_rad_s = v / r;
    return w;
}

}  // namespace

TEST(VehicleDynamics, SubstepsOfEachTickRate) {
    EXPECT_EQ(substepsFor(1.0 / 30.0), 4);
    EXPECT_EQ(substepsFor(1.0 / 45.0), 3);
    EXPECT_EQ(substepsFor(1.0 / 60.0), 2);
    EXPECT_EQ(substepsFor(1.0 / 90.0), 2);
    EXPECT_EQ(substepsFor(1.0 / 120.0), 1);
    EXPECT_EQ(substepsFor(1.0 / 240.0), 1);
    EXPECT_EQ(substepsFor(1.0 / 480.0), 1);
    EXPECT_EQ(substepsFor(1.0 / 1000.0), 1);
}

// Rolling freely, only the rolling resistance torque μ_rr·F_z·r slows the car:
// m_e·a = μ_rr·m·g with m_e = m + 4·I/r².
TEST(VehicleDynamics, RollingResistanceSlowsAFreeCar) {
    CarSetup c = car();
    for (auto& w : c.wheels) w.rolling_nm = 0.015 * w.load_n * w.radius_m;
    ChassisMotion m{{20.0, 0.0}, 0.0};
    auto wheels = rolling(20.0);
    for (int i = 0; i < 60; ++i) {
        const TickResult r = integrateTick(c, m, wheels);
        m = r.end;
    }
    const double me = 1500.0 + 4.0 * 1.2 / 0.09;
    EXPECT_NEAR(m.velocity.x, 20.0 - 0.015 * 1500.0 * kGravity / me, 2e-3);
    EXPECT_NEAR(m.velocity.y, 0.0, 1e-9);
}

// All four wheels locked: the car slides at the ground's sliding μ times the
// tyre's peak (the curve falls to slide_fraction of μ_max·μ_road).
TEST(VehicleDynamics, LockedWheelsSlideAtTheSlidingAdhesion) {
    CarSetup c = car();
    for (auto& w : c.wheels) w.fixed_brake_nm = 1.0e5;
    ChassisMotion m{{20.0, 0.0}, 0.0};
    auto wheels = rolling(20.0);
    for (int i = 0; i < 30; ++i) m = integrateTick(c, m, wheels).end;  // lock and settle
    const double v0 = m.velocity.x;
    for (int i = 0; i < 30; ++i) m = integrateTick(c, m, wheels).end;
    const double decel = (v0 - m.velocity.x) / 0.5;
    for (const auto& w : wheels) EXPECT_DOUBLE_EQ(w.spin_rad_s, 0.0);
    EXPECT_NEAR(decel, 1.2 * 0.75 * kGravity, 0.02 * decel);
}

// Parked on a 10° slope with the brakes on, the tyres' deflection holds the
// car: no creep.
TEST(VehicleDynamics, BrakedOnASlopeTheTyresHold) {
    CarSetup c = car();
    const double g = kGravity * std::sin(degToRad(10.0));
    for (auto& w : c.wheels) {
        w.fixed_brake_nm = 5000.0;
        w.slope_accel = {-g, 0.0};  // downhill backwards
        w.load_n *= std::cos(degToRad(10.0));
    }
    ChassisMotion m{};
    std::array<WheelMotion, 4> wheels{};
    double travel = 0.0;
    for (int i = 0; i < 600; ++i) {
        const TickResult r = integrateTick(c, m, wheels);
        travel += r.mean.velocity.x / 60.0;
        m = r.end;
    }
    EXPECT_LT(std::fabs(m.velocity.x), 1e-6);
    EXPECT_LT(std::fabs(travel), 0.01);  // the deflection's few millimetres
}

// One tick of 1/60 s is two sub-steps of 1/120 s: the same as two ticks of 1/120 s.
TEST(VehicleDynamics, ATickIsItsSubsteps) {
    CarSetup a = car(1.0 / 60.0), b = car(1.0 / 120.0);
    for (CarSetup* c : {&a, &b}) {
        c->wheels[0].cos_steer = c->wheels[1].cos_steer = std::cos(0.05);
        c->wheels[0].sin_steer = c->wheels[1].sin_steer = std::sin(0.05);
    }
    // Each tick's end motion into the next tick's frame (the car turned by
    // the heading change).
    const auto next = [](const TickResult& r) {
        const double c = std::cos(r.heading_change_rad), s = std::sin(r.heading_change_rad);
        const Vec2 v = r.end.velocity;
        return ChassisMotion{{c * v.x + s * v.y, -s * v.x + c * v.y}, r.end.yaw_rate};
    };
    ChassisMotion ma{{15.0, 0.0}, 0.0}, mb = ma;
    auto wa = rolling(15.0), wb = rolling(15.0);
    for (int t = 0; t < 30; ++t) ma = next(integrateTick(a, ma, wa));
    for (int t = 0; t < 60; ++t) mb = next(integrateTick(b, mb, wb));
    EXPECT_GT(mb.yaw_rate, 0.2);
    EXPECT_NEAR(mb.yaw_rate, ma.yaw_rate, 1e-4);
    EXPECT_NEAR(mb.velocity.x, ma.velocity.x, 1e-4);
    EXPECT_NEAR(mb.velocity.y, ma.velocity.y, 1e-4);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(wa[i].spin_rad_s, wb[i].spin_rad_s, 1e-3);
}

// ---- the Magic Formula tyre (CarSetup::magic_formula) ----------------------
namespace {
// The car above on Magic Formula tyres: C_x 1.65, E_x 0.3, C_y 1.3, E_y −1,
// μ 1.4 along, 1.1 across, K_x/F_z 30, C_α/F_z 0.2 /deg at its own load.
struct MfCar {
    MagicFormulaTables tables = magicFormulaTables(1.65, 0.3, 1.3, -1.0);
    MagicFormulaAxle axle;
    CarSetup c = car();
    MfCar() {
        axle.nominal_load_n = 1500.0 * kGravity / 4.0;
        axle.mu_x = 1.4, axle.mu_y = 1.1;
        axle.k_x = 30.0, axle.c_y = radToDeg(0.2);
        axle.cz_x = tables.rise_at_zero[0], axle.cz_y = tables.rise_at_zero[1];
        c.magic_formula = &tables;
        for (auto& w : c.wheels) {
            const MagicFormulaAtLoad m = magicFormulaAtLoad(axle, w.load_n);
            w.peak_mu = m.mu_y, w.peak_mu_long = m.mu_x;
            w.peak_slip_ratio = m.peak_slip_ratio, w.tan_peak_slip = m.tan_peak_slip;
        }
    }
};
}  // namespace

// Locked, the Magic Formula tyre slides at its own curve's fall: at κ = −1,
// p = 1/κ_pk (κ_pk = C·z·μ/k = 2.60·1.4/30 = 0.121), f(p) of the peak.
TEST(VehicleDynamics, MagicFormulaLockedWheelsSlideOnTheCurvesFall) {
    MfCar mf;
    for (auto& w : mf.c.wheels) w.fixed_brake_nm = 1.0e5;
    ChassisMotion m{{20.0, 0.0}, 0.0};
    auto wheels = rolling(20.0);
    for (int i = 0; i < 30; ++i) m = integrateTick(mf.c, m, wheels).end;
    const double v0 = m.velocity.x;
    for (int i = 0; i < 30; ++i) m = integrateTick(mf.c, m, wheels).end;
    const double decel = (v0 - m.velocity.x) / 0.5;
    const double k_pk = mf.c.wheels[0].peak_slip_ratio;
    EXPECT_NEAR(k_pk, mf.tables.rise_at_zero[0] * 1.4 / 30.0, 1e-12);
    const double fall = normalisedMagicFormula(1.0 / k_pk, 1.65, 0.3, magicFormulaPeakInput(1.65, 0.3));
    EXPECT_GT(fall, 0.6);
    EXPECT_LT(fall, 0.75);
    EXPECT_NEAR(decel, 1.4 * 0.85 * fall * kGravity, 0.01 * decel);
}

// Held at a slip angle, the lateral force relaxes (σ_y 0.4 m at 20 m/s:
// 0.02 s) to the pure Magic Formula at that angle, the peak D_y = μ·μ_road·F_z
// times f(tan α / tan α_pk), against the slip; after one tick it has not.
TEST(VehicleDynamics, MagicFormulaCorneringForceRelaxesToTheCurve) {
    for (double deg : {2.0, 6.0, 20.0}) {
        MfCar mf;
        mf.c.dt_s = 1.0 / 120.0;  // one sub-step: the force of the motion given (the chassis moves within a tick)
        const double ta = std::tan(degToRad(deg));
        const ChassisMotion m{{20.0, -20.0 * ta}, 0.0};  // sliding right: the force to the left
        auto wheels = rolling(20.0);
        const double first = integrateTick(mf.c, m, wheels).wheels[2].force_n.y;
        TickResult r;
        for (int i = 0; i < 60; ++i) r = integrateTick(mf.c, m, wheels);  // the same motion each tick
        const WheelSetup& w = mf.c.wheels[2];
        const MagicFormulaCurve y{w.peak_mu * w.mu_road * w.load_n, 1.3, -1.0,
                                  0.85 * mf.axle.c_y * w.load_n};  // the stiffness scales with μ_road
        const double want = -combinedMagicFormula(0.0, -ta, MagicFormulaCurve{1.0, 1.65, 0.3, 1.0}, y).y;
        EXPECT_NEAR(y.peakSlip(), w.tan_peak_slip, 1e-9);
        EXPECT_NEAR(r.wheels[2].force_n.y, want, 0.005 * std::fabs(want) + 1.0) << deg;
        EXPECT_GT(want, 0.0);
        if (deg < 10.0) {
            EXPECT_LT(first, 0.7 * want) << deg;
        }  // (past the peak the patch slides at once)
    }
}
