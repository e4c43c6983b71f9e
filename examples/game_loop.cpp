// Example 1: the minimal game loop. The physics runs at a fixed tick (60 Hz);
// the game draws at whatever rate its frames come (here a jittery 50 to 144
// frames a second, simulated), blending the last two ticks' poses so the car
// moves smoothly between them. A real game draws a sprite where this prints.
#include <cstdio>
#include <memory>

#include "traction/level_io.hpp"
#include "traction/vehicle_io.hpp"
#include "traction/world.hpp"

int main() {
    using namespace traction;
    auto level = std::make_shared<const LevelDef>(loadLevel("city"));  // a bundled level
    World world(level);
    const VehicleId car = world.addVehicle(std::make_shared<const VehicleDef>(loadVehicle("buggy")),
                                           world.spawnPose(0));

    const double tick = world.dt();  // s
    double accumulator = 0.0;        // time not yet simulated, s
    double clock = 0.0;              // game time, s
    // Frame times of a game that stutters now and then, s.
    const double frames[] = {1.0 / 144, 1.0 / 60, 1.0 / 50, 1.0 / 90, 1.0 / 120};
    int frame = 0;
    while (clock < 5.0) {
        const double frame_s = frames[frame++ % 5];
        clock += frame_s;
        accumulator += frame_s;

        // Input once a frame: full throttle, a gentle left after 2 s.
        DriverInput in;
        in.throttle = 1.0;
        in.steer = clock > 2.0 ? -0.3 : 0.0;
        world.setInput(car, in);

        // As many fixed ticks as the frame's time holds.
        while (accumulator >= tick) {
            world.step();
            accumulator -= tick;
            for (const WorldEvent& e : world.events())
                if (e.kind == WorldEvent::Kind::Checkpoint)
                    std::printf("  tick %llu: checkpoint %d\n", static_cast<unsigned long long>(e.tick), e.checkpoint);
        }

        // Draw: the pose between the last two ticks, alpha of the way.
        const double alpha = accumulator / tick;
        const Pose p = world.interpolatedPose(car, alpha);
        if (frame % 40 == 0)
            std::printf("frame %4d t=%.2f s: car at (%.2f, %.2f) m heading %.1f deg, %.1f km/h, gear %d\n", frame,
                        clock, p.position.x, p.position.y, p.heading_rad * 57.29578, world.state(car).speed_mps * 3.6,
                        world.state(car).gear);
    }
    // A car that drove for 5 s at full throttle has moved: this example fails
    // (for ctest) if it has not.
    const double moved = (world.state(car).position - world.spawnPose(0).position).length();
    std::printf("%llu ticks in %d frames; moved %.1f m\n", static_cast<unsigned long long>(world.tick()), frame, moved);
    return moved > 20.0 ? 0 : 1;
}
