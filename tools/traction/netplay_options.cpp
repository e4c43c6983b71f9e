#include "netplay_options.hpp"

#include <memory>

#include "traction/level_io.hpp"
#include "traction/vehicle_io.hpp"

namespace traction::cli {

bool parseNetplayOption(const std::string& a, ArgCursor& arg, netplay::PeerOptions& o, netplay::MatchDef& match) {
    auto value = [&] { return arg.value(); };
    if (a == "--name") {
        o.name = value();
        if (o.name.empty() || o.name.size() > netplay::kMaxNameBytes) throw UsageError("--name: 1 to 24 characters");
        for (char c : o.name)
            if (c < 0x20 || c > 0x7e) throw UsageError("--name: printable ASCII only");
    } else if (a == "--input-delay") {
        o.input_delay = static_cast<int>(parseInteger(a, value(), 0, 30));
    } else if (a == "--max-prediction") {
        o.max_prediction = static_cast<std::uint32_t>(parseInteger(a, value(), 2, 60));
    } else if (a == "--fast") {
        o.clock_speed = 8.0;
    } else if (a == "--link-delay-ms") {
        o.link.delay_ms = parseNumber(a, value(), 0.0, 2000.0);
    } else if (a == "--link-jitter-ms") {
        o.link.jitter_ms = parseNumber(a, value(), 0.0, 2000.0);
    } else if (a == "--link-loss") {
        o.link.loss = parseNumber(a, value(), 0.0, 0.5);
    } else if (a == "--link-duplicate") {
        o.link.duplicate = parseNumber(a, value(), 0.0, 0.5);
    } else if (a == "--seed") {
        o.link.seed = static_cast<std::uint64_t>(parseInteger(a, value(), 0, 9007199254740992LL));
    } else if (a == "--silence") {
        o.silence_s = parseNumber(a, value(), 0.5, 600.0);
    } else if (a == "--timeout") {
        o.timeout_s = parseNumber(a, value(), 1.0, 86400.0);
    } else if (a == "--dump-dir") {
        o.dump_dir = value();
    } else if (a == "--verbose") {
        o.verbose = true;
    } else if (a == "--level") {
        o.level_ref = value();
    } else if (a == "--vehicle") {
        o.vehicle_ref = value();
    } else if (a == "--laps") {
        match.laps = static_cast<int>(parseInteger(a, value(), 1, 100));
    } else if (a == "--ticks") {
        o.ticks = static_cast<std::uint32_t>(parseInteger(a, value(), 1, 216000));
    } else if (a == "--players") {
        match.players = static_cast<int>(parseInteger(a, value(), 1, netplay::kMaxSeats));
    } else if (a == "--bots") {
        match.bots = static_cast<int>(parseInteger(a, value(), 0, netplay::kMaxSeats - 1));
    } else if (a == "--bind") {
        o.bind = value();
    } else if (a == "--join-at") {
        o.join_at = static_cast<std::uint32_t>(parseInteger(a, value(), 0, 216000));
    } else if (a == "--leave-at") {
        o.leave_at = static_cast<std::uint32_t>(parseInteger(a, value(), 1, 216000));
    } else if (a == "--inject-desync-at") {
        o.inject_desync_at = static_cast<std::uint32_t>(parseInteger(a, value(), 1, 216000));
    } else if (a == "--vanish-at") {
        o.vanish_at = static_cast<std::uint32_t>(parseInteger(a, value(), 1, 216000));
    } else if (a == "--spectate") {
        o.spectator = true;
    } else {
        return false;
    }
    if (o.link.jitter_ms > o.link.delay_ms) throw UsageError("--link-jitter-ms must be at most --link-delay-ms");
    return true;
}

void parseHostPort(const std::string& text, std::string& host, std::uint16_t& port) {
    const std::size_t colon = text.rfind(':');
    if (colon == std::string::npos || colon == 0) throw UsageError("expected HOST:PORT, got \"" + text + "\"");
    host = text.substr(0, colon);
    port = static_cast<std::uint16_t>(parseInteger("the port of " + text, text.substr(colon + 1), 1, 65535));
}

netplay::MatchDef loadNetplayMatch(const netplay::PeerOptions& o, const netplay::MatchDef& shape) {
    netplay::MatchDef m = shape;
    m.level = std::make_shared<const LevelDef>(loadLevel(o.level_ref));
    m.vehicle = std::make_shared<const VehicleDef>(loadVehicle(o.vehicle_ref));
    return m;
}

namespace {
std::string level_override, vehicle_override;
}  // namespace

void setJoinOverrides(const std::string& level, const std::string& vehicle) {
    level_override = level;
    vehicle_override = vehicle;
}

netplay::MatchDef loadJoinedMatch(const std::string& level, const std::string& vehicle) {
    netplay::MatchDef m;
    m.level = std::make_shared<const LevelDef>(loadLevel(level_override.empty() ? level : level_override));
    m.vehicle = std::make_shared<const VehicleDef>(loadVehicle(vehicle_override.empty() ? vehicle : vehicle_override));
    return m;
}

}  // namespace traction::cli
