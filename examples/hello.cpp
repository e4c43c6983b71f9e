// The README's C++ example: a buggy on the bundled city, full throttle and
// a little left, for three seconds at the World's 60 Hz.
#include <cstdio>
#include <memory>
#include <traction/level_io.hpp>
#include <traction/vehicle_io.hpp>
#include <traction/world.hpp>

int main() {
    auto city = std::make_shared<const traction::LevelDef>(traction::loadLevel("city"));
    auto buggy = std::make_shared<const traction::VehicleDef>(traction::loadVehicle("buggy"));
    traction::World world(city);
    const traction::VehicleId car = world.addVehicle(buggy, world.spawnPose(0));
    traction::DriverInput input;
    input.throttle = 1.0;
    input.steer = -0.2;  // a little left
    for (int tick = 0; tick < 180; ++tick) {
        world.setInput(car, input);
        world.step();
    }
    const traction::VehicleState& s = world.state(car);
    std::printf("after 3 s: %.1f km/h in gear %d at (%.1f, %.1f)\n", s.speed_mps * 3.6, s.gear, s.position.x,
                s.position.y);
    return s.speed_mps > 10.0 ? 0 : 1;
}
