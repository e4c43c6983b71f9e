#pragma once
// Transmission: gear and final-drive ratios between engine and wheel
// (thesis §2.1.2.2–2.1.3, §4.5).
#include <vector>

namespace traction::physics {

/// Wheel torque, N·m: τ_engine·g_k·G (thesis §2.1.2.2).
double wheelTorque(double engine_torque_nm, double gear_ratio, double final_drive);

/// Traction force of all driven wheels together, N: τ_wheel / r_wheel (thesis §2.1.2).
double tractionForce(double wheel_torque_nm, double wheel_radius_m);

/// Wheel angular speed from engine speed, rad/s: 2π·rpm / (60·g_k·G) (thesis §2.1.3).
double wheelSpeedFromRpm(double rpm, double gear_ratio, double final_drive);

/// Engine speed from wheel angular speed, rev/min: the inverse of wheelSpeedFromRpm.
double rpmFromWheelSpeed(double wheel_rad_s, double gear_ratio, double final_drive);

/// Road speed without slip, m/s: ω_wheel·r_wheel (thesis §2.1.3).
double roadSpeedFromRpm(double rpm, double gear_ratio, double final_drive, double wheel_radius_m);

/// Theoretical top speed of each gear at redline, m/s, in gear order
/// (thesis tab. 2: resistance forces are not subtracted).
std::vector<double> topSpeedPerGear(const std::vector<double>& gear_ratios, double final_drive,
                                    double wheel_radius_m, double redline_rpm);

/// Engine speed after a shift at constant road speed, rev/min:
/// rpm_old·g_new/g_old (thesis §2.1.2.3).
double rpmAfterShift(double rpm_old, double gear_ratio_old, double gear_ratio_new);

/// The thesis's automatic shift rule (§2.1.2.3): +1 (up) when rpm exceeds
/// shift_up_rpm and a higher gear exists, −1 (down) when rpm falls below
/// shift_down_rpm and a lower gear exists, else 0. gear: 1-based forward gear;
/// gear_count: number of forward gears.
int autoShiftDecision(double rpm, int gear, int gear_count, double shift_up_rpm,
                      double shift_down_rpm);

}  // namespace traction::physics
