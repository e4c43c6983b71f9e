#pragma once
// The match every process of the example plays: the city, two buggies on
// spawns 0 and 1, each driven by the core's racing AI as its "local player".
// Every process builds it the same way from the same files; nothing in it
// reads a clock or a random device, so the processes agree bit for bit.
#include <cstdint>
#include <memory>
#include <vector>

#include "traction/level.hpp"
#include "traction/race_driver.hpp"
#include "traction/vehicle_def.hpp"
#include "traction/world.hpp"

namespace netplay {

inline constexpr int kPlayers = 2;

struct Match {
    std::shared_ptr<const traction::LevelDef> level;
    std::shared_ptr<const traction::VehicleDef> car;
    /// neutral_saves on every process: a peer saves a snapshot every tick
    /// and restores when it rolls back, the other peer at other ticks, the
    /// late joiner never; only neutral saves keep all of them on one run.
    traction::WorldConfig config;
};
Match loadMatch();

/// A World of the match at tick 0 with player p's car as vehicles()[p].
std::unique_ptr<traction::World> startWorld(const Match& m);
/// A World of the match's level with no cars: what a late joiner restores
/// the host's bytes into.
std::unique_ptr<traction::World> emptyWorld(const Match& m);

/// Player p's "hands": an AI driver (deterministic; its seed is p) on the
/// course of the match, seeing both cars.
traction::RaceDriver makePlayer(const Match& m, int p, const std::vector<traction::VehicleId>& cars);

}  // namespace netplay
