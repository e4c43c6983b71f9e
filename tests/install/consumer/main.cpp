// A game's first lines, against the installed package: load the bundled
// buggy and city, drive a second of full throttle.
#include <cstdio>
#include <memory>
#include <traction/level_io.hpp>
#include <traction/vehicle_io.hpp>
#include <traction/world.hpp>

int main() {
    auto buggy = std::make_shared<const traction::VehicleDef>(traction::loadVehicle("buggy"));
    auto city = std::make_shared<const traction::LevelDef>(traction::loadLevel("city"));
    traction::World world(city);
    const traction::VehicleId id = world.addVehicle(buggy, world.spawnPose(0));
    traction::DriverInput in;
    in.throttle = 1.0;
    world.setInput(id, in);
    for (int i = 0; i < 60; ++i) world.step();
    std::printf("%s %.0f kg, %.1f m/s after 1 s in %s\n", buggy->name.c_str(), buggy->body.mass_kg,
                world.state(id).speed_mps, city->name.c_str());
    return world.state(id).speed_mps > 2.0 ? 0 : 1;
}
