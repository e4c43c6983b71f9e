#pragma once
// Braking (thesis §2.1.5, §4.6).

namespace traction::physics {

/// Constant braking acceleration that stops from speed_mps within
/// distance_m, m/s² (negative): a = −v²/(2·x).
double brakingDeceleration(double speed_mps, double distance_m);

/// Stopping distance from speed_mps at a constant deceleration, m:
/// x = v²/(2·|a|). The inverse of brakingDeceleration.
double stoppingDistance(double speed_mps, double deceleration_mps2);

/// Braking force on one wheel, N (negative, against the travel): a·m_wheel,
/// with m_wheel = load/g (thesis §2.1.5). decel_mps2: negative.
double wheelBrakingForce(double decel_mps2, double wheel_load_n);

}  // namespace traction::physics
