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


/// The brakes' own deceleration (m/s², positive, a·m_wheel at each wheel)
/// that makes a whole car stop from speed_mps within distance_m (issue 10:
/// the measured distance already holds drag and rolling resistance). The
/// car decelerates by (B + μ_rr·m·g + c·v²)/(m + m_rot) with B = b·m, so
/// x = ln(1 + k·v²/d)/(2k) with k = c/(m + m_rot), d = the constant part;
/// solved for d, then for b. drag_nspm2: c = ½ρAC_d, N·s²/m² (positive);
/// rotating_mass_kg: Σ I/r² of what the brakes also stop (the wheels).
/// Never below 0.
double calibratedBrakeDeceleration(double speed_mps, double distance_m, double mass_kg,
                                   double drag_nspm2, double rolling_resistance,
                                   double rotating_mass_kg);

}  // namespace traction::physics
