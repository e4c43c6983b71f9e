// Example 2: a race. The player against three AI drivers (RaceDriver,
// docs/ai.md) on the city, two laps (the first to finish them wins); every
// impact is printed as a game would play a crash sound, scaled by how hard it
// was. The player's input would come from the keyboard or a pad
// (traction::render's PlaySession does that); here another AI driver of a
// lower skill stands in for the player so the example runs on its own. The
// drivers get themselves out of trouble; a game may still respawn a car stuck
// for long, keeping its laps (World::respawnVehicle), as shown here.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "traction/level_io.hpp"
#include "traction/race_driver.hpp"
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

// A car stuck for 8 s (its driver backs out of a wall or a pile-up in less
// when a way out exists) goes back to the middle
// of the last checkpoint it crossed, facing the next: the race goes on.
void respawnIfStuck(World& w, VehicleId id, int& stuck_ticks) {
    stuck_ticks = w.state(id).speed_mps < 1.0 ? stuck_ticks + 1 : 0;
    if (stuck_ticks < 8 * 60) return;
    stuck_ticks = 0;
    const auto& cps = w.level()->checkpoints;
    const int n = static_cast<int>(cps.size());
    const int next = w.progress(id).next_checkpoint;
    const LevelCheckpoint& from = cps[static_cast<std::size_t>((next + n - 1) % n)];
    const LevelCheckpoint& to = cps[static_cast<std::size_t>(next)];
    const Vec2 a = (from.a + from.b) * 0.5, b = (to.a + to.b) * 0.5;
    w.respawnVehicle(id, Pose{a, std::atan2(b.y - a.y, b.x - a.x)});
    // Checkpoints as a player reads them, from 1.
    std::printf("t=%6.2f s  car %u stuck: respawned at checkpoint %d\n", static_cast<double>(w.tick()) * w.dt(), id,
                (next + n - 1) % n + 1);
}

}  // namespace

int main() {
    auto level = std::make_shared<const LevelDef>(loadLevel("city"));
    auto buggy = std::make_shared<const VehicleDef>(loadVehicle("buggy"));
    World world(level);
    const VehicleId me = world.addVehicle(buggy, world.spawnPose(0));
    std::vector<VehicleId> rivals;
    for (int i = 1; i <= 3; ++i) rivals.push_back(world.addVehicle(buggy, world.spawnPose(i)));
    // One course (racing line and speed plan) for every driver of this car on
    // this level: computed once, shared.
    const std::shared_ptr<const RaceCourse> course = computeCourse(*level, *buggy);
    std::printf("predicted lap: %.2f s\n", RaceDriver(course).plan().lap_time_s);
    RaceDriverConfig stand_in;
    stand_in.skill = 0.7;  // the "player": a little slower, wandering off its line
    stand_in.seed = 42;
    RaceDriver player(course, stand_in);
    std::vector<RaceDriver> pilots;
    for (std::size_t i = 0; i < rivals.size(); ++i) pilots.emplace_back(course, RaceDriverConfig{1.0, i});
    // Each sees every car (World::vehicles), to keep off them and pass.
    player.setRivals(world.vehicles());
    for (RaceDriver& p : pilots) p.setRivals(world.vehicles());

    // The race is over when the winner has done two laps (or after 6 minutes).
    const int laps = 2;
    VehicleId winner = 0;
    std::vector<int> stuck(5, 0);  // by vehicle id
    while (winner == 0 && world.tick() < 60 * 60 * 6) {
        world.setInput(me, player.drive(world, me));
        for (std::size_t i = 0; i < rivals.size(); ++i) world.setInput(rivals[i], pilots[i].drive(world, rivals[i]));
        world.step();
        for (VehicleId id : world.vehicles()) respawnIfStuck(world, id, stuck[id]);

        for (const ContactEvent& e : world.contacts())
            if (e.approach_speed_mps > 2.0)  // a bump, not a scrape
                std::printf("t=%6.2f s  crash: %s %u hit %s %u at %.1f m/s (%.0f N*s) at (%.1f, %.1f)\n",
                            static_cast<double>(e.tick) * world.dt(), kindName(e.a.kind), e.a.id, kindName(e.b.kind), e.b.id,
                            e.approach_speed_mps, e.impulse_ns, e.point.x, e.point.y);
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
        std::printf(" car %u%s (%d laps, next checkpoint %d)", id, id == me ? " (you)" : "", world.progress(id).laps,
                    world.progress(id).next_checkpoint + 1);
    std::printf("\n");
    return winner != 0 ? 0 : 1;  // someone wins (ctest checks it)
}
