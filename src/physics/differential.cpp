#include "traction/physics/differential.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace traction::physics {

AxleTorques splitAxleTorque(const DifferentialParams& p, double torque_nm, const AxleSide& left,
                            const AxleSide& right, double speed_mps, double radius_m, double dt_s) {
    const double half = 0.5 * torque_nm;
    if (p.type == DifferentialType::Open) return {half, half};
    const double dw = left.spin_rad_s - right.spin_rad_s;  // > 0: left turns faster
    if (dw == 0.0 || !(dt_s > 0.0)) return {half, half};
    // What the spin difference asks for: the slip difference it makes,
    // (Δω·r)/v, times the tyres' stiffness in series (each side takes half
    // the slip), as a torque at the wheels: each takes half of it as a force.
    const double slip = std::fabs(dw) * radius_m / std::max(std::fabs(speed_mps), 1.0);
    const double stiffness = left.stiffness_n * right.stiffness_n /
                             std::max(left.stiffness_n + right.stiffness_n, 1e-9);
    double moved = 2.0 * slip * stiffness * radius_m;
    // A sliding wheel's spin is its own: never past the torque that brings
    // the spins together in this tick (each side's inertia takes half the
    // relative change). Gripping wheels turn with the road; their tyres
    // take the torque (solveTyre's circle caps it).
    if (left.sliding || right.sliding) {
        const double inertia = left.inertia_kgm2 * right.inertia_kgm2 /
                               std::max(left.inertia_kgm2 + right.inertia_kgm2, 1e-9);
        moved = std::min(moved, 2.0 * inertia * std::fabs(dw) / dt_s);
    }
    if (p.type == DifferentialType::LimitedSlip)
        moved = std::min(moved, std::max(0.0, p.preload_nm) + std::clamp(p.locking_ratio, 0.0, 1.0) * std::fabs(torque_nm));
    // From the faster wheel to the slower.
    const double to_right = dw > 0.0 ? 0.5 * moved : -0.5 * moved;
    return {half - to_right, half + to_right};
}

}  // namespace traction::physics
