#include "wire.hpp"

#include <algorithm>
#include <cmath>

namespace netplay {

namespace {
constexpr std::uint32_t kMagic = 0x31504E54u;  // "TNP1" little-endian

std::uint8_t unit(double v) { return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); }
}  // namespace

WireInput quantize(const traction::DriverInput& in) {
    WireInput w;
    w.throttle = unit(in.throttle);
    w.brake = unit(in.brake);
    w.handbrake = unit(in.handbrake);
    w.steer = static_cast<std::int8_t>(std::lround(std::clamp(in.steer, -1.0, 1.0) * 127.0));
    w.flags = static_cast<std::uint8_t>((in.reverse ? 1 : 0) | (in.shift > 0 ? 2 : 0) | (in.shift < 0 ? 4 : 0));
    return w;
}

traction::DriverInput expand(const WireInput& w) {
    traction::DriverInput in;
    in.throttle = w.throttle / 255.0;
    in.brake = w.brake / 255.0;
    in.handbrake = w.handbrake / 255.0;
    in.steer = w.steer / 127.0;
    in.reverse = (w.flags & 1) != 0;
    in.shift = (w.flags & 2) != 0 ? 1 : (w.flags & 4) != 0 ? -1 : 0;
    return in;
}

void Writer::u32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}
void Writer::u64(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) out_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}
void Writer::input(const WireInput& in) {
    u8(in.throttle);
    u8(in.brake);
    u8(static_cast<std::uint8_t>(in.steer));
    u8(in.handbrake);
    u8(in.flags);
}
void Writer::bytes(const std::vector<std::uint8_t>& b) {
    u32(static_cast<std::uint32_t>(b.size()));
    out_.insert(out_.end(), b.begin(), b.end());
}

void Reader::need(std::size_t n) const {
    if (in_.size() - at_ < n) throw BadPacket("datagram too short");
}
std::uint8_t Reader::u8() {
    need(1);
    return in_[at_++];
}
std::uint32_t Reader::u32() {
    need(4);
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(in_[at_++]) << (8 * i);
    return v;
}
std::uint64_t Reader::u64() {
    need(8);
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v |= static_cast<std::uint64_t>(in_[at_++]) << (8 * i);
    return v;
}
WireInput Reader::input() {
    WireInput in;
    in.throttle = u8();
    in.brake = u8();
    in.steer = static_cast<std::int8_t>(u8());
    in.handbrake = u8();
    in.flags = u8();
    if (in.steer == -128 || in.flags > 7) throw BadPacket("input out of range");
    return in;
}
std::vector<std::uint8_t> Reader::bytes() {
    const std::uint32_t n = u32();
    need(n);
    std::vector<std::uint8_t> b(in_.begin() + static_cast<std::ptrdiff_t>(at_), in_.begin() + static_cast<std::ptrdiff_t>(at_ + n));
    at_ += n;
    return b;
}

void writeHeader(Writer& w, const Header& h) {
    w.u32(kMagic);
    w.u8(static_cast<std::uint8_t>(h.kind));
    w.u8(h.sender);
    w.u32(h.send_frame);
    w.u32(h.deliver_frame);
}
Header readHeader(Reader& r) {
    if (r.u32() != kMagic) throw BadPacket("not a netplay datagram");
    Header h;
    const std::uint8_t kind = r.u8();
    if (kind < 1 || kind > static_cast<std::uint8_t>(Kind::FeedAck)) throw BadPacket("unknown kind");
    h.kind = static_cast<Kind>(kind);
    h.sender = r.u8();
    h.send_frame = r.u32();
    h.deliver_frame = r.u32();
    return h;
}

void writeGame(Writer& w, const GamePayload& g) {
    w.u32(g.input_ack);
    w.u32(g.hash_ack);
    w.u32(g.first_input);
    w.u8(static_cast<std::uint8_t>(g.inputs.size()));
    for (const WireInput& in : g.inputs) w.input(in);
    w.u32(g.first_hash);
    w.u8(static_cast<std::uint8_t>(g.hashes.size()));
    for (std::uint64_t h : g.hashes) w.u64(h);
}
GamePayload readGame(Reader& r) {
    GamePayload g;
    g.input_ack = r.u32();
    g.hash_ack = r.u32();
    g.first_input = r.u32();
    g.inputs.resize(r.u8());
    for (WireInput& in : g.inputs) in = r.input();
    g.first_hash = r.u32();
    g.hashes.resize(r.u8());
    for (std::uint64_t& h : g.hashes) h = r.u64();
    return g;
}

void writeState(Writer& w, const StatePayload& s) {
    w.u32(s.tick);
    w.u64(s.hash);
    w.bytes(s.bytes);
}
StatePayload readState(Reader& r) {
    StatePayload s;
    s.tick = r.u32();
    s.hash = r.u64();
    s.bytes = r.bytes();
    return s;
}

void writeFeed(Writer& w, const FeedPayload& f) {
    w.u32(f.first);
    w.u8(static_cast<std::uint8_t>(f.frames.size()));
    for (const FeedFrame& fr : f.frames) {
        w.input(fr.input[0]);
        w.input(fr.input[1]);
        w.u64(fr.hash);
    }
}
FeedPayload readFeed(Reader& r) {
    FeedPayload f;
    f.first = r.u32();
    f.frames.resize(r.u8());
    for (FeedFrame& fr : f.frames) {
        fr.input[0] = r.input();
        fr.input[1] = r.input();
        fr.hash = r.u64();
    }
    return f;
}

void writeFeedAck(Writer& w, const FeedAckPayload& a) {
    w.u8(a.have_state);
    w.u32(a.next_frame);
}
FeedAckPayload readFeedAck(Reader& r) {
    FeedAckPayload a;
    a.have_state = r.u8();
    a.next_frame = r.u32();
    return a;
}

}  // namespace netplay
