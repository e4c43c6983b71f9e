#pragma once
// A replay's events (format version 2, docs/replay-format.md "Events"): the
// game-side calls of a recorded match, read from and written to JSON, and
// applied to a World at their ticks. Shared by the reader (which applies
// them to a scratch World to check them, so a bad event is refused at load
// with its JSON path) and the playback.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "json/json_reader.hpp"
#include "traction/replay.hpp"
#include "traction/world.hpp"

namespace traction::detail {

/// The event at `o` (an element of "events"); `r` is the replay so far (its
/// level, ticks and cars read). Throws LoadError naming the member.
ReplayEvent readReplayEvent(jsonio::JsonObject o, const ReplayDef& r, const std::string& base_dir);

/// The event as one line of JSON.
std::string replayEventJson(const ReplayEvent& e);

/// Applies the event to `world`: `ids[i]` is the World's id of replay car i
/// (an AddVehicle sets it). Throws what the World throws for a value it
/// refuses (std::invalid_argument, LoadError for a definition; a car that
/// joins where it does not fit, unless `joins` says Overlap).
void applyReplayEvent(World& world, const ReplayDef& r, std::vector<VehicleId>& ids, const ReplayEvent& e,
                      World::Placement joins = World::Placement::Exact);

/// Where replay car i starts (its start pose, else its spawn's).
Pose replayCarPose(const World& world, const ReplayCar& car);

/// Which replay cars an AddVehicle event brings in (they do not start the run).
std::vector<bool> joiningCars(const ReplayDef& r);

}  // namespace traction::detail
