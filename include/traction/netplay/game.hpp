#pragma once
// What netplay runs: a game behind one small interface (step with every
// seat's input, save and restore a slot, state bytes, a hash), and the
// race it runs here, RaceGame: a World of a level in
// WorldConfig::neutral_saves (the peers save at other ticks, a late joiner
// never: only neutral saves keep them on one run), a car per filled seat,
// and an AI driver (traction::RaceDriver) for each bot seat, the drivers'
// state saved and restored with the World. A seat's car is a player's (its
// inputs come from the network) or a bot's (its driver computes them from
// the state on every peer alike: bots cost no bandwidth and never
// mispredict). Which seat is which is state too, so a player who leaves and
// whose car an AI driver takes is the same on every peer.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "traction/level.hpp"
#include "traction/netplay/wire.hpp"
#include "traction/race_driver.hpp"
#include "traction/speed_plan.hpp"
#include "traction/vehicle_def.hpp"
#include "traction/world.hpp"

namespace traction::netplay {

/// What every peer builds alike: the level, the car, the seats, the race.
struct MatchDef {
    std::shared_ptr<const LevelDef> level;
    std::shared_ptr<const VehicleDef> vehicle;
    int players = 2;  ///< seats 0..players-1; seat 0 is the host's
    int bots = 0;     ///< seats players..players+bots-1
    int laps = 3;
    double tick_hz = 60.0;
    /// The racing line and speed plan the bots drive (computeCourse of the
    /// level and vehicle); made from them when null.
    std::shared_ptr<const RaceCourse> course;
    int seats() const { return players + bots; }
};

/// FNV-1a of the level's or the vehicle's saved text (saveLevelText,
/// saveVehicle), low bit set: two peers load the same content or are refused.
std::uint64_t contentHash(const LevelDef& level);
std::uint64_t contentHash(const VehicleDef& vehicle);
/// The build's determinism identity: the state hash of a fixed scenario (a
/// buggy on open asphalt for 240 ticks, steering and braking, neutral
/// saves). Two builds that step the World differently (another compiler's
/// floating point, another Box2D) give other identities and are refused at
/// the handshake, before they could desync.
std::uint64_t determinismIdentity();

/// The frame's inputs, a seat each (only player seats with a car read theirs),
/// and the seat events to apply before its step.
struct FrameInput {
    std::vector<WireInput> seats;
    std::vector<SeatEvent> events;
};

/// The game netplay steps, saves and restores. step(), save() and restore()
/// must be deterministic functions of the state and the inputs: every peer
/// calls them in other orders (rollbacks), and ends at the same hash.
class NetGame {
public:
    virtual ~NetGame() = default;
    /// Frames played: the next frame to step.
    virtual std::uint32_t tick() const = 0;
    virtual void step(const FrameInput& in) = 0;
    /// Keeps the state now in a slot (0..slots-1), overwriting it; restores one.
    virtual void save(std::size_t slot) = 0;
    virtual void restore(std::size_t slot) = 0;
    /// The state now as bytes another process restores (a late joiner's, a desync dump).
    virtual std::vector<std::uint8_t> saveBytes() const = 0;
    /// Throws std::invalid_argument (naming what is wrong) for bytes it cannot take.
    virtual void restoreBytes(const std::vector<std::uint8_t>& bytes) = 0;
    virtual std::uint64_t hash() const = 0;
    /// Whether seat s has a car driven by a player (its inputs are needed).
    virtual bool needsInput(int seat) const = 0;
};

/// A seat's state in the race.
struct SeatState {
    SeatKind kind = SeatKind::Open;
    VehicleId car = 0;  ///< 0: no car yet
};

class RaceGame final : public NetGame {
public:
    /// A race at tick 0: seats 0..players-1 get their cars as `starting`
    /// says (a late joiner's seat starts without one), each bot seat its car
    /// and driver; cars start on gridPoses(level, racing line, vehicle, seats)[seat].
    /// `slots` snapshot slots.
    RaceGame(MatchDef match, const std::vector<bool>& starting, std::size_t slots);
    /// An empty race of the match, for restoreBytes.
    RaceGame(MatchDef match, std::size_t slots);
    ~RaceGame() override;

    std::uint32_t tick() const override;
    void step(const FrameInput& in) override;
    void save(std::size_t slot) override;
    void restore(std::size_t slot) override;
    std::vector<std::uint8_t> saveBytes() const override;
    void restoreBytes(const std::vector<std::uint8_t>& bytes) override;
    std::uint64_t hash() const override;
    bool needsInput(int seat) const override;

    const World& world() const;
    const MatchDef& match() const;
    const std::vector<SeatState>& seats() const;
    /// Where a late joiner's car goes now: its grid spot if no car is within
    /// 8 m of it and the car fits there (World::overlapsAt), else the first
    /// spot of a longer grid that is, else World::nearestFreePose of its own.
    Pose placeFor(int seat) const;
    /// Whether every car has done the match's laps.
    bool allFinished() const;
    /// A bug only this peer has (tests of the desync report): before every
    /// play of frame `frame` the first car gets a 3 kN·s shove.
    void injectDesyncAt(std::uint32_t frame);
    /// Cars' checkpoints passed, in seat order (laps × checkpoints + the next one), -1 for no car.
    std::vector<int> checkpointsPassed() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace traction::netplay
