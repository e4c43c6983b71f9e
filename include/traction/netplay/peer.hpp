#pragma once
// A netplay peer: the host of a match or a client of one (docs/netplay.md).
//
// The host owns the match: it listens, checks each client's handshake
// (protocol version and the build's determinism identity in Hello, the
// level's and vehicle's content hashes in Ready: a mismatch is refused by
// name), gives it a seat and a session token, starts the race, relays
// every seat's inputs to every client (a star: two clients are two legs
// apart), decides when a late joiner's car comes and when a leaver's car
// goes to an AI driver (seat events, in the state), sends a late joiner
// or a spectator the state as bytes, and ends the match. Each side predicts,
// rolls back (rollback.hpp), keeps its clock in step with the other's
// (time_sync.hpp), exchanges the hash of every confirmed frame and, on a
// difference, reports a desync and dumps its state.
//
// Every message from the network is checked before it is used: one that
// does not decode, carries another connection's token, speaks for another
// seat, or names frames outside the window is dropped and counted, never
// applied. A peer that sends nothing valid for `silence_s` is taken as gone
// (a flood of anything else does not keep it alive).
//
// One thread: update() does everything, a turn at a time (network, the
// frames due, sends); run() loops it until the match ends.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "traction/driver_input.hpp"
#include "traction/netplay/game.hpp"
#include "traction/netplay/link_sim.hpp"
#include "traction/netplay/wire.hpp"
#include "traction/world.hpp"

namespace traction::netplay {

/// How the local player's inputs are made when no window gives them.
enum class LocalDriver { Neutral, Ai };

struct PeerOptions {
    // ---- both ----
    std::string name = "player";
    LocalDriver driver = LocalDriver::Neutral;
    /// Input delay, frames; -1: the host chooses it from the round trip.
    int input_delay = -1;
    /// The prediction barrier, frames (the host's is the match's).
    std::uint32_t max_prediction = 16;
    /// The frame clock's speed: 1 real time (60 Hz of the wall clock); more
    /// for tests only (`--fast`: 8).
    double clock_speed = 1.0;
    LinkConfig link;                 ///< the simulated link in front of this peer
    double silence_s = 5.0;          ///< wall s without a valid message: the other side is gone
    double timeout_s = 600.0;        ///< wall s: the whole match at most
    std::string dump_dir = ".";      ///< where a desync's state is written
    bool verbose = false;            ///< a line for each connection, event and refusal
    // ---- host ----
    std::string bind = "0.0.0.0";
    std::uint16_t port = 0;          ///< 0: any free one (port() says which)
    std::string level_ref = "city", vehicle_ref = "buggy";  ///< as the clients load them
    std::uint32_t ticks = 0;         ///< the match's length; 0: until every car has its laps
    int spectators = 0;              ///< spectators the host takes (each gets the state)
    /// Start once every player seat is taken and ready (headless); false:
    /// when start() is called (the window's Enter).
    bool auto_start = true;
    // ---- client ----
    std::string host = "127.0.0.1";
    bool spectator = false;
    std::uint32_t join_at = 0;       ///< take the car once the host is at this tick (0: at once)
    std::uint32_t leave_at = 0;      ///< leave the match at this frame (tests; 0: stay to the end)
    std::uint32_t inject_desync_at = 0;  ///< tests: this peer alone shoves a car before that frame (RaceGame::injectDesyncAt)
    std::uint32_t vanish_at = 0;     ///< stop dead at this frame, saying nothing (tests: a crash or a pulled cable)
};

enum class Phase { Connecting, Lobby, Running, Finished, Failed };

/// What a lobby line shows.
struct PeerStatus {
    Phase phase = Phase::Connecting;
    bool host = false;
    int my_seat = -1;                 ///< -1: a spectator or not seated yet
    std::vector<LobbySeat> seats;
    std::uint32_t frame = 0;          ///< the next frame to play
    std::uint32_t ticks = 0;          ///< the match's length (0: by laps)
    std::uint32_t input_delay = 0;
    double rtt_ms = 0.0;              ///< client: to the host; host: the largest of its clients'
    std::string message;              ///< the last thing said (a refusal, a leaver, a desync)
};

/// Datagrams and messages dropped, by why.
struct DropCounts {
    std::uint64_t unknown_source = 0;  ///< no connected peer at that address, not a connection request
    std::uint64_t oversized = 0;       ///< larger than a datagram ENet sends
    std::uint64_t malformed = 0;       ///< did not decode (wire.hpp's checks)
    std::uint64_t forged = 0;          ///< another connection's token, or another seat's inputs
    std::uint64_t out_of_place = 0;    ///< a message its sender may not send now (a Fin to the host, Inputs before the race)
    std::uint64_t refused_inputs = 0;  ///< inputs of frames outside the window
    std::uint64_t total() const { return unknown_source + oversized + malformed + forged + out_of_place + refused_inputs; }
};

struct PeerResults {
    bool ok = false;                  ///< the match ran to its end (desyncs aside)
    std::string error;                ///< why not
    std::uint32_t ticks = 0;          ///< frames played to the end
    std::uint64_t state_hash = 0;     ///< the game's hash at the end
    std::uint64_t desyncs = 0;        ///< frames whose hashes differed
    std::uint64_t rollbacks = 0, max_depth = 0, resimulated = 0;
    std::uint64_t predicted_frames = 0, frames_played = 0;
    std::uint64_t stalled_frames = 0;  ///< clock frames in which the peer was held at the barrier
    std::uint64_t clock_frames = 0;    ///< clock frames from the start to the end
    double waited_frames = 0.0;        ///< frames time sync waited
    std::uint32_t input_delay = 0;
    double rtt_ms = 0.0;
    DropCounts dropped;
    LinkStats link;
    std::vector<std::string> dumps;    ///< desync dumps written
    std::vector<int> checkpoints;      ///< per seat, laps × checkpoints + the next one (-1: no car)
    std::vector<SeatKind> seats;       ///< each seat's kind at the end
};

class Peer {
public:
    /// A host of `match` (its level and vehicle loaded as options.level_ref
    /// and vehicle_ref name them). Throws std::runtime_error when it cannot listen.
    static std::unique_ptr<Peer> host(const PeerOptions& options, const MatchDef& match);
    /// A client connecting to options.host:port. `load` turns the Welcome's
    /// level and vehicle names into definitions (the command's loaders).
    using Loader = MatchDef (*)(const std::string& level, const std::string& vehicle);
    static std::unique_ptr<Peer> join(const PeerOptions& options, Loader load);
    ~Peer();

    /// One turn: the network, the frames due, the sends. False once the
    /// match is over (Finished or Failed).
    bool update();
    /// update() until the end, sleeping between turns; the results.
    PeerResults run();
    /// Wall ms the caller may sleep before the next turn is needed.
    double idleMs() const;

    /// The local player's controls from now on (a window's); with
    /// LocalDriver::Ai the AI's are used instead.
    void setLocalInput(const DriverInput& in);
    /// Lobby: this player is ready (a client), or the host starts the race.
    void setReady(bool ready);
    void start();

    std::uint16_t port() const;
    PeerStatus status() const;
    /// The race as played so far (null before it starts here).
    const RaceGame* game() const;
    /// The World tick the local car is in and its id (0: none yet).
    VehicleId localCar() const;
    PeerResults results() const;

    struct Impl;

private:
    explicit Peer(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

/// "state hash H, desyncs N, rollbacks R, max depth D, stalled frames S":
/// the line each command prints at the end.
std::string resultLine(const PeerResults& r);
/// "dropped N (unknown source U, oversized O, malformed M, forged F, out of place P, refused inputs I)".
std::string droppedLine(const DropCounts& d);

}  // namespace traction::netplay
