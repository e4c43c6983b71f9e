#include "traction/netplay/wire.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <type_traits>

#include "traction/limits.hpp"

namespace traction::netplay {

namespace {

std::uint8_t unit(double v) {
    if (!(v == v)) return 0;  // NaN
    return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0));
}

/// Little-endian values into a packet.
class Writer {
public:
    void u8(std::uint8_t v) { out_.push_back(v); }
    void u16(std::uint16_t v) { put(v, 2); }
    void u32(std::uint32_t v) { put(v, 4); }
    void u64(std::uint64_t v) { put(v, 8); }
    void f64(double v) {
        std::uint64_t bits = 0;
        std::memcpy(&bits, &v, sizeof bits);
        u64(bits);
    }
    void input(const WireInput& in) {
        u8(in.throttle);
        u8(in.brake);
        u8(static_cast<std::uint8_t>(in.steer));
        u8(in.handbrake);
        u8(in.flags);
    }
    void text8(const std::string& s) {
        u8(static_cast<std::uint8_t>(s.size()));
        out_.insert(out_.end(), s.begin(), s.end());
    }
    std::vector<std::uint8_t>& data() { return out_; }

private:
    void put(std::uint64_t v, int n) {
        for (int i = 0; i < n; ++i) out_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
    }
    std::vector<std::uint8_t> out_;
};

/// A field that is not what the message says: its text is the refusal.
struct Bad {
    std::string why;
};

class Reader {
public:
    Reader(const std::uint8_t* data, std::size_t size, const char* what) : data_(data), size_(size), what_(what) {}
    std::uint8_t u8() { return static_cast<std::uint8_t>(get(1)); }
    std::uint16_t u16() { return static_cast<std::uint16_t>(get(2)); }
    std::uint32_t u32() { return static_cast<std::uint32_t>(get(4)); }
    std::uint64_t u64() { return get(8); }
    double f64(const char* field) {
        const std::uint64_t bits = u64();
        double v = 0.0;
        std::memcpy(&v, &bits, sizeof v);
        if (!std::isfinite(v)) fail(std::string(field) + " is not finite");
        return v;
    }
    WireInput input() {
        WireInput in;
        in.throttle = u8();
        in.brake = u8();
        in.steer = static_cast<std::int8_t>(u8());
        in.handbrake = u8();
        in.flags = u8();
        if (in.steer == -128) fail("an input's steer is -128 (at most ±127)");
        if ((in.flags & ~kInputFlagMask) != 0) fail("an input's flags have unknown bits");
        if ((in.flags & 6) == 6) fail("an input shifts up and down at once");
        return in;
    }
    /// Printable ASCII text after its length (a u8, or a u16 when `wide`).
    std::string text(bool wide, std::size_t most, const char* field) {
        const std::size_t n = wide ? u16() : u8();
        if (n > most) fail(std::string(field) + " is " + std::to_string(n) + " bytes, at most " + std::to_string(most));
        need(n);
        std::string s(reinterpret_cast<const char*>(data_ + at_), n);
        at_ += n;
        for (char c : s)
            if (c < 0x20 || c > 0x7e) fail(std::string(field) + " has a byte that is not printable ASCII");
        return s;
    }
    void bytes(std::vector<std::uint8_t>& out, std::size_t n) {
        need(n);
        out.assign(data_ + at_, data_ + at_ + n);
        at_ += n;
    }
    std::size_t left() const { return size_ - at_; }
    void end() {
        if (at_ != size_) fail(std::to_string(size_ - at_) + " bytes after the end");
    }
    [[noreturn]] void fail(const std::string& why) const { throw Bad{std::string(what_) + ": " + why}; }

private:
    void need(std::size_t n) const {
        if (size_ - at_ < n) fail("too short (" + std::to_string(size_) + " bytes)");
    }
    std::uint64_t get(int n) {
        need(static_cast<std::size_t>(n));
        std::uint64_t v = 0;
        for (int i = 0; i < n; ++i) v |= static_cast<std::uint64_t>(data_[at_++]) << (8 * i);
        return v;
    }
    const std::uint8_t* data_;
    std::size_t size_, at_ = 0;
    const char* what_;
};

std::uint8_t seatOf(Reader& r, int seats, bool spectator_ok, const char* field) {
    const std::uint8_t s = r.u8();
    if (spectator_ok && s == kNoSeat) return s;
    if (s >= seats) r.fail(std::string(field) + " " + std::to_string(s) + " is beyond the match's " + std::to_string(seats) + " seats");
    return s;
}

void put(Writer& w, const Hello& h) {
    w.u8(h.protocol);
    w.u64(h.determinism);
    w.u8(static_cast<std::uint8_t>((h.spectator ? 1 : 0) | (h.ai ? 2 : 0)));
    w.u32(h.join_at);
    w.text8(h.name);
}
void put(Writer& w, const Refuse& m) {
    w.u16(static_cast<std::uint16_t>(m.reason.size()));
    w.data().insert(w.data().end(), m.reason.begin(), m.reason.end());
}
void put(Writer& w, const Welcome& m) {
    w.u8(m.seat);
    w.u8(m.seats);
    w.u8(m.players);
    w.u16(m.laps);
    w.u32(m.ticks);
    w.text8(m.level);
    w.text8(m.vehicle);
    w.u64(m.level_hash);
    w.u64(m.vehicle_hash);
    w.u8(m.running ? 1 : 0);
}
void put(Writer& w, const Lobby& m) {
    w.u8(static_cast<std::uint8_t>(m.seats.size()));
    for (const LobbySeat& s : m.seats) {
        w.u8(static_cast<std::uint8_t>(s.kind));
        w.u8(static_cast<std::uint8_t>((s.connected ? 1 : 0) | (s.ready ? 2 : 0)));
        w.u16(s.ping_ms);
        w.text8(s.name);
    }
}
void put(Writer& w, const Ready& m) {
    w.u8(m.ready ? 1 : 0);
    w.u64(m.level_hash);
    w.u64(m.vehicle_hash);
}
void put(Writer& w, const Start& m) {
    w.u8(m.input_delay);
    w.u8(m.max_prediction);
    w.u8(m.starting);
}
void put(Writer& w, const SeatEvent& e) {
    w.u32(e.index);
    w.u32(e.frame);
    w.u8(static_cast<std::uint8_t>(e.type));
    w.u8(e.seat);
    w.f64(e.x);
    w.f64(e.y);
    w.f64(e.heading);
}
void put(Writer& w, const State& m) {
    w.u32(m.tick);
    w.u64(m.hash);
    w.u32(m.host_frame);
    w.u8(m.input_delay);
    w.u8(m.max_prediction);
    w.u8(static_cast<std::uint8_t>(m.events.size()));
    for (const SeatEvent& e : m.events) put(w, e);
    w.u32(static_cast<std::uint32_t>(m.bytes.size()));
    w.data().insert(w.data().end(), m.bytes.begin(), m.bytes.end());
}
void put(Writer& w, const Inputs& m) {
    w.u32(m.frame);
    w.u16(static_cast<std::uint16_t>(m.advantage));
    w.u32(m.clock_ms);
    w.u32(m.echo_ms);
    w.u16(m.echo_age_ms);
    w.u32(m.events_total);
    w.u32(m.hash_ack);
    w.u8(static_cast<std::uint8_t>(m.acks.size()));
    for (const Ack& a : m.acks) {
        w.u8(a.seat);
        w.u32(a.known);
    }
    w.u8(static_cast<std::uint8_t>(m.blocks.size()));
    for (const InputBlock& b : m.blocks) {
        w.u8(b.seat);
        w.u32(b.first);
        w.u8(static_cast<std::uint8_t>(b.inputs.size()));
        for (const WireInput& in : b.inputs) w.input(in);
    }
    w.u32(m.first_hash);
    w.u8(static_cast<std::uint8_t>(m.hashes.size()));
    for (std::uint64_t h : m.hashes) w.u64(h);
}
void put(Writer& w, const Fin& m) {
    w.u32(m.tick);
    w.u64(m.hash);
}
void put(Writer& w, const FinAck& m) { w.u64(m.hash); }
void put(Writer&, const Leave&) {}

SeatEvent getEvent(Reader& r, int seats) {
    SeatEvent e;
    e.index = r.u32();
    e.frame = r.u32();
    const std::uint8_t type = r.u8();
    if (type < 1 || type > 3) r.fail("an event's type " + std::to_string(type) + " is none of 1..3");
    e.type = static_cast<SeatEvent::Type>(type);
    e.seat = seatOf(r, seats, false, "an event's seat");
    e.x = r.f64("an event's x");
    e.y = r.f64("an event's y");
    e.heading = r.f64("an event's heading");
    if (std::abs(e.x) > limits::kWorldExtent || std::abs(e.y) > limits::kWorldExtent)
        r.fail("an event's pose is beyond the world's extent");
    if (std::abs(e.heading) > 1e4) r.fail("an event's heading is beyond ±1e4 rad");
    return e;
}

Payload decodePayload(Kind kind, Reader& r, int seats) {
    switch (kind) {
        case Kind::Hello: {
            Hello h;
            h.protocol = r.u8();
            h.determinism = r.u64();
            const std::uint8_t flags = r.u8();
            if (flags & ~3u) r.fail("unknown flags");
            h.spectator = (flags & 1) != 0;
            h.ai = (flags & 2) != 0;
            h.join_at = r.u32();
            h.name = r.text(false, kMaxNameBytes, "the name");
            return h;
        }
        case Kind::Refuse: return Refuse{r.text(true, kMaxReasonBytes, "the reason")};
        case Kind::Welcome: {
            Welcome m;
            m.seat = r.u8();
            m.seats = r.u8();
            m.players = r.u8();
            m.laps = r.u16();
            m.ticks = r.u32();
            m.level = r.text(false, kMaxRefBytes, "the level's name");
            m.vehicle = r.text(false, kMaxRefBytes, "the vehicle's name");
            m.level_hash = r.u64();
            m.vehicle_hash = r.u64();
            const std::uint8_t running = r.u8();
            if (running > 1) r.fail("running is " + std::to_string(running) + ", not 0 or 1");
            m.running = running == 1;
            if (m.seats < 1 || m.seats > kMaxSeats) r.fail("seats " + std::to_string(m.seats) + " is not 1..8");
            if (m.players < 1 || m.players > m.seats) r.fail("players " + std::to_string(m.players) + " is not 1..seats");
            if (m.seat != kNoSeat && m.seat >= m.players) r.fail("the seat is not a player's");
            return m;
        }
        case Kind::Lobby: {
            Lobby m;
            const std::size_t n = r.u8();
            if (n < 1 || n > static_cast<std::size_t>(seats)) r.fail(std::to_string(n) + " seats, at most " + std::to_string(seats));
            for (std::size_t i = 0; i < n; ++i) {
                LobbySeat s;
                const std::uint8_t kind_byte = r.u8();
                if (kind_byte > 2) r.fail("a seat's kind " + std::to_string(kind_byte) + " is none of 0..2");
                s.kind = static_cast<SeatKind>(kind_byte);
                const std::uint8_t flags = r.u8();
                if (flags & ~3u) r.fail("a seat's unknown flags");
                s.connected = (flags & 1) != 0;
                s.ready = (flags & 2) != 0;
                s.ping_ms = r.u16();
                s.name = r.text(false, kMaxNameBytes, "a seat's name");
                m.seats.push_back(std::move(s));
            }
            return m;
        }
        case Kind::Ready: {
            Ready m;
            const std::uint8_t v = r.u8();
            if (v > 1) r.fail("ready is " + std::to_string(v) + ", not 0 or 1");
            m.ready = v == 1;
            m.level_hash = r.u64();
            m.vehicle_hash = r.u64();
            return m;
        }
        case Kind::Start: {
            Start m;
            m.input_delay = r.u8();
            m.max_prediction = r.u8();
            m.starting = r.u8();
            if (seats < 8 && (m.starting >> seats) != 0) r.fail("a starting car beyond the seats");
            if (m.input_delay > 30 || m.max_prediction < 1 || m.max_prediction > 60)
                r.fail("input delay " + std::to_string(m.input_delay) + " or prediction " +
                       std::to_string(m.max_prediction) + " out of range");
            return m;
        }
        case Kind::State: {
            State m;
            m.tick = r.u32();
            m.hash = r.u64();
            m.host_frame = r.u32();
            m.input_delay = r.u8();
            m.max_prediction = r.u8();
            if (m.input_delay > 30 || m.max_prediction < 1 || m.max_prediction > 60) r.fail("input delay or prediction out of range");
            const std::size_t n = r.u8();
            if (n > kMaxEventsInState) r.fail(std::to_string(n) + " events, at most " + std::to_string(kMaxEventsInState));
            for (std::size_t i = 0; i < n; ++i) {
                m.events.push_back(getEvent(r, seats));
                if (m.events.back().index != i) r.fail("the events are not numbered in order");
            }
            const std::size_t bytes = r.u32();
            if (bytes > kMaxStateBytes) r.fail(std::to_string(bytes) + " state bytes, at most " + std::to_string(kMaxStateBytes));
            if (bytes != r.left()) r.fail("the state's length is not the rest of the message");
            r.bytes(m.bytes, bytes);
            return m;
        }
        case Kind::Event: return getEvent(r, seats);
        case Kind::Inputs: {
            Inputs m;
            m.frame = r.u32();
            m.advantage = static_cast<std::int16_t>(r.u16());
            m.clock_ms = r.u32();
            m.echo_ms = r.u32();
            m.echo_age_ms = r.u16();
            m.events_total = r.u32();
            m.hash_ack = r.u32();
            const std::size_t acks = r.u8();
            if (acks > static_cast<std::size_t>(seats)) r.fail(std::to_string(acks) + " acks for " + std::to_string(seats) + " seats");
            for (std::size_t i = 0; i < acks; ++i) {
                Ack a;
                a.seat = seatOf(r, seats, false, "an ack's seat");
                a.known = r.u32();
                m.acks.push_back(a);
            }
            const std::size_t blocks = r.u8();
            if (blocks > static_cast<std::size_t>(seats))
                r.fail(std::to_string(blocks) + " input blocks for " + std::to_string(seats) + " seats");
            for (std::size_t i = 0; i < blocks; ++i) {
                InputBlock b;
                b.seat = seatOf(r, seats, false, "a block's seat");
                for (const InputBlock& o : m.blocks)
                    if (o.seat == b.seat) r.fail("two blocks for seat " + std::to_string(b.seat));
                b.first = r.u32();
                const std::size_t n = r.u8();
                if (n > kMaxInputsPerBlock)
                    r.fail(std::to_string(n) + " inputs in a block, at most " + std::to_string(kMaxInputsPerBlock));
                if (b.first > 0xFFFFFFFFu - n) r.fail("a block's frames run past 2^32");
                for (std::size_t k = 0; k < n; ++k) b.inputs.push_back(r.input());
                m.blocks.push_back(std::move(b));
            }
            m.first_hash = r.u32();
            const std::size_t hashes = r.u8();
            if (hashes > kMaxHashesPerMessage)
                r.fail(std::to_string(hashes) + " hashes, at most " + std::to_string(kMaxHashesPerMessage));
            if (m.first_hash > 0xFFFFFFFFu - hashes) r.fail("the hashes' frames run past 2^32");
            for (std::size_t k = 0; k < hashes; ++k) m.hashes.push_back(r.u64());
            return m;
        }
        case Kind::Fin: {
            Fin m;
            m.tick = r.u32();
            m.hash = r.u64();
            return m;
        }
        case Kind::FinAck: return FinAck{r.u64()};
        case Kind::Leave: return Leave{};
    }
    r.fail("unknown kind");
}

}  // namespace

WireInput quantize(const DriverInput& in) {
    WireInput w;
    w.throttle = unit(in.throttle);
    w.brake = unit(in.brake);
    w.handbrake = unit(in.handbrake);
    const double steer = in.steer == in.steer ? std::clamp(in.steer, -1.0, 1.0) : 0.0;
    w.steer = static_cast<std::int8_t>(std::lround(steer * 127.0));
    w.flags = static_cast<std::uint8_t>((in.reverse ? 1 : 0) | (in.shift > 0 ? 2 : 0) | (in.shift < 0 ? 4 : 0));
    return w;
}

DriverInput expand(const WireInput& w) {
    DriverInput in;
    in.throttle = w.throttle / 255.0;
    in.brake = w.brake / 255.0;
    in.handbrake = w.handbrake / 255.0;
    in.steer = std::max(-127, static_cast<int>(w.steer)) / 127.0;
    in.reverse = (w.flags & 1) != 0;
    in.shift = (w.flags & 2) != 0 ? 1 : (w.flags & 4) != 0 ? -1 : 0;
    return in;
}

const char* kindName(Kind k) {
    switch (k) {
        case Kind::Hello: return "Hello";
        case Kind::Refuse: return "Refuse";
        case Kind::Welcome: return "Welcome";
        case Kind::Lobby: return "Lobby";
        case Kind::Ready: return "Ready";
        case Kind::Start: return "Start";
        case Kind::State: return "State";
        case Kind::Event: return "Event";
        case Kind::Inputs: return "Inputs";
        case Kind::Fin: return "Fin";
        case Kind::FinAck: return "FinAck";
        case Kind::Leave: return "Leave";
    }
    return "?";
}

Kind Message::kind() const { return static_cast<Kind>(payload.index() + 1); }

std::vector<std::uint8_t> encodeMessage(const Message& m) {
    Writer w;
    w.u32(kMagic);
    w.u8(kProtocolVersion);
    w.u8(static_cast<std::uint8_t>(m.kind()));
    w.u64(m.token);
    std::visit([&](const auto& p) { put(w, p); }, m.payload);
    return std::move(w.data());
}

bool decodeMessage(const std::uint8_t* data, std::size_t size, int seats, Message& out, std::string& why) {
    try {
        if (seats < 1 || seats > kMaxSeats) seats = kMaxSeats;
        Reader head(data, std::min(size, kHeaderSize), "a message");
        if (size < kHeaderSize) head.fail("shorter than the " + std::to_string(kHeaderSize) + "-byte header");
        if (head.u32() != kMagic) head.fail("not a netplay message (no TNP2 magic)");
        const std::uint8_t version = head.u8();
        if (version != kProtocolVersion)
            head.fail("protocol version " + std::to_string(version) + ", this build speaks " + std::to_string(kProtocolVersion));
        const std::uint8_t kind = head.u8();
        if (kind < 1 || kind > static_cast<std::uint8_t>(Kind::Leave)) head.fail("unknown kind " + std::to_string(kind));
        const std::uint64_t token = head.u64();
        const Kind k = static_cast<Kind>(kind);
        if (k != Kind::State && size > kMaxMessageBytes)
            head.fail(std::string(kindName(k)) + " of " + std::to_string(size) + " bytes, at most " + std::to_string(kMaxMessageBytes));
        Reader body(data + kHeaderSize, size - kHeaderSize, kindName(k));
        Message m;
        m.token = token;
        m.payload = decodePayload(k, body, seats);
        body.end();
        out = std::move(m);
        return true;
    } catch (const Bad& b) {
        why = b.why;
        return false;
    }
}

std::uint64_t fnv1a(const void* data, std::size_t size, std::uint64_t h) {
    const auto* p = static_cast<const std::uint8_t*>(data);
    for (std::size_t i = 0; i < size; ++i) {
        h ^= p[i];
        h *= 0x100000001b3ull;
    }
    return h;
}

}  // namespace traction::netplay
