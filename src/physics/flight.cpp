#include "traction/physics/flight.hpp"

#include <cmath>

#include "traction/physics/constants.hpp"

namespace traction::physics {

double launchVerticalSpeed(double speed_along_mps, double angle_rad) {
    if (!(speed_along_mps > 0.0)) return 0.0;
    return speed_along_mps * std::tan(angle_rad);
}

double airtime(double vertical_speed_mps) { return vertical_speed_mps > 0.0 ? 2.0 * vertical_speed_mps / kGravity : 0.0; }

FlightStep flightStep(double height_m, double vertical_speed_mps, double dt) {
    return {height_m + vertical_speed_mps * dt - 0.5 * kGravity * dt * dt, vertical_speed_mps - kGravity * dt};
}

double landingLoad(double mass_kg, double impact_speed_mps, double duration_s) {
    if (!(impact_speed_mps > 0.0) || !(duration_s > 0.0)) return 0.0;
    return mass_kg * impact_speed_mps / duration_s;
}

}  // namespace traction::physics
