#include "traction/physics/differential.hpp"

#include <algorithm>
#include <cmath>

namespace traction::physics {

AxleSpins axleSpins(const DifferentialParams& d, const AxleWheels& w, double half) {
    // Each wheel's spin with `half` and its own Coulomb torque; the
    // differential's torque `moved` then adds w1·moved to the left and
    // takes it from the right.
    const double a_l = w.left.spin(half - w.left_friction * w.left_sign);
    const double a_r = w.right.spin(half - w.right_friction * w.right_sign);
    const double b_l = w.left.w1, b_r = w.right.w1;
    double moved = 0.0;
    switch (d.type) {
    case DifferentialType::Open: break;
    case DifferentialType::Locked:
    case DifferentialType::LimitedSlip: {
        moved = (a_r - a_l) / (b_l + b_r);  // what keeps them together
        if (d.type == DifferentialType::LimitedSlip) {
            const double cap = std::max(0.0, d.preload_nm) + std::max(0.0, d.locking_ratio) * std::fabs(2.0 * half);
            moved = std::clamp(moved, -cap, cap);
        }
        break;
    }
    case DifferentialType::Viscous: {
        // moved = −c·(ω_l' − ω_r'), solved with the spins it changes.
        const double diff = (a_l - a_r) / (1.0 + d.viscous_nm_s * (b_l + b_r));
        moved = -d.viscous_nm_s * diff;
        break;
    }
    }
    return {a_l + b_l * moved, a_r - b_r * moved, moved};
}

}  // namespace traction::physics
