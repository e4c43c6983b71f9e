#pragma once
// The slip-angle tyre curve (thesis §2.2.2.1 after Ming 1997).
#include <algorithm>

namespace traction::physics {

/// Tyre adhesion at slip angle α (dimensionless, odd in α):
/// μ(α) = 2·μ_max·α_max·α / (α_max² + α²); its peak is μ_max at α = α_max.
/// alpha_rad, alpha_max_rad: rad; mu_max: dimensionless.
double tyreCurve(double alpha_rad, double mu_max, double alpha_max_rad);

/// Cornering force of one tyre, N (thesis §2.2.2.1, with decision 6):
/// −μ(α)·μ_road·F_load, i.e. against the slip.
double corneringForce(double alpha_rad, double mu_max, double alpha_max_rad, double mu_road,
                      double load_n);


// ---- v2: the curve past its peak falls to a sliding value (issue 10) -------
// The thesis (§2.1.7): "the produced force decreases after the wheels start
// to slip". One shape for both directions, in slip normalised by the peak's
// (s = α/α_max or κ/κ_max), as a fraction of the peak:
//   |s| ≤ 1: 2s/(1+s²)                         (Ming's curve, rising to 1)
//   |s| > 1: r + (1−r)·(2s/(1+s²))²             (falling smoothly to r)
// with r = μ_sliding/μ_peak of the ground. Flat (zero slope) at the peak on
// both sides; at a locked wheel (κ = −1, κ_max = 0.1: s = 10) it is within
// 0.04·(1−r) of r.

/// The normalised slip curve above, odd in s; slide_fraction r in [0, 1].
double slipCurveShape(double s, double slide_fraction);

/// Lateral μ at slip angle α with the fall to sliding: equal to tyreCurve up
/// to α_max, then falling toward slide_fraction·μ_max.
double lateralCurve(double alpha_rad, double mu_max, double alpha_max_rad, double slide_fraction);

/// Longitudinal μ at slip ratio κ = (ω·r − v)/|v| (> 0 driving, −1 locked):
/// rising to μ_max at κ_max, then falling toward slide_fraction·μ_max.
double longitudinalCurve(double slip_ratio, double mu_max, double peak_slip_ratio,
                         double slide_fraction);

/// Combined slip of a sliding tyre: the curve at the normalised combined slip
/// σ = √((κ/κ_max)² + (α/α_max)²), a magnitude (≥ 0) that acts against the
/// contact patch's slip velocity: the friction circle of a sliding tyre.
double combinedSlipMu(double slip_ratio, double alpha_rad, double mu_max, double peak_slip_ratio,
                      double alpha_max_rad, double slide_fraction);

/// Tyre load sensitivity: μ_max falls as the load rises past the static wheel
/// load, μ·(1 − k·(F/F₀ − 1)), held within [0.5, 1.5]·μ (a wheel with half
/// its static load grips k/2 better per newton). k = 0 turns it off.
inline double loadSensitiveMu(double mu_max, double load_n, double static_load_n, double sensitivity) {
    if (sensitivity <= 0.0 || static_load_n <= 0.0) return mu_max;
    const double f = 1.0 - sensitivity * (load_n / static_load_n - 1.0);
    return mu_max * std::clamp(f, 0.5, 1.5);
}

}  // namespace traction::physics
