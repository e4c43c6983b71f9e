// `traction netplay host --port P --players N [--bots B] [--level L]
// [--vehicle V] [--laps K] [--ticks T] ...` and `traction netplay join
// HOST:PORT [--ai] [--join-at TICK] ...`: a match over UDP, headless
// (docs/netplay.md). Each prints its figures at the end and the line
// "state hash H, desyncs N, rollbacks R, max depth D, stalled frames S".
// Exit 0: the match ran to its end with no desync; 1: a desync, or the
// match failed (the other side left or went silent); 2: bad usage, a match
// that does not load, or a refusal (another protocol, build or content).
#include <cstdio>
#include <fstream>

#include "cli_args.hpp"
#include "commands.hpp"
#include "netplay_options.hpp"
#include "traction/load_error.hpp"
#include "traction/netplay/peer.hpp"

namespace traction::cli {

const char* const kNetplayUsage =
    "usage: traction netplay host --port P --players N [options]\n"
    "       traction netplay join HOST:PORT [options]\n"
    "  a race over UDP (ENet) with prediction and rollback, headless: the host has seat 1,\n"
    "  each joiner the next free one; bots drive the seats after the players'\n"
    "host:\n"
    "  --port P            UDP port, 0..65535 (0: any free one; --port-file says which)\n"
    "  --port-file FILE    write the port there once listening\n"
    "  --bind ADDR         the address to listen on (default 0.0.0.0)\n"
    "  --players N         player seats with the host's, 1..8 (the race starts when all are\n"
    "                      taken and ready)\n"
    "  --bots B            AI drivers after them, players + bots at most 8 (default 0)\n"
    "  --level L           a bundled level or a level file (default city; every joiner\n"
    "                      must have the same, checked by content hash)\n"
    "  --vehicle V         every car's vehicle (default buggy)\n"
    "  --laps K            laps, 1..100 (default 3)\n"
    "  --ticks T           end after T frames (default: when every car has its laps)\n"
    "  --spectators N      spectators it takes, 0..16 (default 0: it refuses them)\n"
    "join:\n"
    "  --join-at TICK      take the car once the host has reached this tick (a late join:\n"
    "                      the host sends the state and places the car)\n"
    "  --spectate          follow the race without a car (with --join-at: from that tick)\n"
    "  --leave-at FRAME    leave the match at this frame (its car goes on as a bot)\n"
    "  --vanish-at FRAME   stop dead at this frame, telling no one (tests: exit 3)\n"
    "  --level L, --vehicle V  load these files for the host's level and vehicle\n"
    "both:\n"
    "  --ai                the local car driven by an AI driver (default: it stands)\n"
    TRACTION_NETPLAY_COMMON_USAGE;

namespace {

int finish(const char* role, netplay::Peer& peer) {
    const netplay::PeerResults r = peer.run();
    std::printf("netplay %s: %u frames, %llu played (%llu with a remote input predicted), %llu ticks re-simulated, input delay %u, "
                "round trip %.0f ms, time sync waited %.0f frames, %llu of %llu clock frames stalled\n",
                role, r.ticks, static_cast<unsigned long long>(r.frames_played), static_cast<unsigned long long>(r.predicted_frames),
                static_cast<unsigned long long>(r.resimulated), r.input_delay, r.rtt_ms, r.waited_frames,
                static_cast<unsigned long long>(r.stalled_frames), static_cast<unsigned long long>(r.clock_frames));
    if (r.link.relayed + r.link.lost > 0)
        std::printf("netplay %s: link simulator: %llu datagrams relayed, %llu lost, %llu duplicated\n", role,
                    static_cast<unsigned long long>(r.link.relayed), static_cast<unsigned long long>(r.link.lost),
                    static_cast<unsigned long long>(r.link.duplicated));
    std::string seats;
    for (std::size_t s = 0; s < r.seats.size(); ++s) {
        const char* kind = r.seats[s] == netplay::SeatKind::Player ? "player" : r.seats[s] == netplay::SeatKind::Bot ? "bot" : "open";
        seats += (s ? ", " : "") + std::to_string(s + 1) + " " + kind;
        if (s < r.checkpoints.size() && r.checkpoints[s] >= 0) seats += " (" + std::to_string(r.checkpoints[s]) + " checkpoints)";
    }
    if (!seats.empty()) std::printf("netplay %s: seats %s\n", role, seats.c_str());
    std::printf("netplay %s: %s\n", role, netplay::droppedLine(r.dropped).c_str());
    for (const std::string& d : r.dumps) std::printf("netplay %s: desync dump %s\n", role, d.c_str());
    std::printf("%s\n", netplay::resultLine(r).c_str());
    std::fflush(stdout);
    if (!r.ok) {
        std::fprintf(stderr, "traction netplay %s: %s\n", role, r.error.c_str());
        return r.error.find("refused") != std::string::npos || r.error.find("does not load") != std::string::npos ||
                       r.error.find("is not mine") != std::string::npos
                   ? 2
                   : 1;
    }
    return r.desyncs > 0 ? 1 : 0;
}

int hostCommand(ArgCursor& arg) {
    netplay::PeerOptions o;
    o.name = "host";
    o.timeout_s = 900.0;
    netplay::MatchDef shape;
    shape.players = 0;
    std::string port_file;
    bool port_given = false;
    while (arg.next()) {
        const std::string& a = arg.current();
        if (parseNetplayOption(a, arg, o, shape)) continue;
        if (a == "--port") {
            o.port = static_cast<std::uint16_t>(parseInteger(a, arg.value(), 0, 65535));
            port_given = true;
        } else if (a == "--port-file") {
            port_file = arg.value();
        } else if (a == "--ai") {
            o.driver = netplay::LocalDriver::Ai;
        } else if (a == "--spectators") {
            o.spectators = static_cast<int>(parseInteger(a, arg.value(), 0, 16));
        } else {
            throw UsageError("unknown option \"" + a + "\"");
        }
    }
    if (!port_given) throw UsageError("host needs --port P");
    if (shape.players == 0) throw UsageError("host needs --players N");
    if (shape.seats() > netplay::kMaxSeats) throw UsageError("--players and --bots: at most 8 seats in all");
    if (o.join_at != 0 || o.spectator || o.leave_at != 0 || o.vanish_at != 0) throw UsageError("--join-at, --leave-at, --vanish-at and --spectate are for join");
    netplay::MatchDef match;
    try {
        match = loadNetplayMatch(o, shape);
    } catch (const LoadError& e) {
        std::fprintf(stderr, "traction netplay host: %s\n", e.what());
        return 2;
    }
    std::unique_ptr<netplay::Peer> peer = netplay::Peer::host(o, match);
    std::printf("netplay host: listening on port %u for %d players and %d bots on %s\n", peer->port(), match.players, match.bots,
                o.level_ref.c_str());
    std::fflush(stdout);
    if (!port_file.empty()) {
        std::ofstream out(port_file, std::ios::trunc);
        out << peer->port() << "\n";
        if (!out) {
            std::fprintf(stderr, "traction netplay host: cannot write %s\n", port_file.c_str());
            return 2;
        }
    }
    return finish("host", *peer);
}

int joinCommand(ArgCursor& arg) {
    netplay::PeerOptions o;
    o.timeout_s = 900.0;
    o.level_ref.clear();
    o.vehicle_ref.clear();
    netplay::MatchDef shape;
    std::string address;
    while (arg.next()) {
        const std::string& a = arg.current();
        if (parseNetplayOption(a, arg, o, shape)) continue;
        if (a == "--ai") o.driver = netplay::LocalDriver::Ai;
        else if (arg.isOption()) throw UsageError("unknown option \"" + a + "\"");
        else if (address.empty()) address = a;
        else throw UsageError("join takes one HOST:PORT");
    }
    if (address.empty()) throw UsageError("join needs HOST:PORT");
    parseHostPort(address, o.host, o.port);
    setJoinOverrides(o.level_ref, o.vehicle_ref);
    std::unique_ptr<netplay::Peer> peer = netplay::Peer::join(o, &loadJoinedMatch);
    return finish(o.spectator ? "spectator" : "join", *peer);
}

}  // namespace

int netplayCommand(const Args& args) {
    ArgCursor arg(args);
    if (!arg.next()) throw UsageError("netplay needs host or join");
    const std::string sub = arg.current();
    if (sub == "host") return hostCommand(arg);
    if (sub == "join") return joinCommand(arg);
    throw UsageError("netplay needs host or join, got \"" + sub + "\"");
}

}  // namespace traction::cli
