#pragma once
// What a driver (player, replay, AI) asks of a vehicle for the coming ticks.

namespace traction {

struct DriverInput {
    double throttle = 0.0;   ///< 0..1
    double brake = 0.0;      ///< 0..1, all four wheels
    double steer = 0.0;      ///< −1 full left .. +1 full right
    double handbrake = 0.0;  ///< 0..1, rear wheels only
    /// Automatic gearbox: the selector. true engages reverse (and false
    /// drive) once the car is nearly stopped (|v| < 1 m/s).
    bool reverse = false;
    /// Manual gearbox: +1 shift up, −1 shift down (from 1st at standstill:
    /// reverse); 0 none. Acted on once per request: set it for one tick.
    int shift = 0;
};

}  // namespace traction
