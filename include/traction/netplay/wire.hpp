#pragma once
// The netplay protocol's messages, byte by byte (little-endian whatever the
// machine; docs/netplay.md, "The protocol"). Each ENet packet holds one
// message: a 14-byte header (magic "TNP2", protocol version, kind, the
// session token the host gave this connection) and the kind's payload.
// decodeMessage checks every field before anything uses it: a size that is
// not the message's, a count beyond its limit, a seat beyond the match, a
// name that is not printable, bytes after the end — each is a refusal with
// the reason, and the receiver drops the packet and counts it. Nothing here
// knows ENet or the World: the fuzz target (fuzz/fuzz_netplay_wire.cpp)
// feeds it any bytes.
#include <cstddef>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "traction/driver_input.hpp"

namespace traction::netplay {

/// Bumped whenever a message changes: a peer of another version is refused
/// by name at the handshake.
inline constexpr std::uint8_t kProtocolVersion = 1;
inline constexpr std::uint32_t kMagic = 0x32504E54u;  ///< "TNP2" little-endian
inline constexpr std::size_t kHeaderSize = 14;        ///< bytes before the payload

/// Seats in a match (players and bots), and the seat of a spectator.
inline constexpr int kMaxSeats = 8;
inline constexpr std::uint8_t kNoSeat = 0xFF;
/// Inputs of one seat in one Inputs message (the unacknowledged ones, oldest first).
inline constexpr std::size_t kMaxInputsPerBlock = 32;
/// Confirmed hashes in one Inputs message.
inline constexpr std::size_t kMaxHashesPerMessage = 32;
/// A player's name, bytes (printable ASCII).
inline constexpr std::size_t kMaxNameBytes = 24;
/// A level's or vehicle's name in Welcome, bytes.
inline constexpr std::size_t kMaxRefBytes = 200;
/// A refusal's reason, bytes.
inline constexpr std::size_t kMaxReasonBytes = 240;
/// A late joiner's state, bytes (World::saveStateBytes of 8 cars is ~40 KB;
/// ENet fragments it).
inline constexpr std::size_t kMaxStateBytes = 4u << 20;
/// The largest message but State: what an honest peer's largest Inputs
/// message can be, with room to spare.
inline constexpr std::size_t kMaxMessageBytes = 8192;
/// Seat events a State message carries (joins and leaves not yet in its bytes).
inline constexpr std::size_t kMaxEventsInState = 64;

/// A driver's input for one frame as sent: throttle, brake, handbrake
/// 0..255 (of 1), steer −127..127 (of ±1), flags (bit 0 reverse, bit 1
/// shift up, bit 2 shift down; the other bits must be 0). Every peer steps
/// with the expanded quantised input, the sender too.
struct WireInput {
    std::uint8_t throttle = 0, brake = 0;
    std::int8_t steer = 0;
    std::uint8_t handbrake = 0, flags = 0;
    bool operator==(const WireInput& o) const {
        return throttle == o.throttle && brake == o.brake && steer == o.steer && handbrake == o.handbrake &&
               flags == o.flags;
    }
    bool operator!=(const WireInput& o) const { return !(*this == o); }
};
inline constexpr std::uint8_t kInputFlagMask = 0x07;
/// NaN counts as 0; values beyond their ranges are clamped (as World::setInput does).
WireInput quantize(const DriverInput& in);
DriverInput expand(const WireInput& in);

enum class Kind : std::uint8_t {
    Hello = 1,  ///< client → host: who I am, what I run
    Refuse,     ///< host → client: why not (then the host disconnects)
    Welcome,    ///< host → client: your token and seat, the match
    Lobby,      ///< host → client: the seats, who is connected, ping, ready
    Ready,      ///< client → host
    Start,      ///< host → client: the race starts; the input delay
    State,      ///< host → late joiner or spectator: the game at a tick as bytes
    Event,      ///< host → client: a seat changes at a frame (a car joins, a player leaves)
    Inputs,     ///< both ways, unreliable: inputs, acks, hashes, clocks
    Fin,        ///< host → client: the match is over at this tick with this hash
    FinAck,     ///< client → host: confirmed, with my hash
    Leave,      ///< client → host: I am going
};
const char* kindName(Kind k);

/// A seat's role, as the lobby shows it.
enum class SeatKind : std::uint8_t { Open = 0, Player = 1, Bot = 2 };

struct Hello {
    std::uint8_t protocol = kProtocolVersion;  ///< checked by name (the header's version too)
    std::uint64_t determinism = 0;   ///< the build's identity (determinismIdentity)
    bool spectator = false;
    bool ai = false;                 ///< drives with an AI driver's inputs
    std::uint32_t join_at = 0;       ///< take the car once the host reaches this tick (0: at once)
    std::string name;
};
struct Refuse {
    std::string reason;
};
/// The match: the client loads the level and the vehicle by these names
/// (bundled names, or files it has too) and checks their content hashes.
struct Welcome {
    std::uint8_t seat = kNoSeat;     ///< kNoSeat: a spectator
    std::uint8_t seats = 0;          ///< players + bots, 1..kMaxSeats
    std::uint8_t players = 0;
    std::uint16_t laps = 0;
    std::uint32_t ticks = 0;         ///< the match's length (0: until every car has its laps)
    std::string level, vehicle;      ///< as the host's command line named them
    std::uint64_t level_hash = 0, vehicle_hash = 0;  ///< contentHash of each
    bool running = false;            ///< the race is under way: a State follows
};
struct LobbySeat {
    SeatKind kind = SeatKind::Open;
    bool connected = false;
    bool ready = false;
    std::uint16_t ping_ms = 0;       ///< round trip to the host, ms of the clock
    std::string name;
};
struct Lobby {
    std::vector<LobbySeat> seats;
};
/// The client loaded the match: its content hashes (the host refuses a
/// mismatch by name), and whether its player is ready.
struct Ready {
    bool ready = true;
    std::uint64_t level_hash = 0, vehicle_hash = 0;
};
struct Start {
    std::uint8_t input_delay = 0;    ///< frames
    std::uint8_t max_prediction = 0; ///< frames
    std::uint8_t starting = 0;       ///< bit s: seat s has its car at tick 0
};
/// A seat changes before the step of `frame`: a car is added for it (as a
/// player's or a bot's, at `x`, `y`, `heading`), or its player left and an
/// AI driver takes its car. `index` numbers the host's events from 0.
struct SeatEvent {
    enum class Type : std::uint8_t { AddPlayer = 1, AddBot = 2, ToBot = 3 };
    std::uint32_t index = 0;
    std::uint32_t frame = 0;
    Type type = Type::AddPlayer;
    std::uint8_t seat = 0;
    double x = 0.0, y = 0.0, heading = 0.0;  ///< m, m, rad: the new car's pose (AddPlayer, AddBot)
};
struct State {
    std::uint32_t tick = 0;          ///< the game's tick the bytes are of
    std::uint64_t hash = 0;          ///< the game's hash at that tick
    std::uint32_t host_frame = 0;    ///< the host's frame when it sent them
    std::uint8_t input_delay = 0, max_prediction = 0;
    std::vector<SeatEvent> events;   ///< every event so far (those before `tick` are in the bytes), numbered from 0
    std::vector<std::uint8_t> bytes; ///< the game's state bytes
};
struct InputBlock {
    std::uint8_t seat = 0;
    std::uint32_t first = 0;         ///< the frame of inputs[0]
    std::vector<WireInput> inputs;
};
struct Ack {
    std::uint8_t seat = 0;
    std::uint32_t known = 0;         ///< frames before this of that seat's inputs are here
};
/// Every frame, both ways (unreliable, sequenced): what the other side has
/// not acknowledged yet, so a lost packet costs nothing once a later one comes.
struct Inputs {
    std::uint32_t frame = 0;         ///< the sender's next frame to play
    std::int16_t advantage = 0;      ///< the sender's frame advantage over the receiver, ¼ frames
    std::uint32_t clock_ms = 0;      ///< the sender's clock when sent
    std::uint32_t echo_ms = 0;       ///< the receiver's clock_ms last heard (round trip)
    std::uint16_t echo_age_ms = 0;   ///< how long ago that was heard
    std::uint32_t events_total = 0;  ///< host: events issued so far (a client waits for them)
    std::uint32_t hash_ack = 0;      ///< frames before this of the receiver's hashes are here
    std::vector<Ack> acks;
    std::vector<InputBlock> blocks;
    std::uint32_t first_hash = 0;
    std::vector<std::uint64_t> hashes;  ///< confirmed frames' hashes from first_hash on
};
struct Fin {
    std::uint32_t tick = 0;
    std::uint64_t hash = 0;
};
struct FinAck {
    std::uint64_t hash = 0;
};
struct Leave {};

using Payload = std::variant<Hello, Refuse, Welcome, Lobby, Ready, Start, State, SeatEvent, Inputs, Fin, FinAck, Leave>;

struct Message {
    std::uint64_t token = 0;  ///< 0 in Hello and Refuse; else the connection's
    Payload payload;
    Kind kind() const;
};

std::vector<std::uint8_t> encodeMessage(const Message& m);
/// Decodes one message; false with `why` set ("Inputs: 40 inputs in a block,
/// at most 32") for anything malformed. `seats` bounds the seat numbers
/// (kMaxSeats before the match is known).
bool decodeMessage(const std::uint8_t* data, std::size_t size, int seats, Message& out, std::string& why);

/// FNV-1a, 64 bit: the content hashes and the determinism identity.
std::uint64_t fnv1a(const void* data, std::size_t size, std::uint64_t seed = 0xcbf29ce484222325ull);

}  // namespace traction::netplay
