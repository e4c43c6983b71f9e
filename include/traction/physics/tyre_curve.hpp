#pragma once
// The slip-angle tyre curve (thesis §2.2.2.1 after Ming 1997).

namespace traction::physics {

/// Tyre adhesion at slip angle α (dimensionless, odd in α):
/// μ(α) = 2·μ_max·α_max·α / (α_max² + α²); its peak is μ_max at α = α_max.
/// alpha_rad, alpha_max_rad: rad; mu_max: dimensionless.
double tyreCurve(double alpha_rad, double mu_max, double alpha_max_rad);

/// Cornering force of one tyre, N (thesis §2.2.2.1, with decision 6):
/// −μ(α)·μ_road·F_load, i.e. against the slip.
double corneringForce(double alpha_rad, double mu_max, double alpha_max_rad, double mu_road,
                      double load_n);

}  // namespace traction::physics
