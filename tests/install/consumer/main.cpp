// A game's first lines, against the installed package: load the bundled
// buggy and city, drive a second of full throttle, and say where the data
// came from. `consumer NAME` loads the bundled level NAME instead (for the
// error that lists the folders searched).
#include <cstdio>
#include <memory>
#include <string>
#include <traction/data_paths.hpp>
#include <traction/level_io.hpp>
#include <traction/vehicle_io.hpp>
#include <traction/world.hpp>

int main(int argc, char** argv) {
    const std::string level_name = argc > 1 ? argv[1] : "city";
    try {
        auto buggy = std::make_shared<const traction::VehicleDef>(traction::loadVehicle("buggy"));
        auto level = std::make_shared<const traction::LevelDef>(traction::loadLevel(level_name));
        traction::World world(level);
        const traction::VehicleId id = world.addVehicle(buggy, world.spawnPose(0));
        traction::DriverInput in;
        in.throttle = 1.0;
        world.setInput(id, in);
        for (int i = 0; i < 60; ++i) world.step();
        std::printf("%s %.0f kg, %.1f m/s after 1 s in %s\n", buggy->name.c_str(),
                    buggy->body.mass_kg, world.state(id).speed_mps, level->name.c_str());
        std::printf("data: %s\n", traction::bundledPath(level_name + ".json", "level").c_str());
        return world.state(id).speed_mps > 2.0 ? 0 : 1;
    } catch (const traction::LoadError& e) {
        std::printf("error: %s\n", e.what());
        return 2;
    }
}
