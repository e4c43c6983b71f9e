#pragma once
// The options `traction netplay host|join` and `traction play --host|--join`
// share (docs/netplay.md, "Running a match"): each parses what it knows of
// them into a PeerOptions and leaves the rest to its command.
#include <string>

#include "cli_args.hpp"
#include "traction/netplay/game.hpp"
#include "traction/netplay/peer.hpp"

namespace traction::cli {

/// The shared options' lines, for the usage texts (a literal, so that each
/// usage is one string).
#define TRACTION_NETPLAY_COMMON_USAGE \
    "  --name NAME         the player's name in the lobby (default: host / player)\n" \
    "  --input-delay N     frames between a control and its effect, 0..30 (host; default:\n" \
    "                      chosen from the round trip, at most 8)\n" \
    "  --max-prediction N  frames a peer runs ahead of its confirmed ones, 2..60 (host; default 16)\n" \
    "  --fast              a frame clock 8 times real time (tests only; the link's delays\n" \
    "                      are game time, so they shrink with it)\n" \
    "  --link-delay-ms MS  simulate a link: one-way delay, 0..2000 (each direction)\n" \
    "  --link-jitter-ms MS +- this, uniform, up to the delay (datagrams reorder)\n" \
    "  --link-loss P       the probability a datagram is lost, 0..0.5\n" \
    "  --link-duplicate P  the probability a datagram arrives twice, 0..0.5\n" \
    "  --seed S            the link simulator's seed (default 1)\n" \
    "  --silence S         wall seconds without a valid message before the other side is\n" \
    "                      taken as gone, 0.5..600 (default 5)\n" \
    "  --timeout S         give up after S wall seconds, 1..86400 (default 900)\n" \
    "  --dump-dir DIR      where a desync's state is written (default .)\n" \
    "  --verbose           a line on stderr for each connection, event and refusal\n" \
    "  --inject-desync-at F  tests: this peer alone shoves a car before frame F (a desync)\n"

/// Takes the current option when it is a shared one (--fast, --link-*,
/// --seed, --name, --input-delay, --max-prediction, --timeout, --silence,
/// --dump-dir, --verbose, --level, --vehicle, --laps, --ticks, --players,
/// --bots, --bind, --join-at, --spectate); false for any other.
bool parseNetplayOption(const std::string& option, ArgCursor& arg, netplay::PeerOptions& o, netplay::MatchDef& match);

/// "HOST:PORT" (an IPv4 address or a name); UsageError otherwise.
void parseHostPort(const std::string& text, std::string& host, std::uint16_t& port);

/// The match a host runs: its level and vehicle loaded (LoadError goes up).
netplay::MatchDef loadNetplayMatch(const netplay::PeerOptions& o, const netplay::MatchDef& shape);

/// A client's loader: the host's level and vehicle names, unless the
/// command line named files for them (--level, --vehicle).
netplay::MatchDef loadJoinedMatch(const std::string& level, const std::string& vehicle);
void setJoinOverrides(const std::string& level, const std::string& vehicle);

}  // namespace traction::cli
