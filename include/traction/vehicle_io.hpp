#pragma once
// Loading and saving vehicle and engine definitions (docs/vehicle-format.md).
// Every loader throws traction::LoadError naming the file and JSON path.
#include <string>

#include "traction/data_paths.hpp"  // the package's data folder, for bundled names
#include "traction/load_error.hpp"
#include "traction/vehicle_def.hpp"

namespace traction {

/// Loads a vehicle file. Its "engine" is a bundled engine name, a path
/// relative to the vehicle file, or an inline object.
VehicleDef loadVehicleFile(const std::string& path);

/// Loads a vehicle from JSON text; file_label names it in errors and is the
/// base for a relative engine path.
VehicleDef loadVehicleText(const std::string& text, const std::string& file_label);
/// The same with the folder a relative engine path is resolved against (a
/// definition inside another file: a replay's inline definition, whose
/// label is no path).
VehicleDef loadVehicleText(const std::string& text, const std::string& file_label, const std::string& base_dir);

/// A bundled vehicle name ("buggy") or a path to a file ("cars/my.json",
/// relative to base_dir unless absolute).
VehicleDef loadVehicle(const std::string& name_or_path, const std::string& base_dir = "");

EngineDef loadEngineFile(const std::string& path);
EngineDef loadEngineText(const std::string& text, const std::string& file_label);

/// Checks a definition built in code (the loader checks files as it reads
/// them): what the simulation relies on — positive masses, sizes, ratios and
/// inertias, falling gears, a rising torque curve, idle < redline, the shift
/// thresholds, four tyres lighter than the car. Throws LoadError(label, JSON
/// pointer of the field, detail). World::addVehicle calls it.
void validateVehicle(const VehicleDef& def, const std::string& label);

/// The definition as JSON text that loadVehicleText reads back equal (the
/// engine is written inline, so the text stands alone).
std::string saveVehicle(const VehicleDef& def);
std::string saveEngine(const EngineDef& def);

}  // namespace traction
