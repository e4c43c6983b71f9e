#pragma once
// Physical constants shared by the model (SI units).
namespace traction::physics {

/// Acceleration due to gravity, m/s² (thesis §4.3).
inline constexpr double kGravity = 9.81;
/// Mass density of air at sea level, kg/m³ (thesis §4.2).
inline constexpr double kAirDensity = 1.29;
inline constexpr double kPi = 3.14159265358979323846;

/// Degrees → radians.
constexpr double degToRad(double deg) { return deg * kPi / 180.0; }
/// Radians → degrees.
constexpr double radToDeg(double rad) { return rad * 180.0 / kPi; }
/// km/h → m/s.
constexpr double kmhToMps(double kmh) { return kmh / 3.6; }
/// m/s → km/h.
constexpr double mpsToKmh(double mps) { return mps * 3.6; }

/// The sign of v: +1, −1, or 0 (for ±0 and NaN).
constexpr double sign(double v) { return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0); }

}  // namespace traction::physics
