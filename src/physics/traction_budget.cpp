#include "traction/physics/traction_budget.hpp"

#include <cmath>

#include "traction/physics/constants.hpp"

namespace traction::physics {

double maxTyreAcceleration(double mu_adhesion, double grade_rad) {
    return mu_adhesion * kGravity * std::cos(grade_rad);
}

BudgetResult applyFrictionCircle(Vec2 demand_n, double budget_n) {
    const double total = demand_n.length();
    if (total <= budget_n) return {demand_n, false};
    const double budget = budget_n > 0.0 ? budget_n : 0.0;
    return {demand_n * (budget / total), true};
}

}  // namespace traction::physics
