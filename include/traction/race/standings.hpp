#pragma once
// A race's standings from a World (traction::race, docs/race.md): each car's
// position, laps and next checkpoint, read from the World after each tick.
// No SDL, no renderer: a game with its own drawing ranks its cars with this.
//
// Position rule (the one the renderer's race panel and the play window's
// HUD had): a car that has done the race's laps ranks by the tick it did
// them; the others by checkpoints passed (laps × checkpoints + the next
// one), then by the straight distance from the car's centre to the middle of
// its next checkpoint, the nearer first; ties keep World::vehicles() order.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "traction/level.hpp"
#include "traction/world.hpp"

namespace traction::race {

struct StandingsConfig {
    /// The race's laps: a car that has done them is finished and keeps its
    /// place (the World goes on counting laps as it rolls on). 0: no end.
    int laps = 0;
};

/// One car's line in the standings.
struct CarStanding {
    VehicleId vehicle = 0;
    int position = 0;         ///< 1 = the leader
    int laps = 0;             ///< laps completed (at most the race's once finished)
    int next_checkpoint = 0;  ///< the checkpoint it must cross next (its index in the level)
    bool finished = false;    ///< has done the race's laps
    std::uint64_t finish_tick = 0;  ///< World::tick() when it did (0: not yet)
};

class Standings {
public:
    /// Throws std::invalid_argument for a null level or negative laps.
    explicit Standings(std::shared_ptr<const LevelDef> level, StandingsConfig config = {});

    /// After each tick (and once at the start): the standings of `world`'s
    /// cars now. Cars added or removed since the last call are taken in or
    /// dropped.
    void update(const World& world);

    /// Every car, in World::vehicles() order.
    const std::vector<CarStanding>& cars() const { return cars_; }
    /// Indices into cars() by position, the leader first.
    const std::vector<std::size_t>& order() const { return order_; }

    const StandingsConfig& config() const { return config_; }

private:
    std::shared_ptr<const LevelDef> level_;
    StandingsConfig config_;
    std::vector<CarStanding> cars_;
    std::vector<std::size_t> order_;
    std::vector<long> passed_;     ///< by car: checkpoints passed
    std::vector<double> to_next_;  ///< by car: to its next checkpoint's middle, m
};

}  // namespace traction::race
