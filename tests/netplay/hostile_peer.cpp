// A hostile peer for the netplay tests (tests/netplay/run_match.py
// --hostile KIND:COUNT): it attacks a host on 127.0.0.1 while an honest match
// runs, as issue 37's np_attack.py attacked the example's peers, and says
// what it sent ("hostile: sent N ...") and what it got. The test then checks
// that the match ended on every honest peer at one hash with no desync, in
// time, and that the host counted every datagram as dropped.
//
//   netplay_hostile HOST PORT KIND COUNT
//
// Raw UDP from its own socket (no ENet connection; each must be counted as
// "unknown source" or "oversized"): garbage, oversized, bad_header
// (ENet-like headers with random peer ids), spoof (the peer ids of real
// peers, from the wrong address), forged (netplay messages, np_attack's
// shapes: inputs, Fin, Join, hashes), flood (COUNT random datagrams as fast
// as it can). Over a real ENet connection: before_hello (Inputs, Ready,
// Fin, Leave before any Hello: "out of place"), wrong_build (a Hello with
// another determinism identity: refused by name, no state), player (takes
// a free seat properly, plays neutral inputs, and sends COUNT forged
// messages: another seat's inputs, a wrong token, host-only kinds,
// malformed and oversized ones; none may be applied).
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "netplay/transport.hpp"
#include "traction/netplay/game.hpp"
#include "traction/netplay/wire.hpp"

using namespace traction::netplay;

namespace {

std::mt19937_64 rng(7);

std::vector<std::uint8_t> randomBytes(std::size_t n) {
    std::vector<std::uint8_t> b(n);
    for (auto& x : b) x = static_cast<std::uint8_t>(rng());
    return b;
}

/// Random bytes that are not an ENet connection request (peer id 0xFFF and
/// the CONNECT command): those ENet itself handles, the rest the filter drops.
std::vector<std::uint8_t> garbage(std::size_t n) {
    std::vector<std::uint8_t> b = randomBytes(n);
    if (b.size() >= 2 && ((b[0] << 8 | b[1]) & 0x0FFF) == 0x0FFF) b[1] ^= 1;
    return b;
}

struct Raw {
    int fd = -1;
    sockaddr_in to{};
    std::uint64_t sent = 0;
    Raw(const char* host, int port) {
        fd = ::socket(AF_INET, SOCK_DGRAM, 0);
        int big = 1 << 20;
        ::setsockopt(fd, SOL_SOCKET, SO_SNDBUF, &big, sizeof big);
        to.sin_family = AF_INET;
        to.sin_port = htons(static_cast<std::uint16_t>(port));
        inet_pton(AF_INET, host, &to.sin_addr);
    }
    ~Raw() { ::close(fd); }
    void send(const std::vector<std::uint8_t>& b) {
        if (::sendto(fd, b.data(), b.size(), 0, reinterpret_cast<const sockaddr*>(&to), sizeof to) >= 0) ++sent;
    }
};

std::vector<std::uint8_t> encoded(std::uint64_t token, Payload p) {
    Message m;
    m.token = token;
    m.payload = std::move(p);
    return encodeMessage(m);
}

void pace(std::uint64_t i) {
    // About 2,000 a second: the kernel keeps every one on loopback, so the
    // host's count can be compared with ours.
    if (i % 20 == 19) std::this_thread::sleep_for(std::chrono::milliseconds(10));
}

int rawAttack(const char* host, int port, const std::string& kind, std::uint64_t count) {
    Raw raw(host, port);
    for (std::uint64_t i = 0; i < count; ++i) {
        if (kind == "garbage") {
            raw.send(garbage(1 + rng() % 200));  // an empty datagram no hook of ENet's sees (transport.cpp)
        } else if (kind == "oversized") {
            raw.send(randomBytes(60000));
            std::this_thread::sleep_for(std::chrono::milliseconds(4));
        } else if (kind == "bad_header") {
            std::vector<std::uint8_t> b = garbage(4 + rng() % 40);
            const std::uint16_t id = static_cast<std::uint16_t>(8 + rng() % 0xFF0);  // beyond the host's peers
            b[0] = static_cast<std::uint8_t>(id >> 8);
            b[1] = static_cast<std::uint8_t>(id);
            raw.send(b);
        } else if (kind == "spoof") {
            // The header of a real peer (its ids are the first few), from our address.
            std::vector<std::uint8_t> b = garbage(12 + rng() % 40);
            const std::uint16_t id = static_cast<std::uint16_t>(rng() % 4);
            b[0] = static_cast<std::uint8_t>((id >> 8) | 0x80);  // with the sent-time flag
            b[1] = static_cast<std::uint8_t>(id);
            raw.send(b);
        } else if (kind == "forged") {
            // Netplay messages straight onto the port: np_attack's forged inputs, Fin, Join, hashes.
            Inputs in;
            in.frame = static_cast<std::uint32_t>(i);
            in.blocks.push_back(InputBlock{1, static_cast<std::uint32_t>(300 + i % 40), {WireInput{255, 0, -127, 0, 0}}});
            in.first_hash = static_cast<std::uint32_t>(i);
            in.hashes = {0x1234567890abcdefull};
            const int which = static_cast<int>(i % 4);
            if (which == 0) raw.send(encoded(rng(), in));
            else if (which == 1) raw.send(encoded(rng(), Fin{static_cast<std::uint32_t>(i), 0}));
            else if (which == 2) raw.send(encoded(0, Hello{kProtocolVersion, determinismIdentity(), false, false, 0, "hijack"}));
            else raw.send(encoded(rng(), Leave{}));
        } else if (kind == "flood") {
            raw.send(garbage(rng() % 200));  // empty ones too: they must not stop the host reading
            if (i % 16 == 15) std::this_thread::sleep_for(std::chrono::microseconds(500));  // at most ~30,000 a second
            continue;
        } else {
            std::fprintf(stderr, "netplay_hostile: unknown kind %s\n", kind.c_str());
            return 2;
        }
        pace(i);
    }
    // A flood's datagrams are partly dropped by the kernel before the host
    // can count them: said apart, not compared.
    std::printf(kind == "flood" ? "hostile: flooded %llu datagrams of %s\n" : "hostile: sent %llu datagrams of %s\n",
                static_cast<unsigned long long>(raw.sent), kind.c_str());
    return 0;
}

/// Services the connection for `ms`, collecting what comes; false once the host has gone.
bool service(Transport& t, double ms, std::vector<Message>* got = nullptr, std::uint64_t* bytes = nullptr) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::microseconds(static_cast<long>(ms * 1000));
    Transport::Event e;
    bool up = true;
    while (std::chrono::steady_clock::now() < until) {
        while (t.poll(e)) {
            if (e.type == Transport::Event::Type::Disconnect) up = false;
            if (e.type != Transport::Event::Type::Receive) continue;
            if (bytes) *bytes += e.data.size();
            Message m;
            std::string why;
            if (got && decodeMessage(e.data.data(), e.data.size(), kMaxSeats, m, why)) got->push_back(std::move(m));
        }
        t.flush();
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return up;
}

bool connected(Transport& t) {
    Transport::Event e;
    for (int i = 0; i < 3000; ++i) {
        while (t.poll(e))
            if (e.type == Transport::Event::Type::Connect) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return false;
}

int enetAttack(const char* host, int port, const std::string& kind, std::uint64_t count) {
    std::unique_ptr<Transport> t = Transport::connect(host, static_cast<std::uint16_t>(port));
    if (!connected(*t)) {
        std::printf("hostile: no connection\n");
        return 1;
    }
    const Transport::Channel rel = Transport::Channel::Reliable, unrel = Transport::Channel::Unreliable;
    std::uint64_t sent = 0, state_bytes = 0;
    std::vector<Message> got;
    auto say = [&](Transport::Channel ch, const std::vector<std::uint8_t>& b) {
        if (t->send(1, ch, b)) ++sent;
    };
    if (kind == "before_hello") {
        for (std::uint64_t i = 0; i < count; ++i) {
            const int which = static_cast<int>(i % 4);
            Inputs in;
            in.blocks.push_back(InputBlock{0, static_cast<std::uint32_t>(i), {WireInput{255, 0, 127, 0, 0}}});
            if (which == 0) say(unrel, encoded(0, in));
            else if (which == 1) say(rel, encoded(0, Ready{true, 1, 1}));
            else if (which == 2) say(rel, encoded(0, Fin{1, 1}));
            else say(rel, encoded(0, Leave{}));
            if (i % 16 == 15) service(*t, 2, &got);
        }
        service(*t, 300, &got);
        std::printf("hostile: sent %llu messages before any Hello\n", static_cast<unsigned long long>(sent));
        return 0;
    }
    if (kind == "wrong_build" || kind == "spectator") {
        if (kind == "wrong_build") say(rel, encoded(0, Hello{kProtocolVersion, determinismIdentity() ^ 1, false, false, 0, "other build"}));
        else say(rel, encoded(0, Hello{kProtocolVersion, determinismIdentity(), true, false, 0, "watcher"}));
        service(*t, 1500, &got, &state_bytes);
        for (const Message& m : got)
            if (m.kind() == Kind::Refuse) std::printf("hostile: refused: %s\n", std::get<Refuse>(m.payload).reason.c_str());
        std::printf("hostile: got %zu messages, %llu bytes\n", got.size(), static_cast<unsigned long long>(state_bytes));
        return 0;
    }
    if (kind != "player") {
        std::fprintf(stderr, "netplay_hostile: unknown kind %s\n", kind.c_str());
        return 2;
    }
    // A proper player: Hello, Welcome, Ready with the right hashes.
    say(rel, encoded(0, Hello{kProtocolVersion, determinismIdentity(), false, false, 0, "mallory"}));
    std::uint64_t token = 0;
    int seat = -1;
    for (int i = 0; i < 300 && token == 0; ++i) {
        service(*t, 10, &got);
        for (const Message& m : got)
            if (m.kind() == Kind::Welcome) {
                token = m.token;
                const Welcome& w = std::get<Welcome>(m.payload);
                seat = w.seat;
                say(rel, encoded(token, Ready{true, w.level_hash, w.vehicle_hash}));
            } else if (m.kind() == Kind::Refuse) {
                std::printf("hostile: refused: %s\n", std::get<Refuse>(m.payload).reason.c_str());
                return 1;
            }
        got.clear();
    }
    if (token == 0 || seat < 0) {
        std::printf("hostile: no seat\n");
        return 1;
    }
    // Play: neutral inputs for its own seat from what the host acknowledges,
    // and between them the forgeries.
    std::uint32_t acked = 0, host_frame = 0, host_clock = 0;
    bool started = false;
    std::uint64_t forged = 0;
    bool done = false;
    for (int turn = 0; turn < 20000 && !done; ++turn) {
        if (!service(*t, 2, &got)) break;  // the host ended the match (it sends no hashes, so no Fin comes)
        for (const Message& m : got) {
            if (m.kind() == Kind::Start) started = true;
            if (m.kind() == Kind::Fin) {
                say(rel, encoded(token, FinAck{std::get<Fin>(m.payload).hash}));
                done = true;
            }
            if (m.kind() != Kind::Inputs) continue;
            const Inputs& in = std::get<Inputs>(m.payload);
            host_frame = in.frame;
            host_clock = in.clock_ms;
            for (const Ack& a : in.acks)
                if (a.seat == seat && a.known != 0xFFFFFFFFu) acked = std::max(acked, a.known);
        }
        got.clear();
        Inputs mine;
        mine.frame = host_frame;
        mine.clock_ms = 1;
        mine.echo_ms = host_clock;  // answers the host's pings, as a player does
        if (started) {
            InputBlock b{static_cast<std::uint8_t>(seat), acked, {}};
            for (std::uint32_t f = acked; f < host_frame + 8 && b.inputs.size() < kMaxInputsPerBlock; ++f) b.inputs.push_back(WireInput{});
            mine.blocks.push_back(b);
        }
        say(unrel, encoded(token, mine));
        if (!started || forged >= count) continue;
        const int which = static_cast<int>(forged % 7);
        ++forged;
        if (which == 0) {
            // Another seat's inputs (full steer into the wall), ahead of the real ones.
            Inputs f = mine;
            f.blocks = {InputBlock{static_cast<std::uint8_t>(seat == 1 ? 0 : 1), host_frame, std::vector<WireInput>(8, WireInput{255, 0, -127, 0, 0})}};
            say(unrel, encoded(token, f));
        } else if (which == 1) {
            say(unrel, encoded(token ^ 0x5a5a, mine));  // another token
        } else if (which == 2) {
            say(rel, encoded(token, Fin{host_frame + 1, 0}));  // only a host sends it
        } else if (which == 3) {
            say(rel, encoded(token, State{host_frame, 0, host_frame, 0, 1, {}, {1, 2, 3}}));
        } else if (which == 4) {
            std::vector<std::uint8_t> b = encoded(token, mine);
            b.resize(b.size() + 7, 0xEE);  // bytes after the end
            say(unrel, b);
        } else if (which == 5) {
            std::vector<std::uint8_t> b = encoded(token, Leave{});
            b.resize(200000, 0);  // a 200 KB message, in ENet's fragments
            say(rel, b);
        } else {
            // Its own seat's inputs, far beyond any frame: outside the window.
            Inputs f = mine;
            f.blocks = {InputBlock{static_cast<std::uint8_t>(seat), 0x7FFFFFF0u, std::vector<WireInput>(4, WireInput{255, 0, 127, 0, 0})}};
            say(unrel, encoded(token, f));
        }
    }
    service(*t, 300, &got);
    std::printf("hostile: played seat %d and sent %llu forged messages\n", seat + 1, static_cast<unsigned long long>(forged));
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 5) {
        std::fprintf(stderr, "usage: netplay_hostile HOST PORT KIND COUNT\n");
        return 2;
    }
    const std::string kind = argv[3];
    const std::uint64_t count = std::strtoull(argv[4], nullptr, 10);
    const int port = std::atoi(argv[2]);
    try {
        if (kind == "before_hello" || kind == "wrong_build" || kind == "spectator" || kind == "player") return enetAttack(argv[1], port, kind, count);
        return rawAttack(argv[1], port, kind, count);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "netplay_hostile: %s\n", e.what());
        return 1;
    }
}
