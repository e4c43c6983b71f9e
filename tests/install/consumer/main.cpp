// A game's first lines: load the bundled buggy through the installed package.
#include <cstdio>
#include <traction/vehicle_io.hpp>

int main() {
    const traction::VehicleDef buggy = traction::loadVehicle("buggy");
    std::printf("%s %.0f kg\n", buggy.name.c_str(), buggy.body.mass_kg);
    return buggy.body.mass_kg == 2200.0 ? 0 : 1;
}
