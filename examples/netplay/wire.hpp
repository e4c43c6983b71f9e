#pragma once
// What goes over the wire, byte by byte (little-endian, whatever the host).
//
// Every datagram starts with a 14-byte header: magic "TNP1", kind, sender,
// the sender's frame when it sent it, and the frame the simulated link
// delivers it at (link.hpp; kLost: the link dropped it, only its frame
// number counts). A player's input is 5 bytes, quantised as a pad's axes
// are: the local game applies exactly the quantised input it sends, so both
// peers step with the same bits.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "traction/driver_input.hpp"

namespace netplay {

/// A driver's input for one frame as sent: throttle, brake, handbrake 0..255
/// (of 1), steer −127..127 (of ±1), and flags (bit 0 reverse, bit 1 shift
/// up, bit 2 shift down).
struct WireInput {
    std::uint8_t throttle = 0, brake = 0;
    std::int8_t steer = 0;
    std::uint8_t handbrake = 0, flags = 0;
    bool operator==(const WireInput& o) const {
        return throttle == o.throttle && brake == o.brake && steer == o.steer && handbrake == o.handbrake && flags == o.flags;
    }
    bool operator!=(const WireInput& o) const { return !(*this == o); }
};
WireInput quantize(const traction::DriverInput& in);
traction::DriverInput expand(const WireInput& in);

enum class Kind : std::uint8_t {
    Game = 1,  ///< peer → peer, through the simulated link: inputs, acks, hashes
    Fin,       ///< peer → peer, direct: "I have all of yours and you all of mine; my clock stops"
    Join,      ///< late joiner → host, direct: "send me the state"
    State,     ///< host → joiner, through a simulated link: the confirmed state as World bytes
    Feed,      ///< host → joiner, through a simulated link: confirmed inputs and hashes since
    FeedAck,   ///< joiner → host, direct: what it has
};

inline constexpr std::uint32_t kLost = 0xFFFFFFFFu;
inline constexpr std::size_t kHeaderSize = 14;  ///< bytes; the payload follows

struct Header {
    Kind kind = Kind::Game;
    std::uint8_t sender = 0;         ///< player index; 2 for the joiner
    std::uint32_t send_frame = 0;    ///< the sender's frame clock (link.hpp)
    std::uint32_t deliver_frame = 0; ///< when the receiver may read it; kLost: never
};

/// Peer to peer, every frame. Redundancy: it carries every input the other
/// side has not acknowledged yet (at most kMaxRedundant), so a lost packet
/// costs nothing once a later one arrives.
struct GamePayload {
    std::uint32_t input_ack = 0;  ///< frames 0..input_ack-1 of the receiver's inputs I have
    std::uint32_t hash_ack = 0;   ///< frames 0..hash_ack-1 of the receiver's hashes I have
    std::uint32_t first_input = 0;
    std::vector<WireInput> inputs;       ///< my inputs of frames first_input, first_input+1, …
    std::uint32_t first_hash = 0;
    std::vector<std::uint64_t> hashes;   ///< my confirmed state hashes from frame first_hash on
};
inline constexpr std::size_t kMaxRedundant = 64;

struct StatePayload {
    std::uint32_t tick = 0;            ///< the World's tick the bytes are of
    std::uint64_t hash = 0;            ///< World::stateHash at that tick, for the joiner to check
    std::vector<std::uint8_t> bytes;   ///< World::saveStateBytes
};

/// The confirmed inputs of both players and the host's state hash, a frame each.
struct FeedFrame {
    WireInput input[2];
    std::uint64_t hash = 0;  ///< World::stateHash after the frame
};
struct FeedPayload {
    std::uint32_t first = 0;
    std::vector<FeedFrame> frames;
};

struct FeedAckPayload {
    std::uint8_t have_state = 0;
    std::uint32_t next_frame = 0;  ///< the first frame it still needs
};

/// Writes little-endian values into a datagram.
class Writer {
public:
    void u8(std::uint8_t v) { out_.push_back(v); }
    void u32(std::uint32_t v);
    void u64(std::uint64_t v);
    void input(const WireInput& in);
    void bytes(const std::vector<std::uint8_t>& b);
    std::vector<std::uint8_t>& data() { return out_; }

private:
    std::vector<std::uint8_t> out_;
};

/// Reads them back; a short or malformed datagram throws BadPacket (the
/// receiver drops it: a game must never trust what arrives).
struct BadPacket : std::runtime_error {
    using std::runtime_error::runtime_error;
};
class Reader {
public:
    explicit Reader(const std::vector<std::uint8_t>& in) : in_(in) {}
    std::uint8_t u8();
    std::uint32_t u32();
    std::uint64_t u64();
    WireInput input();
    std::vector<std::uint8_t> bytes();
    bool done() const { return at_ == in_.size(); }

private:
    const std::vector<std::uint8_t>& in_;
    std::size_t at_ = 0;
    void need(std::size_t n) const;
};

void writeHeader(Writer& w, const Header& h);
Header readHeader(Reader& r);
void writeGame(Writer& w, const GamePayload& g);
GamePayload readGame(Reader& r);
void writeState(Writer& w, const StatePayload& s);
StatePayload readState(Reader& r);
void writeFeed(Writer& w, const FeedPayload& f);
FeedPayload readFeed(Reader& r);
void writeFeedAck(Writer& w, const FeedAckPayload& a);
FeedAckPayload readFeedAck(Reader& r);

}  // namespace netplay
