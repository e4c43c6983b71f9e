// The Magic Formula tyre's pure functions (physics/magic_formula.hpp)
// against numbers worked out by hand.
#include "traction/physics/magic_formula.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace traction::physics;
using traction::Vec2;

namespace {
constexpr double kPi = 3.14159265358979323846;
}

TEST(MagicFormula, ZeroAtZeroAndOdd) {
    EXPECT_EQ(magicFormula(0.0, 10.0, 1.65, 4000.0, 0.3), 0.0);
    for (double x : {0.01, 0.1, 0.3, 1.0})
        EXPECT_DOUBLE_EQ(magicFormula(-x, 10.0, 1.65, 4000.0, 0.3), -magicFormula(x, 10.0, 1.65, 4000.0, 0.3)) << x;
}

TEST(MagicFormula, SlopeAtZeroIsBCD) {
    // B·C·D = 10 × 1.9 × 1000 = 19,000 N per unit slip.
    const double h = 1e-7;
    const double slope = (magicFormula(h, 10.0, 1.9, 1000.0, 0.97) - magicFormula(-h, 10.0, 1.9, 1000.0, 0.97)) / (2 * h);
    EXPECT_NEAR(slope, 19000.0, 0.01);
}

TEST(MagicFormula, ByHandWithoutCurvature) {
    // E = 0: D·sin(C·atan(B·x)). B·x = 1: 1000·sin(1.5·π/4) = 1000·sin(67.5°) = 923.88 N.
    EXPECT_NEAR(magicFormula(0.1, 10.0, 1.5, 1000.0, 0.0), 923.8795, 1e-3);
    // Far past the peak atan → π/2: D·sin(C·π/2) = 1000·sin(135°) = 707.1 N.
    EXPECT_NEAR(magicFormula(1e6, 10.0, 1.5, 1000.0, 0.0), 707.1068, 1e-3);
}

TEST(MagicFormula, PeaksAtDWhereCAtanIsHalfPi) {
    // E = 0: B·x = tan(π/(2C)); C = 1.5: tan 60° = √3.
    EXPECT_NEAR(magicFormulaPeakInput(1.5, 0.0), std::sqrt(3.0), 1e-12);
    // E = 0.3, C = 1.65: z − 0.3·(z − atan z) = tan(π/3.3) = 1.39317: z = 1.57535
    // (0.7·1.57535 + 0.3·atan 1.57535 = 1.10275 + 0.30042).
    const double z = magicFormulaPeakInput(1.65, 0.3);
    EXPECT_NEAR(z, 1.57535, 1e-5);
    const double B = 12.0, D = 3000.0;
    EXPECT_NEAR(magicFormula(z / B, B, 1.65, D, 0.3), D, 1e-9 * D);
    // Either side of the peak is lower.
    EXPECT_LT(magicFormula(0.95 * z / B, B, 1.65, D, 0.3), D);
    EXPECT_LT(magicFormula(1.05 * z / B, B, 1.65, D, 0.3), D);
    // Normalised: 1 at s = 1, odd, past it falling toward sin(C·π/2).
    EXPECT_NEAR(normalisedMagicFormula(1.0, 1.65, 0.3, z), 1.0, 1e-12);
    EXPECT_NEAR(normalisedMagicFormula(-1.0, 1.65, 0.3, z), -1.0, 1e-12);
    EXPECT_NEAR(normalisedMagicFormula(1e9, 1.65, 0.3, z), std::sin(1.65 * kPi / 2), 1e-6);
}

TEST(MagicFormula, CurveFromStiffnessPeaksAtItsPeakSlip) {
    // K = 60,000 N/unit, D = 4000 N, C = 1.5, E = 0: B = 60000/(1.5·4000) = 10,
    // the peak at √3/10 = 0.17321.
    const MagicFormulaCurve c{4000.0, 1.5, 0.0, 60000.0};
    EXPECT_DOUBLE_EQ(c.B(), 10.0);
    EXPECT_NEAR(c.peakSlip(), 0.173205, 1e-6);
}

TEST(MagicFormula, LoadSensitivityOfThePeakAndTheStiffness) {
    // Twice the nominal load, dfz = 1: μ 1.2·(1 − 0.1) = 1.08; half, dfz = −0.5: 1.26.
    EXPECT_NEAR(magicFormulaPeakMu(1.2, -0.1, 8000.0, 4000.0), 1.08, 1e-12);
    EXPECT_NEAR(magicFormulaPeakMu(1.2, -0.1, 2000.0, 4000.0), 1.26, 1e-12);
    // Held within [0.5, 1.5]·μ₀.
    EXPECT_NEAR(magicFormulaPeakMu(1.2, -0.1, 1e6, 4000.0), 0.6, 1e-12);
    // K_x/F_z = 20·(1 − 0.2·1) = 16 at twice the load.
    EXPECT_NEAR(longitudinalStiffnessPerLoad(20.0, -0.2, 8000.0, 4000.0), 16.0, 1e-12);
    // K_y/F_z at the nominal load is c; at twice it with p_Ky2 = 2: c·(4+1)/(4+4) = 0.625·c,
    // so K_y = 1.25·c·F_z0, as Pacejka's p_Ky1·F_z0·sin(2·atan(F_z/(2·F_z0))) with
    // p_Ky1 = c/sin(2·atan(1/2)) = c/0.8 gives: (c/0.8)·F_z0·sin(90°).
    EXPECT_NEAR(corneringStiffnessPerLoad(11.0, 2.0, 4000.0, 4000.0), 11.0, 1e-12);
    EXPECT_NEAR(corneringStiffnessPerLoad(11.0, 2.0, 8000.0, 4000.0), 0.625 * 11.0, 1e-12);
    const double pky1 = 11.0 / std::sin(2.0 * std::atan(0.5));
    for (double fz : {1000.0, 3000.0, 6000.0, 12000.0})
        EXPECT_NEAR(corneringStiffnessPerLoad(11.0, 2.0, fz, 4000.0) * fz, pky1 * 4000.0 * std::sin(2.0 * std::atan(fz / 8000.0)),
                    1e-9 * fz * 11.0)
            << fz;
    // No load, no negative stiffness: c·(p²+1)/p².
    EXPECT_NEAR(corneringStiffnessPerLoad(11.0, 2.0, -50.0, 4000.0), 11.0 * 5.0 / 4.0, 1e-12);
}

TEST(MagicFormula, CombinedSlipIsPureSlipAloneAndReducesTheOther) {
    const MagicFormulaCurve x{4200.0, 1.65, 0.3, 80000.0}, y{3600.0, 1.3, -0.5, 46000.0};
    // Pure slip: the pure curve exactly.
    for (double k : {0.02, 0.1, 0.5}) {
        const Vec2 f = combinedMagicFormula(k, 0.0, x, y);
        EXPECT_NEAR(f.x, magicFormula(k, x.B(), x.C, x.D, x.E), 1e-9 * x.D) << k;
        EXPECT_EQ(f.y, 0.0);
    }
    for (double t : {0.02, 0.1, 0.5}) {
        const Vec2 f = combinedMagicFormula(0.0, -t, x, y);
        EXPECT_NEAR(f.y, magicFormula(-t, y.B(), y.C, y.D, y.E), 1e-9 * y.D) << t;
    }
    // Braking (κ < 0) while cornering: less lateral force than at the slip
    // angle alone, less braking force than at the slip ratio alone.
    const double ta = 0.05, k = -0.08;
    const Vec2 both = combinedMagicFormula(k, ta, x, y);
    EXPECT_LT(both.y, magicFormula(ta, y.B(), y.C, y.D, y.E));
    EXPECT_GT(both.y, 0.0);
    EXPECT_GT(both.x, magicFormula(k, x.B(), x.C, x.D, x.E));
    EXPECT_LT(both.x, 0.0);
    // At the combined peak the forces lie on the friction ellipse.
    for (double th : {0.3, 0.8, 1.2, 2.5}) {
        const Vec2 f = combinedMagicFormula(std::cos(th) * x.peakSlip(), std::sin(th) * y.peakSlip(), x, y);
        EXPECT_NEAR((f.x / x.D) * (f.x / x.D) + (f.y / y.D) * (f.y / y.D), 1.0, 1e-9) << th;
    }
}

TEST(MagicFormula, TablesFollowTheCurve) {
    // (C, E, the force's tolerance on the rising side and past the peak, a share of D.)
    struct Shape { double C, E, rise, slide; };
    for (const Shape& sh : {Shape{1.65, 0.3, 1e-4, 1e-4}, Shape{1.3, -0.5, 1e-4, 1e-4}, Shape{1.3, -1.0, 1e-4, 1e-4},
                            Shape{1.9, 0.9, 2e-4, 6e-3}, Shape{1.1, -10.0, 5e-4, 1e-4}, Shape{1.05, 0.0, 2e-3, 1e-4}}) {
        const double C = sh.C, E = sh.E;
        const MagicFormulaTables t = magicFormulaTables(1.5, 0.0, C, E);  // the lateral table: C, E
        const double z = magicFormulaPeakInput(C, E);
        EXPECT_NEAR(t.rise_at_zero[1], C * z, 1e-12);
        for (double s = 0.0; s <= 1.0; s += 0.00137)
            EXPECT_NEAR(t.riseGain(1, s) * s, normalisedMagicFormula(s, C, E, z), sh.rise) << C << " " << E << " s " << s;
        EXPECT_NEAR(t.riseGain(1, 1.0), 1.0, 1e-12);  // at the peak: D exactly
        EXPECT_NEAR(t.riseGain(1, 0.0), C * z, 1e-12);  // the slope at 0: B·C·D in normalised slip
        for (double p = 1.0; p < 1e4; p *= 1.01)
            EXPECT_NEAR(t.slideFactor(1, 1.0 / p), normalisedMagicFormula(p, C, E, z), sh.slide) << C << " " << E << " p " << p;
        EXPECT_NEAR(t.slideFactor(1, 0.0), std::sin(C * kPi / 2), 1e-12);
    }
    // The longitudinal table is its own curve's: C 1.5, E 0: z = √3, slope C·z.
    const MagicFormulaTables t = magicFormulaTables(1.5, 0.0, 1.3, -0.5);
    EXPECT_NEAR(t.rise_at_zero[0], 1.5 * std::sqrt(3.0), 1e-12);
    EXPECT_NEAR(t.riseGain(0, 0.5) * 0.5, std::sin(1.5 * std::atan(0.5 * std::sqrt(3.0))), 1e-4);
}

TEST(MagicFormula, UndersteerGradientOfTheBicycleModel) {
    // c_f 10/rad, c_r 20/rad: 1/10 − 1/20 = 0.05 rad per g (2.86°/g).
    EXPECT_NEAR(understeerGradient(10.0, 20.0), 0.05, 1e-15);
    EXPECT_NEAR(understeerGradient(15.0, 15.0), 0.0, 1e-15);
}

TEST(MagicFormula, AtALoadThePeakSlipIsCzMuOverTheStiffness) {
    // The nominal load: μ as given, κ_pk = C·z·μ/k_x = 2.6·1.4/20 = 0.182,
    // tan α_pk = C·z·μ/c = 2.8·1.2/11.46.
    MagicFormulaAxle a;
    a.mu_x = 1.4, a.mu_y = 1.2, a.mu_load_x = -0.1, a.mu_load_y = -0.2;
    a.k_x = 20.0, a.c_y = 11.46, a.cz_x = 2.6, a.cz_y = 2.8;
    const MagicFormulaAtLoad n = magicFormulaAtLoad(a, 4000.0);
    EXPECT_NEAR(n.mu_x, 1.4, 1e-12);
    EXPECT_NEAR(n.mu_y, 1.2, 1e-12);
    EXPECT_NEAR(n.peak_slip_ratio, 0.182, 1e-12);
    EXPECT_NEAR(n.tan_peak_slip, 2.8 * 1.2 / 11.46, 1e-12);
    // Twice the load: μ_y 1.2·0.8 = 0.96 and c·5/8, so tan α_pk = 2.8·0.96/(11.46·0.625).
    const MagicFormulaAtLoad h = magicFormulaAtLoad(a, 8000.0);
    EXPECT_NEAR(h.mu_y, 0.96, 1e-12);
    EXPECT_NEAR(h.tan_peak_slip, 2.8 * 0.96 / (11.46 * 0.625), 1e-12);
    // No load: finite.
    const MagicFormulaAtLoad z = magicFormulaAtLoad(a, 0.0);
    EXPECT_TRUE(std::isfinite(z.peak_slip_ratio) && std::isfinite(z.tan_peak_slip));
}
