#pragma once
// The traction budget and friction circle (thesis §2.1.7, §4.9).
#include "traction/vec2.hpp"

namespace traction::physics {

/// Adhesion coefficient (dimensionless): μ_tyre·μ_road (thesis §2.1.7).
inline double adhesion(double mu_tyre, double mu_road) { return mu_tyre * mu_road; }

/// Largest force one tyre can transmit, N: μ_adhesion·F_load (thesis §2.1.7).
inline double maxTyreForce(double mu_adhesion, double load_n) { return mu_adhesion * load_n; }

/// Largest acceleration of a tyre's share of mass, m/s²: μ·g·cos θ (thesis §4.9).
double maxTyreAcceleration(double mu_adhesion, double grade_rad = 0.0);

struct BudgetResult {
    Vec2 force;              ///< the force to apply (x longitudinal, y lateral), N
    bool saturated = false;  ///< the demand was past the budget and was scaled
};

/// The friction circle (thesis §2.1.7): a demand within budget_n is returned
/// unchanged; one beyond it is scaled by budget/|demand| onto the circle, so
/// its direction is kept. The thesis does this with accelerations of the
/// tyre's mass share; dividing both sides by that mass gives the same result.
BudgetResult applyFrictionCircle(Vec2 demand_n, double budget_n);

}  // namespace traction::physics
