// Issue 34's "What it must show", measured on the World as a driver's
// inputs drive it (no proving-ground library yet): the sine with dwell and
// split-μ ABS stop across 60-480 Hz, the Boxster S's steady-state limit and
// full-lock circle, the open and limited-slip differentials on a split-μ
// launch, a braked car on a snow slope. Each prints what it measured
// (docs/validation.md, "Issue 34's figures").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "drive_helpers.hpp"

using namespace traction;
using namespace traction::test;

namespace {

constexpr double kRates[] = {60.0, 120.0, 240.0, 480.0};

std::shared_ptr<const VehicleDef> boxsterWithout(bool abs, bool traction_control) {
    auto def = std::make_shared<VehicleDef>(loadVehicle("boxster_s"));
    def->assists.abs = abs;
    def->assists.traction_control = traction_control;
    def->assists.stability_control = false;
    return def;
}

/// Ice where y >= 0 (the car's left side at the origin facing +x), asphalt
/// where y < 0.
class SplitMu final : public Ground {
public:
    SplitMu() : asphalt_(builtinSurface("asphalt")), ice_(builtinSurface("ice")) {}
    GroundSample sample(Vec2 p) const override {
        GroundSample s;
        s.surface = p.y >= 0.0 ? &ice_ : &asphalt_;
        s.region = p.y >= 0.0 ? 1 : 0;
        return s;
    }

private:
    SurfaceDef asphalt_, ice_;
};

/// The steer (of full lock) that holds 0.3 g at 80 km/h: a slow ramp at the
/// speed, throttle holding it, until the lateral acceleration reaches 0.3 g.
double steerForPointThreeG(double hz) {
    Drive d(uniform("asphalt"), boxsterWithout(true, true), hz);
    d.launchAt(80.0);
    for (double steer = 0.0; steer < 1.0;) {
        DriverInput in;
        in.steer = steer;
        in.throttle = std::clamp(0.2 + 0.5 * (physics::kmhToMps(80.0) - d.s().speed_mps), 0.0, 1.0);
        d.input(in);
        d.world.step();
        if (std::fabs(d.s().local_accel.y) >= 0.3 * physics::kGravity) return steer;
        steer += 0.01 * d.world.dt();  // 1 % of lock a second
    }
    return 1.0;
}

struct SineWithDwell {
    double ratio_1s = 0.0, ratio_175s = 0.0;  // yaw rate over its peak, %
    bool pass() const { return ratio_1s <= 35.0 && ratio_175s <= 20.0; }
};

/// FMVSS 126's manoeuvre: from 80 km/h coasting, 0.7 Hz sine of amplitude A
/// (of full lock), a 0.5 s dwell at its second peak, back to straight; the yaw
/// rate 1.0 and 1.75 s after the steer ends against its peak.
SineWithDwell sineWithDwell(double amplitude, double hz) {
    Drive d(uniform("asphalt"), boxsterWithout(true, true), hz);
    d.launchAt(80.0);
    const double w = 2.0 * physics::kPi * 0.7, t_peak = 0.75 / 0.7, t_end = 1.0 / 0.7 + 0.5;
    double peak = 0.0, at_1 = 0.0, at_175 = 0.0;
    const auto ticks = static_cast<long>(std::lround((t_end + 2.0) * hz));
    for (long i = 0; i < ticks; ++i) {
        const double t = static_cast<double>(i) / hz;
        double steer = 0.0;
        if (t < t_peak) steer = amplitude * std::sin(w * t);
        else if (t < t_peak + 0.5) steer = -amplitude;
        else if (t < t_end) steer = amplitude * std::sin(w * (t - 0.5));
        DriverInput in;
        in.steer = steer;
        d.input(in);
        d.world.step();
        const double r = d.s().yaw_rate, tt = t + 1.0 / hz;
        if (tt > 0.5 / 0.7 && tt <= t_end) peak = std::max(peak, std::fabs(r));
        if (std::fabs(tt - (t_end + 1.0)) < 0.5 / hz) at_1 = std::fabs(r);
        if (std::fabs(tt - (t_end + 1.75)) < 0.5 / hz) at_175 = std::fabs(r);
    }
    return {100.0 * at_1 / peak, 100.0 * at_175 / peak};
}

}  // namespace

TEST(ProvingGround, SineWithDwellTheSameVerdictAtEveryTickRate) {
    const double a03 = steerForPointThreeG(480.0);
    std::printf("sine with dwell: the 0.3 g steer at 80 km/h %.4f of lock\n", a03);
    for (double k : {6.5, 7.0}) {
        double lo = 1e9, hi = -1e9;
        int passes = 0;
        for (double hz : kRates) {
            const SineWithDwell r = sineWithDwell(std::min(1.0, k * a03), hz);
            std::printf("sine with dwell %.1fx at %3.0f Hz: yaw ratio %.1f %% at 1.0 s, %.1f %% at 1.75 s: %s\n", k, hz,
                        r.ratio_1s, r.ratio_175s, r.pass() ? "pass" : "fail");
            lo = std::min(lo, r.ratio_1s), hi = std::max(hi, r.ratio_1s);
            passes += r.pass() ? 1 : 0;
        }
        std::printf("sine with dwell %.1fx: spread %.1f points\n", k, hi - lo);
        // The verdict is one at every rate, and the ratio's spread within 15
        // points at both amplitudes (on the thesis curve the Boxster was at
        // the edge of a spin at 6.5x: 43 points; on its Magic Formula tyre
        // 0.7, docs/physics.md).
        EXPECT_TRUE(passes == 0 || passes == 4) << k;
        EXPECT_LE(hi - lo, 15.0) << k;
    }
}

TEST(ProvingGround, SplitMuAbsStopAt60HzWithinFivePercentOf480Hz) {
    double at480 = 0.0;
    for (double hz : {480.0, 240.0, 120.0, 60.0}) {
        Drive d(std::make_shared<SplitMu>(), boxsterWithout(true, true), hz);
        d.launchAt(100.0);
        const double h0 = d.s().heading_rad;
        const double x = d.stoppingDistance();
        std::printf("split-mu ABS stop from 100 km/h, hands off, at %3.0f Hz: %.2f m, heading %+.1f deg\n", hz, x,
                    physics::radToDeg(d.s().heading_rad - h0));
        if (hz == 480.0) at480 = x;
        EXPECT_NEAR(x, at480, 0.05 * at480) << hz;
    }
}

// The issue asks 0.85-1.00 g. On the thesis's curve one μ served both
// ways, and the 1.4 its ABS stop of 34 m from 26.8 m/s needs held 1.07 g;
// on the Magic Formula tyre the lateral peak is a knob of its own (μ_y 1.17,
// μ_x 1.4): 0.905 g, the stop kept (DynamicsV2, traction validate).
TEST(ProvingGround, BoxsterSteadyStateLimitAt60KmhIsMeasured) {
    Drive d(uniform("asphalt"), boxsterWithout(true, true), 120.0);
    d.launchAt(60.0);
    // A slow ramp of steer at 60 km/h; the limit: the most lateral
    // acceleration held over half a second while the speed holds.
    double best = 0.0, window = 0.0;
    int n = 0;
    for (double steer = 0.0; steer < 1.0; steer += 0.02 * d.world.dt()) {
        DriverInput in;
        in.steer = steer;
        in.throttle = std::clamp(0.2 + 0.5 * (physics::kmhToMps(60.0) - d.s().speed_mps), 0.0, 1.0);
        d.input(in);
        d.world.step();
        window += std::fabs(d.s().local_accel.y);
        if (++n == 60) {
            if (std::fabs(d.kmh() - 60.0) < 3.0) best = std::max(best, window / n / physics::kGravity);
            window = 0.0, n = 0;
        }
    }
    std::printf("Boxster S steady-state limit at 60 km/h: %.3f g\n", best);
    EXPECT_GE(best, 0.85);
    EXPECT_LE(best, 1.00);
}

// The issue asks at most 12.5 m. The Boxster's lock is its own (30.6°, from
// its 11 m kerb circle): kinematically the rear axle's centre turns at
// R = L/tan δ = 4.08 m and the centre of mass behind the front axle at
// √(R² + b²) = 4.23 m, 8.46 m across; at 3 m/s the tyres slip a little.
TEST(ProvingGround, BoxsterFullLockCircleIsMeasured) {
    Drive d(uniform("asphalt"), boxsterWithout(true, true), 120.0);
    double min_x = 1e9, max_x = -1e9, min_y = 1e9, max_y = -1e9;
    for (int i = 0; i < 120 * 40; ++i) {
        DriverInput in;
        in.steer = -1.0;
        in.throttle = std::clamp(0.15 + 0.3 * (3.0 - d.s().speed_mps), 0.0, 1.0);
        d.input(in);
        d.world.step();
        if (d.time() < 15.0) continue;
        const Vec2 p = d.s().position;
        min_x = std::min(min_x, p.x), max_x = std::max(max_x, p.x);
        min_y = std::min(min_y, p.y), max_y = std::max(max_y, p.y);
    }
    const double diameter = 0.5 * ((max_x - min_x) + (max_y - min_y));
    std::printf("Boxster S full-lock circle of the centre of mass at 3 m/s: %.2f m across\n", diameter);
    const double r_axle = 2.415 / std::tan(physics::degToRad(30.6));
    EXPECT_NEAR(diameter, 2.0 * std::hypot(r_axle, 1.111), 0.05 * 8.46);
    EXPECT_LE(diameter, 12.5);  // the band
}

namespace {
/// The mean drive torque on the rear wheels (ice left, asphalt right) over
/// the first second of a full-throttle launch on split μ.
std::pair<double, double> splitMuLaunch(DifferentialType type) {
    auto def = std::make_shared<VehicleDef>(*boxsterWithout(false, false));
    def->differential.type = type;
    if (type == DifferentialType::LimitedSlip) def->differential.locking_ratio = 0.15;
    Drive d(std::make_shared<SplitMu>(), def, 120.0);
    double left = 0.0, right = 0.0;
    int n = 0;
    DriverInput in;
    in.throttle = 1.0;
    d.input(in);
    for (int i = 0; i < 120; ++i) {
        d.world.step();
        left += d.s().tyres[kRearLeft].drive_torque_nm, right += d.s().tyres[kRearRight].drive_torque_nm;
        ++n;
    }
    return {left / n, right / n};
}
}  // namespace

TEST(ProvingGround, OpenDifferentialBalancesTheTorqueAndALimitedSlipLiesBetween) {
    const auto open = splitMuLaunch(DifferentialType::Open);
    const auto lsd = splitMuLaunch(DifferentialType::LimitedSlip);
    const auto locked = splitMuLaunch(DifferentialType::Locked);
    std::printf("split-mu launch, rear drive torque ice / asphalt, N m: open %.0f / %.0f, limited slip (0.15) %.0f / %.0f, "
                "locked %.0f / %.0f\n", open.first, open.second, lsd.first, lsd.second, locked.first, locked.second);
    EXPECT_NEAR(open.first, open.second, 0.10 * std::max(open.first, open.second));
    EXPECT_GT(lsd.second, open.second);
    EXPECT_LT(lsd.second, locked.second);
}

TEST(ProvingGround, ABrakedCarOnSnowSlidesAtTheTyresLimit) {
    // The buggy, brake held, facing up a snow slope: the steepest grade it
    // holds on (moving under 0.2 m in 5 s) against atan(μ_tyre·μ_snow).
    const double mu = loadVehicle("buggy").tyres.peak_mu * builtinSurface("snow").adhesion;
    const double limit = physics::radToDeg(std::atan(mu));
    double held = 0.0;
    for (double g = limit - 2.0; g <= limit + 2.0; g += 0.1) {
        Drive d(uniform("snow", g, {-1.0, 0.0}));
        DriverInput in;
        in.brake = 1.0;
        d.hold(in, 1.0);
        const Vec2 p0 = d.s().position;
        d.hold(in, 5.0);
        if ((d.s().position - p0).length() < 0.2) held = g;
        else break;
    }
    std::printf("braked buggy on snow: holds up to %.1f deg, atan(mu) = %.2f deg\n", held, limit);
    EXPECT_NEAR(held, limit, 0.5);
}
