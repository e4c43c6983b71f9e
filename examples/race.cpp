// Example 2: a race. The player against three Autopilot opponents on the
// city, two laps (the first to finish them wins); every impact is printed as a game would play a crash sound,
// scaled by how hard it was. The player's input would come from the keyboard
// or a pad (traction::render's PlaySession does that); here a bolder
// autopilot stands in for the player so the example runs on its own.
// The autopilots do not back out of a pile-up; the game does it for them: a
// car that has crossed no checkpoint for 15 s reverses out, steering the
// other way, for 2 s.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <vector>

#include "traction/autopilot.hpp"
#include "traction/level_io.hpp"
#include "traction/vehicle_io.hpp"
#include "traction/world.hpp"

using namespace traction;

namespace {

const char* kindName(BodyKind k) {
    switch (k) {
        case BodyKind::Vehicle: return "car";
        case BodyKind::Wall: return "wall";
        case BodyKind::Obstacle: return "obstacle";
        case BodyKind::Prop: return "prop";
    }
    return "?";
}

}  // namespace

int main() {
    auto level = std::make_shared<const LevelDef>(loadLevel("city"));
    auto buggy = std::make_shared<const VehicleDef>(loadVehicle("buggy"));
    World world(level);
    const VehicleId me = world.addVehicle(buggy, world.spawnPose(0));
    AutopilotConfig bold;
    bold.brake_grip = 0.7;  // brakes later into corners than the rivals
    Autopilot player(*level, *buggy, bold);
    std::vector<VehicleId> rivals;
    std::vector<Autopilot> pilots;
    for (int i = 1; i <= 3; ++i) {
        rivals.push_back(world.addVehicle(buggy, world.spawnPose(i)));
        pilots.emplace_back(*level, *buggy);
    }

    // The race is over when the winner has done two laps (or after 6 minutes).
    const int laps = 2;
    VehicleId winner = 0;
    const auto stuck_ticks = static_cast<std::uint64_t>(15.0 / world.dt());
    const auto back_ticks = static_cast<std::uint64_t>(2.0 / world.dt());
    const std::vector<VehicleId> cars = world.vehicles();  // me, then the rivals
    std::vector<std::uint64_t> last_crossing(cars.size(), 0);
    auto drive = [&](std::size_t k) {
        const VehicleState& s = world.state(cars[k]);
        DriverInput in = k == 0 ? player.drive(s) : pilots[k - 1].drive(s);
        const std::uint64_t since = world.tick() - last_crossing[k];
        if (since >= stuck_ticks) {
            if (since >= stuck_ticks + back_ticks) last_crossing[k] = world.tick();  // try again later
            in.reverse = true;
            in.throttle = 0.6;
            in.brake = 0.0;
            in.steer = -in.steer;
        }
        return in;
    };
    while (winner == 0 && world.tick() < 60 * 60 * 6) {
        for (std::size_t k = 0; k < cars.size(); ++k) world.setInput(cars[k], drive(k));
        world.step();

        for (const ContactEvent& e : world.contacts())
            if (e.approach_speed_mps > 2.0)  // a bump, not a scrape
                std::printf("t=%6.2f s  crash: %s %u hit %s %u at %.1f m/s (%.0f N*s) at (%.1f, %.1f)\n",
                            static_cast<double>(e.tick) * world.dt(), kindName(e.a.kind), e.a.id, kindName(e.b.kind), e.b.id,
                            e.approach_speed_mps, e.impulse_ns, e.point.x, e.point.y);
        for (const WorldEvent& e : world.events())
            if (e.kind == WorldEvent::Kind::Checkpoint || e.kind == WorldEvent::Kind::Lap) {
                for (std::size_t k = 0; k < cars.size(); ++k)
                    if (cars[k] == e.vehicle) last_crossing[k] = world.tick();
            }
        for (const WorldEvent& e : world.events())
            if (e.kind == WorldEvent::Kind::Lap) {
                std::printf("t=%6.2f s  car %u completes lap %d\n", static_cast<double>(e.tick) * world.dt(), e.vehicle, e.laps);
                if (e.laps == laps && winner == 0) winner = e.vehicle;
            }
    }
    // Standings: laps done, then checkpoints passed in the lap.
    std::vector<VehicleId> order = world.vehicles();
    auto done = [&](VehicleId id) { return world.progress(id).laps * 100 + world.progress(id).next_checkpoint; };
    std::stable_sort(order.begin(), order.end(), [&](VehicleId a, VehicleId b) { return done(a) > done(b); });
    std::printf("standings:");
    for (VehicleId id : order)
        std::printf(" %u%s (%d laps, next checkpoint %d)", id, id == me ? " (you)" : "", world.progress(id).laps,
                    world.progress(id).next_checkpoint);
    std::printf("\n");
    return winner != 0 ? 0 : 1;  // someone wins (ctest checks it)
}
