#pragma once
// The options `traction netplay host|join` and `traction play --host|--join`
// share (docs/netplay.md, "Running a match"): each parses what it knows of
// them into a PeerOptions and leaves the rest to its command.
#include <string>

#include "cli_args.hpp"
#include "traction/netplay/game.hpp"
#include "traction/netplay/peer.hpp"

namespace traction::cli {

/// The options' lines for a usage text.
extern const char* const kNetplayCommonUsage;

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
