#include "traction/physics/gearbox.hpp"

#include "traction/physics/constants.hpp"

namespace traction::physics {

double wheelTorque(double engine_torque_nm, double gear_ratio, double final_drive) {
    return engine_torque_nm * gear_ratio * final_drive;
}

double tractionForce(double wheel_torque_nm, double wheel_radius_m) {
    return wheel_torque_nm / wheel_radius_m;
}

double wheelSpeedFromRpm(double rpm, double gear_ratio, double final_drive) {
    return 2.0 * kPi * rpm / (60.0 * gear_ratio * final_drive);
}

double rpmFromWheelSpeed(double wheel_rad_s, double gear_ratio, double final_drive) {
    return wheel_rad_s * 60.0 * gear_ratio * final_drive / (2.0 * kPi);
}

double roadSpeedFromRpm(double rpm, double gear_ratio, double final_drive, double wheel_radius_m) {
    return wheelSpeedFromRpm(rpm, gear_ratio, final_drive) * wheel_radius_m;
}

std::vector<double> topSpeedPerGear(const std::vector<double>& gear_ratios, double final_drive,
                                    double wheel_radius_m, double redline_rpm) {
    std::vector<double> speeds;
    speeds.reserve(gear_ratios.size());
    for (double g : gear_ratios)
        speeds.push_back(roadSpeedFromRpm(redline_rpm, g, final_drive, wheel_radius_m));
    return speeds;
}

double rpmAfterShift(double rpm_old, double gear_ratio_old, double gear_ratio_new) {
    return rpm_old * gear_ratio_new / gear_ratio_old;
}

int autoShiftDecision(double rpm, int gear, int gear_count, double shift_up_rpm,
                      double shift_down_rpm) {
    if (rpm > shift_up_rpm && gear < gear_count) return +1;
    if (rpm < shift_down_rpm && gear > 1) return -1;
    return 0;
}

}  // namespace traction::physics
