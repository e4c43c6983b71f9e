// Example 4: rollback. Rollback netcode (and a "rewind" button) keeps a
// snapshot, runs on with guessed inputs, and when the real input arrives goes
// back and runs again. Here: save at tick 120 while two cars shove each other
// against a wall, run 180 ticks, restore, run the same 180 ticks again: the
// state hashes agree tick for tick. Then a different input from the snapshot
// gives a different run (the point of rolling back). The World runs with
// WorldConfig::neutral_saves, so the run that saved is also the one a world
// that never saved takes (a spectator, a replay): that is checked too.
#include <cstdio>
#include <memory>
#include <vector>

#include "traction/surface.hpp"
#include "traction/vehicle_io.hpp"
#include "traction/world.hpp"

using namespace traction;

namespace {

std::vector<std::uint64_t> run(World& w, VehicleId a, VehicleId b, double steer_b, int ticks) {
    std::vector<std::uint64_t> hashes;
    for (int i = 0; i < ticks; ++i) {
        DriverInput in;
        in.throttle = 1.0;
        w.setInput(a, in);
        in.steer = steer_b;
        w.setInput(b, in);
        w.step();
        hashes.push_back(w.stateHash());
    }
    return hashes;
}

}  // namespace

int main() {
    WorldConfig config;
    config.neutral_saves = true;  // saving never changes the run
    auto buggy = std::make_shared<const VehicleDef>(loadVehicle("buggy"));
    auto make = [&](World& w) {
        w.addWall({{20.0, -20.0}, {20.0, 20.0}}, false);
        w.addVehicle(buggy, Pose{{5.0, 0.0}, 0.0});
        w.addVehicle(buggy, Pose{{-2.0, 0.3}, 0.0});
    };
    World world(std::make_shared<UniformGround>(builtinSurface("asphalt")), config);
    make(world);
    const VehicleId a = world.vehicles()[0], b = world.vehicles()[1];
    run(world, a, b, 0.0, 120);
    // A spectator's world that never saves.
    World spectator(std::make_shared<UniformGround>(builtinSurface("asphalt")), config);
    make(spectator);
    run(spectator, a, b, 0.0, 120);
    const auto watched = run(spectator, a, b, 0.2, 180);

    const WorldSnapshot snap = world.saveState();  // tick 120: both cars against the wall
    const auto first = run(world, a, b, 0.2, 180);
    world.restoreState(snap);
    const auto again = run(world, a, b, 0.2, 180);
    world.restoreState(snap);
    const auto other = run(world, a, b, -0.5, 180);

    std::printf("saved at tick %llu; after 180 more ticks: %016llx, again %016llx, other input %016llx\n",
                static_cast<unsigned long long>(snap.tick()), static_cast<unsigned long long>(first.back()),
                static_cast<unsigned long long>(again.back()), static_cast<unsigned long long>(other.back()));
    const bool same = first == again, differs = other.back() != first.back(), neutral = watched == first;
    std::printf("replayed run %s; other input %s; a world that never saved %s\n",
                same ? "identical bit for bit" : "DIFFERS", differs ? "differs, as it should" : "SAME",
                neutral ? "agrees" : "DIFFERS");
    return same && differs && neutral ? 0 : 1;
}
