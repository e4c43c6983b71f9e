#include "traction/physics/magic_formula.hpp"

#include <algorithm>
#include <cmath>

#include "traction/physics/portable_math.hpp"

namespace traction::physics {

namespace {
constexpr double kHalfPi = 1.5707963267948966;

// The Magic Formula's inner argument and its curve from a sine and an arc
// tangent: the tables use the portable ones (the same bits everywhere).
template <class Sin, class Atan>
double curve(double bx, double C, double E, Sin sin_fn, Atan atan_fn) {
    return sin_fn(C * atan_fn(bx - E * (bx - atan_fn(bx))));
}
}  // namespace

double magicFormula(double x, double B, double C, double D, double E) {
    return D * curve(B * x, C, E, [](double a) { return std::sin(a); }, [](double a) { return std::atan(a); });
}

double magicFormulaPeakInput(double C, double E) {
    // C·atan(w) = π/2 at the peak: w = tan(π/(2C)), w(z) = z − E·(z − atan z)
    // rising in z for E < 1 (dw/dz = 1 − E·z²/(1+z²) > 0).
    // Portable functions: the tables built from it are the same bits on every machine.
    const double target = portableSin(kHalfPi / C) / portableCos(kHalfPi / C);
    double lo = 0.0, hi = 1.0;
    const auto w = [E](double z) { return z - E * (z - portableAtan(z)); };
    while (w(hi) < target && hi < 1e12) hi *= 2.0;
    for (int i = 0; i < 200 && hi - lo > 1e-14 * hi; ++i) {
        const double mid = 0.5 * (lo + hi);
        (w(mid) < target ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

double normalisedMagicFormula(double s, double C, double E, double z_peak) {
    return curve(z_peak * s, C, E, [](double a) { return std::sin(a); }, [](double a) { return std::atan(a); });
}

double magicFormulaPeakMu(double mu0, double load_share_per_dfz, double load_n, double nominal_load_n) {
    const double dfz = load_n / nominal_load_n - 1.0;
    return mu0 * std::clamp(1.0 + load_share_per_dfz * dfz, 0.5, 1.5);
}

double longitudinalStiffnessPerLoad(double k_x, double load_share_per_dfz, double load_n, double nominal_load_n) {
    const double dfz = load_n / nominal_load_n - 1.0;
    return k_x * std::max(1.0 + load_share_per_dfz * dfz, 0.1);
}

double corneringStiffnessPerLoad(double c_y, double peak_load, double load_n, double nominal_load_n) {
    const double phi = std::max(load_n, 0.0) / nominal_load_n, p2 = peak_load * peak_load;
    return c_y * (p2 + 1.0) / (p2 + phi * phi);
}

double MagicFormulaCurve::peakSlip() const { return magicFormulaPeakInput(C, E) / B(); }

Vec2 combinedMagicFormula(double kappa, double tan_alpha, const MagicFormulaCurve& x, const MagicFormulaCurve& y) {
    const double kx = x.peakSlip(), ky = y.peakSlip();
    const double qx = kappa / kx, qy = tan_alpha / ky, s = std::sqrt(qx * qx + qy * qy);
    if (s == 0.0) return {};
    // F = D·f(s)·q/s with f the curve at s times the peak slip: the pure
    // curve of each direction at the combined normalised slip.
    const double fx = magicFormula(s * kx, x.B(), x.C, x.D, x.E), fy = magicFormula(s * ky, y.B(), y.C, y.D, y.E);
    return {fx * qx / s, fy * qy / s};
}

MagicFormulaAtLoad magicFormulaAtLoad(const MagicFormulaAxle& a, double load_n) {
    MagicFormulaAtLoad r;
    r.mu_x = magicFormulaPeakMu(a.mu_x, a.mu_load_x, load_n, a.nominal_load_n);
    r.mu_y = magicFormulaPeakMu(a.mu_y, a.mu_load_y, load_n, a.nominal_load_n);
    r.peak_slip_ratio = a.cz_x * r.mu_x / longitudinalStiffnessPerLoad(a.k_x, a.k_x_load, load_n, a.nominal_load_n);
    r.tan_peak_slip = a.cz_y * r.mu_y / corneringStiffnessPerLoad(a.c_y, a.c_y_peak_load, load_n, a.nominal_load_n);
    return r;
}

double understeerGradient(double front_per_load, double rear_per_load) {
    return 1.0 / front_per_load - 1.0 / rear_per_load;
}

MagicFormulaTables magicFormulaTables(double C_x, double E_x, double C_y, double E_y) {
    MagicFormulaTables t;
    const double C[2] = {C_x, C_y}, E[2] = {E_x, E_y};
    constexpr int n = MagicFormulaTables::kSamples;
    for (int a = 0; a < 2; ++a) {
        const double z = magicFormulaPeakInput(C[a], E[a]);
        const auto f = [&](double s) { return curve(z * s, C[a], E[a], portableSin, portableAtan); };
        t.rise_at_zero[a] = C[a] * z;
        for (int i = 0; i <= n; ++i) {
            const double s = static_cast<double>(i) / n;
            t.rise[a][static_cast<std::size_t>(i)] = i == 0 ? C[a] * z : f(s) / s;
            const double u = static_cast<double>(i) / n;
            // Far past the peak (u = 0) the arc tangent is π/2: sin(C·π/2).
            t.slide[a][static_cast<std::size_t>(i)] = i == 0 ? portableSin(C[a] * kHalfPi) : f(1.0 / u);
        }
    }
    return t;
}

}  // namespace traction::physics
