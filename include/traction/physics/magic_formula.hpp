#pragma once
// The Magic Formula tyre (Pacejka 2002, the pure-slip and combined-slip
// subset without shifts, camber or turn slip): a vehicle's second tyre model
// beside the thesis's curve (tyres.model "magic_formula"; docs/physics.md,
// "The Magic Formula tyre"). Pure: no Box2D.
//
// Pure slip, each direction:  F = D·sin(C·atan(B·x − E·(B·x − atan(B·x))))
// with x the slip ratio κ (longitudinal) or tan α (lateral), D the peak
// force, C the shape, E the curvature and B = K/(C·D) from the slip
// stiffness K, so the slope at 0 is B·C·D = K. Load dependence (Pacejka
// 2002, with dfz = F_z/F_z0 − 1):
//   μ(F_z) = μ₀·(1 + p_D2·dfz)                          (peak, D = μ·F_z)
//   K_x(F_z) = k_x·F_z·(1 + p_K2·dfz)                   (longitudinal stiffness)
//   K_y(F_z) = p_Ky1·F_z0·sin(2·atan(F_z/(p_Ky2·F_z0)))
//            = c_y·F_z·(p_Ky2² + 1)/(p_Ky2² + (F_z/F_z0)²)   (c_y: K_y/F_z at F_z0)
// Combined slip: the normalised-slip (similarity) form of the friction
// ellipse instead of the weighting functions G_xα, G_yκ: with the slips
// normalised by their peaks, q = (κ/κ_pk, tan α/tan α_pk) and s = |q|,
//   F_x = D_x·f_x(s)·q_x/s,   F_y = D_y·f_y(s)·q_y/s,
// f the pure-slip curve normalised to its peak (f(1) = 1). Pure slip is
// the pure Magic Formula exactly; at the peak (s = 1) the forces lie on the
// ellipse (F_x/D_x)² + (F_y/D_y)² = 1; any lateral slip reduces F_x and any
// longitudinal slip F_y. It keeps the combined peak where the sub-stepped
// tyre (vehicle_dynamics.cpp) holds its deflection: |q| = 1.
#include <array>

#include "traction/vec2.hpp"

namespace traction::physics {

/// The pure Magic Formula, D·sin(C·atan(B·x − E·(B·x − atan(B·x)))): N for
/// D in N, x the slip ratio or tan α.
double magicFormula(double x, double B, double C, double D, double E);

/// Where the curve peaks, as B·x (so the slip at the peak is this over B):
/// the root of B·x − E·(B·x − atan(B·x)) = tan(π/(2C)), for C in (1, 2) and
/// E < 1 (the left side rises monotonically then). By bisection, to 1e-14.
double magicFormulaPeakInput(double C, double E);

/// The curve normalised to its peak and its peak slip: f(s) =
/// sin(C·atan(z·s − E·(z·s − atan(z·s)))) with z = magicFormulaPeakInput(C, E);
/// f(1) = 1, odd in s.
double normalisedMagicFormula(double s, double C, double E, double z_peak);

/// Peak μ at a load: μ₀·(1 + p_D2·dfz), dfz = F_z/F_z0 − 1, held within
/// [0.5, 1.5]·μ₀ (as the thesis model's loadSensitiveMu). p_D2 is a share of
/// μ₀ (Pacejka's p_Dx2/p_Dx1), negative: less grip per newton as the load rises.
double magicFormulaPeakMu(double mu0, double load_share_per_dfz, double load_n, double nominal_load_n);

/// Longitudinal slip stiffness per newton of load, K_x/F_z = k_x·(1 + p_K2·dfz),
/// at least 0.1·k_x (a stiffness never reaches 0).
double longitudinalStiffnessPerLoad(double k_x, double load_share_per_dfz, double load_n, double nominal_load_n);

/// Cornering stiffness per newton of load, K_y/F_z = c_y·(p² + 1)/(p² + φ²)
/// with φ = F_z/F_z0 and p = `peak_load` (Pacejka's p_Ky2: K_y, a force per
/// rad, is largest at F_z = p·F_z0). c_y in 1/rad; F_z below 0 counts as 0.
double corneringStiffnessPerLoad(double c_y, double peak_load, double load_n, double nominal_load_n);

/// One direction of one tyre at one load: the peak force D (N), the shape C,
/// the curvature E and the stiffness K (N per unit slip); B = K/(C·D).
struct MagicFormulaCurve {
    double D = 0.0, C = 1.5, E = 0.0, K = 0.0;
    double B() const { return K / (C * D); }
    /// The slip (κ or tan α) at the peak: magicFormulaPeakInput(C, E)/B.
    double peakSlip() const;
};

/// The combined-slip forces (F_x, F_y), N, at slip ratio κ and tan α, by the
/// normalised-slip ellipse above (signs as the slips': F_x with κ, F_y with
/// tan α).
Vec2 combinedMagicFormula(double kappa, double tan_alpha, const MagicFormulaCurve& x, const MagicFormulaCurve& y);

/// The normalised curves the sub-steps use, sampled once per vehicle (each
/// depends only on C and E: load and ground scale D and the peak slip, not
/// the shape in normalised slip). Linear interpolation between samples of
/// the exact curve: the force within 1e-4 of D for the shapes of road tyres
/// (C 1.3-1.65, E −1 … 0.3), within 2e-3 at the edges of the ranges the
/// files allow (C 1.05 or 1.95, E −10 or 0.9) and 6e-3 past the peak at
/// C 1.9, E 0.9 (tests/physics/magic_formula_test.cpp). A table, because
/// a sine and two arc tangents a direction, a wheel and a sub-step cost
/// several times the rest of the tyre's work.
struct MagicFormulaTables {
    static constexpr int kSamples = 64;
    /// f(s)/s as a function of s in [0, 1]: the force per unit normalised
    /// slip on the rising side, a share of D (its value at 0 is C·z, the
    /// normalised slope). [0]: longitudinal, [1]: lateral.
    std::array<std::array<double, kSamples + 1>, 2> rise{};
    /// f(p) past the peak as a function of u = 1/p in [0, 1] (p ≥ 1, u = 0:
    /// the curve's limit sin(C·π/2) far past the peak).
    std::array<std::array<double, kSamples + 1>, 2> slide{};
    double rise_at_zero[2] = {0.0, 0.0};  ///< C·z, the normalised slope at 0

    /// f(s)/s at s (clamped to [0, 1]); `axis` 0 longitudinal, 1 lateral.
    double riseGain(int axis, double s) const { return lookUp(rise[axis], s); }
    /// f(p) at u = 1/p (clamped to [0, 1]).
    double slideFactor(int axis, double inv_p) const { return lookUp(slide[axis], inv_p); }

    static double lookUp(const std::array<double, kSamples + 1>& t, double at) {
        const double x = (at < 0.0 ? 0.0 : (at > 1.0 ? 1.0 : at)) * kSamples;
        int i = static_cast<int>(x);
        if (i >= kSamples) i = kSamples - 1;
        const double f = x - i;
        return t[static_cast<std::size_t>(i)] + f * (t[static_cast<std::size_t>(i) + 1] - t[static_cast<std::size_t>(i)]);
    }
};

/// One axle's Magic Formula numbers in SI (from the vehicle file's
/// tyres.magic_formula, vehicle_def.hpp), and the normalised slopes C·z of
/// its two curves (MagicFormulaTables::rise_at_zero).
struct MagicFormulaAxle {
    double nominal_load_n = 4000.0;
    double mu_x = 1.2, mu_y = 1.2;            ///< peak μ at the nominal load
    double mu_load_x = 0.0, mu_load_y = 0.0;  ///< their change per unit dfz, a share
    double k_x = 20.0, k_x_load = 0.0;        ///< K_x/F_z at the nominal load (per unit κ); its change per dfz
    double c_y = 11.46, c_y_peak_load = 2.0;  ///< K_y/F_z at the nominal load, 1/rad; p_Ky2
    double cz_x = 2.6, cz_y = 2.8;            ///< C·z of each curve
};

/// What the sub-steps need of a tyre at a load: its peak μ each way and
/// where its curves peak. The slip at the peak is z/B = C·z·D/K =
/// C·z·μ/(K/F_z): the load's share cancels, so it is finite at no load.
struct MagicFormulaAtLoad {
    double mu_x = 0.0, mu_y = 0.0;
    double peak_slip_ratio = 0.0;  ///< κ at the longitudinal peak
    double tan_peak_slip = 0.0;    ///< tan α at the lateral peak
};
MagicFormulaAtLoad magicFormulaAtLoad(const MagicFormulaAxle& a, double load_n);

/// The linear range's understeer gradient (the bicycle model: each axle's
/// load over its cornering stiffness) of tyres whose cornering stiffness per
/// newton of load is `front` and `rear` (1/rad, at their static loads, on
/// the road: the Magic Formula's scales with μ_road): 1/c_f − 1/c_r, rad per g.
double understeerGradient(double front_per_load, double rear_per_load);

/// The tables of the curves with shapes C_x, C_y and curvatures E_x, E_y.
/// From portableSin and portableAtan, so that every machine samples the same bits.
MagicFormulaTables magicFormulaTables(double C_x, double E_x, double C_y, double E_y);

}  // namespace traction::physics
