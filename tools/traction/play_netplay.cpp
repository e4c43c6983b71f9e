// `traction play [LEVEL] --host PORT [--players N] [--bots B] ...` and
// `traction play --join HOST:PORT ...`: a network race in a window
// (docs/netplay.md, "In a window"). The window (render/race_window.hpp)
// knows nothing of netplay; NetRace below hands it a netplay peer.
#include <algorithm>
#include <cctype>
#include <cstdio>

#include "cli_args.hpp"
#include "commands.hpp"
#include "netplay_options.hpp"
#include "traction/load_error.hpp"
#include "traction/netplay/peer.hpp"
#include "traction/render/race_window.hpp"

namespace traction::cli {

namespace {

std::string upper(std::string s) {
    for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return s;
}

class NetRace final : public render::LiveRace {
public:
    NetRace(std::unique_ptr<netplay::Peer> peer, std::shared_ptr<const LevelDef> level, bool host, std::uint16_t port)
        : peer_(std::move(peer)), level_(std::move(level)), host_(host), port_(port) {}
    bool update() override { return peer_->update(); }
    const World* world() const override { return peer_->game() ? &peer_->game()->world() : nullptr; }
    std::shared_ptr<const LevelDef> level() const override {
        return peer_->game() ? peer_->game()->match().level : level_;
    }
    VehicleId focus() const override { return peer_->localCar(); }
    void setInput(const DriverInput& in) override { peer_->setLocalInput(in); }
    void confirm() override {
        if (host_) peer_->start();
        else peer_->setReady(true);
    }
    std::vector<std::string> lines() const override {
        const netplay::PeerStatus s = peer_->status();
        std::vector<std::string> out;
        std::string head = host_ ? "HOST ON PORT " + std::to_string(port_) : "JOINED";
        if (s.my_seat >= 0) head += "  SEAT " + std::to_string(s.my_seat + 1);
        switch (s.phase) {
            case netplay::Phase::Connecting: head += "  CONNECTING"; break;
            case netplay::Phase::Lobby: head += host_ ? "  ENTER STARTS THE RACE" : "  ENTER WHEN READY"; break;
            case netplay::Phase::Running:
                head += "  FRAME " + std::to_string(s.frame) + (s.ticks ? " OF " + std::to_string(s.ticks) : std::string());
                break;
            case netplay::Phase::Finished: head += "  FINISHED"; break;
            case netplay::Phase::Failed: head += "  ENDED"; break;
        }
        out.push_back(head);
        std::string seats;
        for (std::size_t i = 0; i < s.seats.size(); ++i) {
            const netplay::LobbySeat& seat = s.seats[i];
            std::string one = std::to_string(i + 1) + " ";
            if (seat.kind == netplay::SeatKind::Bot) one += "BOT";
            else if (!seat.connected) one += "OPEN";
            else {
                one += upper(seat.name);
                if (seat.ping_ms > 0) one += " " + std::to_string(seat.ping_ms) + " MS";
                if (s.phase == netplay::Phase::Lobby) one += seat.ready ? " READY" : " NOT READY";
            }
            seats += (i ? "  |  " : "") + one;
        }
        if (!seats.empty()) out.push_back(seats);
        if (s.phase == netplay::Phase::Running)
            out.push_back("PING " + std::to_string(static_cast<int>(s.rtt_ms)) + " MS  INPUT DELAY " + std::to_string(s.input_delay) +
                          " FRAMES");
        if (!s.message.empty() && s.phase != netplay::Phase::Running) out.push_back(upper(s.message.substr(0, 100)));
        return out;
    }
    netplay::Peer& peer() { return *peer_; }

private:
    std::unique_ptr<netplay::Peer> peer_;
    std::shared_ptr<const LevelDef> level_;
    bool host_;
    std::uint16_t port_;
};

}  // namespace

bool isNetplayPlay(const Args& args) {
    return std::find(args.begin(), args.end(), "--host") != args.end() || std::find(args.begin(), args.end(), "--join") != args.end();
}

int playNetplay(const Args& args) {
    netplay::PeerOptions o;
    o.auto_start = false;
    o.timeout_s = 86400.0;
    o.name.clear();
    netplay::MatchDef shape;
    shape.players = 2;
    render::RaceWindowOptions win;
    bool host = false, join = false;
    std::string address, level_arg;
    ArgCursor arg(args);
    while (arg.next()) {
        const std::string& a = arg.current();
        if (parseNetplayOption(a, arg, o, shape)) continue;
        if (a == "--host") {
            host = true;
            o.port = static_cast<std::uint16_t>(parseInteger(a, arg.value(), 0, 65535));
        } else if (a == "--join") {
            join = true;
            address = arg.value();
        } else if (a == "--ai") {
            o.driver = netplay::LocalDriver::Ai;
        } else if (a == "--size") {
            parseSize(a, arg.value(), render::kMaxCanvasSide, win.width, win.height);
        } else if (a == "--view-height") {
            win.view_height_m = parseNumber(a, arg.value(), 15.0, 400.0);
        } else if (a == "--screenshot") {
            win.screenshot = arg.value();
        } else if (a == "--screenshot-at") {
            // TICK:PNG
            const std::string v = arg.value();
            const std::size_t colon = v.find(':');
            if (colon == std::string::npos) throw UsageError("--screenshot-at needs TICK:PNG, got \"" + v + "\"");
            win.screenshot_tick = static_cast<std::uint64_t>(parseInteger(a, v.substr(0, colon), 1, 100000000));
            win.screenshot_at_tick = v.substr(colon + 1);
        } else if (a == "--script") {
            try {
                win.script = render::parseKeyScript(arg.value());
            } catch (const std::invalid_argument& e) {
                throw UsageError(std::string("--script: ") + e.what());
            }
        } else if (arg.isOption()) {
            throw UsageError("unknown option \"" + a + "\" for a network race");
        } else if (level_arg.empty()) {
            level_arg = a;
        } else {
            throw UsageError("play takes one LEVEL");
        }
    }
    if (host == join) throw UsageError("--host PORT or --join HOST:PORT, one of them");
    if (!level_arg.empty()) o.level_ref = level_arg;
    if (o.name.empty()) o.name = host ? "host" : "player";
    std::unique_ptr<netplay::Peer> peer;
    std::shared_ptr<const LevelDef> level;
    if (host) {
        netplay::MatchDef match;
        try {
            match = loadNetplayMatch(o, shape);
        } catch (const LoadError& e) {
            std::fprintf(stderr, "traction play: %s\n", e.what());
            return 2;
        }
        if (match.seats() > netplay::kMaxSeats) throw UsageError("--players and --bots: at most 8 seats in all");
        level = match.level;
        peer = netplay::Peer::host(o, match);
        std::printf("netplay host: listening on port %u\n", peer->port());
    } else {
        if (!level_arg.empty()) throw UsageError("a joiner plays the host's level: no LEVEL with --join");
        parseHostPort(address, o.host, o.port);
        setJoinOverrides("", "");
        peer = netplay::Peer::join(o, &loadJoinedMatch);
    }
    std::fflush(stdout);
    const std::uint16_t port = peer->port();
    NetRace race(std::move(peer), level, host, port);
    win.title = host ? "traction: hosting on port " + std::to_string(port) : "traction: " + address;
    std::string error;
    if (render::runRaceWindow(race, win, error) != 0) {
        std::fprintf(stderr, "traction play: %s\n", error.c_str());
        return 2;
    }
    const netplay::PeerResults r = race.peer().results();
    std::printf("%s\n", netplay::resultLine(r).c_str());
    if (!r.ok && !r.error.empty()) {
        std::fprintf(stderr, "traction play: %s\n", r.error.c_str());
        return 1;
    }
    return r.desyncs > 0 ? 1 : 0;
}

}  // namespace traction::cli
