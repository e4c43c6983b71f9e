#pragma once
// The first field in which two cars' states differ, for people hunting a
// desync: `traction diff` (two runs) and `traction run --synctest` (a run
// and its re-simulation).
#include <optional>
#include <string>

#include "traction/vehicle_state.hpp"

namespace traction::cli {

/// "position (12.5, 3.25) against (12.5, 3.2500001) m", or none when equal
/// in every field compared (position, heading, velocity, yaw rate, gear,
/// engine speed, each tyre's spin, load and sliding).
std::optional<std::string> stateDifference(const VehicleState& a, const VehicleState& b);

}  // namespace traction::cli
