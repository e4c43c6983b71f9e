// The late joiner: a third process, started by the parent some seconds into
// the match. It asks the host to join, receives the host's confirmed state
// as World bytes and restores them into a fresh World built from the same
// level (World::restoreStateBytes: the cars, their definitions, the race
// and the props come from the bytes), then the confirmed inputs of both
// players since, and steps on with them (a spectator needs no prediction:
// it plays only what is confirmed). Each frame's hash is checked against
// the host's. The host→joiner direction goes through a simulated link
// (delay, jitter, loss); the host resends what is not acknowledged.
#include <cstdio>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "match.hpp"
#include "results.hpp"
#include "roles.hpp"
#include "traction/replay.hpp"
#include "udp.hpp"
#include "wire.hpp"

namespace netplay {

int runJoiner(const Options& o) {
    const Match match = loadMatch();
    std::unique_ptr<traction::World> world;  // made when the state arrives
    std::vector<traction::VehicleId> cars;
    UdpSocket socket(o.fd);
    std::map<std::uint32_t, FeedFrame> feed;  // frames not yet played
    std::uint32_t first_tick = 0;
    std::vector<std::uint64_t> hashes;
    std::uint64_t mismatches = 0;

    std::vector<std::uint8_t> datagram;
    sockaddr_in from{};
    int silent_ms = 0;
    while (!world || world->tick() < o.ticks) {
        if (!world) {
            Writer w;
            writeHeader(w, {Kind::Join, 2, 0, 0});
            socket.sendTo(o.remote_port, w.data());
        }
        if (!socket.receive(datagram, from, 10)) {
            if ((silent_ms += 10) > 10000) throw std::runtime_error("joiner: the host is silent");
            continue;
        }
        silent_ms = 0;
        try {
            Reader r(datagram);
            const Header h = readHeader(r);
            if (h.kind == Kind::State && !world) {
                const StatePayload s = readState(r);
                auto fresh = emptyWorld(match);
                fresh->restoreStateBytes(s.bytes.data(), s.bytes.size());
                if (fresh->tick() != s.tick || fresh->stateHash() != s.hash)
                    throw std::runtime_error("joiner: the restored state is not the host's");
                world = std::move(fresh);
                cars = world->vehicles();
                first_tick = s.tick;
                std::printf("[joiner] restored the host's state of tick %u from %zu bytes (%zu cars), hash %s\n", s.tick,
                            s.bytes.size(), cars.size(), traction::hashToHex(world->stateHash()).c_str());
            } else if (h.kind == Kind::Feed && world) {
                const FeedPayload f = readFeed(r);
                for (std::size_t i = 0; i < f.frames.size(); ++i) feed.emplace(f.first + static_cast<std::uint32_t>(i), f.frames[i]);
            }
        } catch (const BadPacket&) {
            continue;
        }
        if (!world) continue;
        // Play every frame we have the inputs of, in order.
        for (auto it = feed.begin(); it != feed.end() && world->tick() < o.ticks;) {
            const auto t = static_cast<std::uint32_t>(world->tick());
            if (it->first < t) {
                it = feed.erase(it);
                continue;
            }
            if (it->first > t) break;
            for (std::size_t p = 0; p < cars.size(); ++p) world->setInput(cars[p], expand(it->second.input[p]));
            world->step();
            hashes.push_back(world->stateHash());
            if (hashes.back() != it->second.hash) {
                if (mismatches++ == 0)
                    std::printf("[joiner] DESYNC at frame %u: mine %s, the host's %s\n", t, traction::hashToHex(hashes.back()).c_str(),
                                traction::hashToHex(it->second.hash).c_str());
            }
            it = feed.erase(it);
        }
        Writer w;
        writeHeader(w, {Kind::FeedAck, 2, 0, 0});
        writeFeedAck(w, {1, static_cast<std::uint32_t>(world->tick())});
        socket.sendTo(o.remote_port, w.data());
    }
    // The host goes on feeding until it hears that all came: answer every
    // datagram with the last ack until it has been quiet for 200 ms.
    Writer done;
    writeHeader(done, {Kind::FeedAck, 2, 0, 0});
    writeFeedAck(done, {1, o.ticks});
    socket.sendTo(o.remote_port, done.data());
    while (socket.receive(datagram, from, 200)) socket.sendTo(o.remote_port, done.data());
    writeHashes(hashesPath(o.out, "joiner"), first_tick, hashes);
    writeFigures(figuresPath(o.out, "joiner"), {{"first_tick", std::to_string(first_tick)},
                                                {"frames", std::to_string(hashes.size())},
                                                {"mismatches", std::to_string(mismatches)},
                                                {"final_hash", traction::hashToHex(world->stateHash())}});
    std::printf("[joiner] played frames %u..%u: %llu hashes differ from the host's; final hash %s\n", first_tick, o.ticks - 1,
                static_cast<unsigned long long>(mismatches), traction::hashToHex(world->stateHash()).c_str());
    return mismatches > 0 ? kExitDesync : kExitOk;
}

}  // namespace netplay
