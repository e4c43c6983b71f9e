#include "traction/netplay/peer.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <optional>
#include <random>
#include <stdexcept>
#include <thread>

#include "traction/netplay/rollback.hpp"
#include "traction/netplay/time_sync.hpp"
#include "traction/race_driver.hpp"
#include "traction/replay.hpp"
#include "traction/speed_plan.hpp"
#include "transport.hpp"

namespace traction::netplay {

namespace {

/// The input delay the host may choose, frames, at most.
constexpr std::uint32_t kMaxAutoInputDelay = 8;
/// Frames one turn may play (catching up after a stall or a late join).
constexpr int kMaxFramesPerTurn = 10;
/// Time sync waits at most this often, frames, and this much at once.
constexpr std::uint32_t kSyncEveryFrames = 20;
constexpr double kMaxSyncAdjust = 30.0;
/// Round trips the host measures to each client before it chooses the input delay.
constexpr std::uint32_t kRttSamplesToStart = 8;
constexpr double kRttWaitMs = 2000.0;
/// Silence allowed before the race, wall s (at least; --silence if longer).
constexpr double kLobbySilenceS = 10.0;
/// A connection must say Hello within this, wall s (a connection flood).
constexpr double kHelloWithinS = 3.0;
/// The lobby goes out this often, wall ms.
constexpr double kLobbyEveryMs = 500.0;
/// The host waits this long for FinAcks, wall s.
constexpr double kFinWaitS = 5.0;
/// A match without --ticks ends by laps, or after this many frames at most.
constexpr std::uint32_t kMaxMatchTicks = 60u * 60u * 60u;

/// Saves kept: the barrier's and 32 more, so that a desync found when the
/// other side's hash comes (a round trip later) still has the tick to dump.
std::size_t slotsFor(std::uint32_t max_prediction) { return max_prediction + 32; }

double wallMs() {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::uint64_t randomToken() {
    std::random_device rd;
    std::uint64_t t = 0;
    while (t == 0) t = (static_cast<std::uint64_t>(rd()) << 32) ^ rd();
    return t;
}

/// One remote: a client (at the host) or the host (at a client).
struct Link {
    std::uint32_t conn = 0;
    std::uint64_t token = 0;
    enum class State { Hello, Lobby, Waiting, Playing, Finished, Gone } state = State::Hello;
    int seat = -1;             ///< the remote's seat (-1: a spectator)
    bool spectator = false, ready = false, loaded = false;
    std::string name;
    std::uint32_t join_at = 0;
    double connected_wall = 0.0, last_valid_wall = 0.0, loaded_wall = 0.0;
    RttMeter rtt;
    TimeSync sync;
    std::uint32_t echo_ms = 0;  ///< its clock_ms last heard
    double echo_wall = 0.0;     ///< when
    bool heard_clock = false;
    std::uint32_t heard_frame = 0;  ///< its frame in its last Inputs
    std::array<std::uint32_t, kMaxSeats> acked{};  ///< what it has of each seat's inputs
    std::uint32_t hash_ack = 0;  ///< frames of my hashes it has
    std::uint32_t start = 0;     ///< its first frame
    std::vector<std::uint64_t> hashes = std::vector<std::uint64_t>(kHashWindow, 0);
    std::vector<std::uint32_t> hash_frame = std::vector<std::uint32_t>(kHashWindow, kNever);
    std::uint32_t hash_next = 0;  ///< frames before this of its hashes are here
    std::uint32_t checked = 0;    ///< compared up to
    bool fin_sent = false, fin_acked = false;
    double fin_sent_wall = 0.0;
};

std::string hex(std::uint64_t h) { return hashToHex(h); }

}  // namespace

struct Peer::Impl {
    bool is_host = false;
    PeerOptions opt;
    Loader loader = nullptr;
    MatchDef match;
    Welcome welcome;  ///< client: what the host said; host: what it says
    std::unique_ptr<Transport> transport;
    std::unique_ptr<LinkRelay> relay;
    FrameClock clock;
    std::unique_ptr<RaceGame> game;
    std::unique_ptr<RollbackSession> session;
    std::size_t slots = 0;
    std::map<std::uint32_t, Link> links;  ///< by connection
    Phase phase = Phase::Connecting;
    int my_seat = -1;
    std::uint64_t my_token = 0;  ///< client: the token the host gave
    std::uint32_t input_delay = 0, max_prediction = 16;
    std::uint32_t end_tick = 0;   ///< 0: not known yet
    std::optional<Fin> fin;       ///< client: the host's
    std::uint64_t initial_hash = 0;
    DriverInput local_input;
    std::optional<RaceDriver> ai;
    std::size_t ai_sees = 0;  ///< the cars the AI was last told of
    DropCounts dropped;
    std::uint64_t desyncs = 0;
    std::vector<std::string> dumps;
    std::string message, error;
    std::uint64_t stalled = 0, clock_frames = 0;
    std::uint32_t last_due = 0;
    std::uint32_t last_sync_frame = 0;
    std::uint32_t last_report = 0;
    double last_lobby_wall = 0.0;
    double start_wall = 0.0, finished_wall = 0.0, last_send_wall = 0.0;
    double end_wall = 0.0;  ///< host: when its own frames reached the end
    std::uint32_t last_sent_due = kNever;
    bool ready = false;
    bool start_requested = false;

    Impl(const PeerOptions& o) : opt(o), clock(o.clock_speed), max_prediction(o.max_prediction) {
        start_wall = wallMs();
        slots = slotsFor(max_prediction);
    }

    // ---- output ----
    void say(const std::string& line) {
        message = line;
        if (opt.verbose) std::fprintf(stderr, "[%s] %s\n", is_host ? "host" : my_seat >= 0 ? ("seat " + std::to_string(my_seat + 1)).c_str() : "client", line.c_str());
    }
    void fail(const std::string& why) {
        if (phase == Phase::Failed || phase == Phase::Finished) return;
        error = why;
        phase = Phase::Failed;
        say(why);
    }

    // ---- sending ----
    void send(Link& l, Transport::Channel ch, Payload p) {
        Message m;
        m.token = l.token;
        m.payload = std::move(p);
        transport->send(l.conn, ch, encodeMessage(m));
    }
    void sendReliable(Link& l, Payload p) { send(l, Transport::Channel::Reliable, std::move(p)); }

    void sendInputs(Link& l) {
        Inputs m;
        const double now = clock.nowMs();
        m.frame = session ? session->frame() : 0;
        m.advantage = static_cast<std::int16_t>(std::clamp(std::lround(l.sync.localAdvantage() * 4.0), -32000L, 32000L));
        m.clock_ms = static_cast<std::uint32_t>(std::max(1.0, now));
        if (l.heard_clock) {
            m.echo_ms = l.echo_ms;
            m.echo_age_ms = static_cast<std::uint16_t>(std::clamp((wallMs() - l.echo_wall) * clock.speed(), 0.0, 65535.0));
        }
        bool behind = false;
        if (session && (l.state == Link::State::Playing || l.state == Link::State::Finished)) {
            RollbackSession& s = *session;
            const int seats = match.seats();
            if (is_host) m.events_total = s.eventsKnown();
            m.hash_ack = l.hash_next;
            for (int seat = 0; seat < seats; ++seat) {
                // Acks: at the host, of the client's own seat; at a client, of every seat.
                if (is_host ? seat == l.seat : true) m.acks.push_back(Ack{static_cast<std::uint8_t>(seat), s.realNext(seat)});
                // Inputs: the host relays every seat but the client's own; a client sends its own.
                const bool mine = is_host ? seat != l.seat : seat == my_seat;
                if (!mine || s.from(seat) == kNever) continue;
                const std::uint32_t from = std::max({l.acked[static_cast<std::size_t>(seat)], s.from(seat), l.start});
                const std::uint32_t to = std::min({s.realNext(seat), s.until(seat), from + static_cast<std::uint32_t>(kMaxInputsPerBlock)});
                if (from >= to) continue;
                if (!s.hasInput(seat, from)) {
                    // It lags so far that the inputs it needs are no longer held.
                    behind = true;
                    continue;
                }
                InputBlock b;
                b.seat = static_cast<std::uint8_t>(seat);
                b.first = from;
                for (std::uint32_t f = from; f < to && s.hasInput(seat, f); ++f) b.inputs.push_back(s.input(seat, f));
                m.blocks.push_back(std::move(b));
            }
            const std::uint32_t final_frames = s.finalFrames();
            std::uint32_t first = std::max(l.hash_ack, l.start);
            if (final_frames > kHashWindow / 2 && first < final_frames - kHashWindow / 2) first = final_frames - kHashWindow / 2;
            m.first_hash = first;
            for (std::uint32_t f = first; f < final_frames && m.hashes.size() < kMaxHashesPerMessage; ++f) {
                if (!s.hasHash(f)) break;
                m.hashes.push_back(s.hash(f));
            }
        }
        send(l, Transport::Channel::Unreliable, std::move(m));
        if (behind && is_host) {
            say((l.seat >= 0 ? "seat " + std::to_string(l.seat + 1) : std::string("a spectator")) +
                " fell further behind than the inputs kept (" + std::to_string(kInputWindow) + " frames): dropped");
            transport->disconnect(l.conn);
            leave(l);
        }
    }

    // ---- receiving ----
    void heardInputs(Link& l, const Inputs& m) {
        // The round trip, in game ms: my clock now, less my clock then, less
        // the time it held my clock before answering.
        if (m.echo_ms != 0) {
            const double rtt = clock.nowMs() - static_cast<double>(m.echo_ms) - static_cast<double>(m.echo_age_ms);
            if (rtt >= 0.0 && rtt < 10000.0) l.rtt.sample(rtt);
        }
        l.echo_ms = m.clock_ms;
        l.echo_wall = wallMs();
        l.heard_clock = true;
        if (!session || (l.state != Link::State::Playing && l.state != Link::State::Finished)) return;  // the lobby's pings
        RollbackSession& s = *session;
        // Its frames from before it played (a late joiner's pings in the
        // lobby, still on their way) say nothing of its clock.
        if (m.frame >= l.start && m.frame != 0) {
            l.sync.heard(m.frame, m.advantage / 4.0, l.rtt.meanMs(), s.frame(), clock.frameMs());
            l.heard_frame = m.frame;
        }
        if (!is_host) s.setEventsAnnounced(m.events_total);
        l.hash_ack = std::max(l.hash_ack, std::min(m.hash_ack, s.finalFrames()));
        for (const Ack& a : m.acks) {
            // kNever: it needs none of that seat's now (no car yet, or a bot's) — not "it has them all".
            if (a.known == kNever) continue;
            auto& acked = l.acked[a.seat];
            acked = std::max(acked, a.known);
        }
        bool refused = false;
        for (const InputBlock& b : m.blocks) {
            const bool theirs = is_host ? b.seat == l.seat : b.seat != my_seat;
            if (!theirs) {
                ++dropped.forged;  // inputs for a seat that is not the sender's to give
                say("dropped Inputs for seat " + std::to_string(b.seat + 1) + " from " + (is_host ? "seat " + std::to_string(l.seat + 1) : "the host"));
                return;
            }
        }
        for (const InputBlock& b : m.blocks)
            for (std::size_t i = 0; i < b.inputs.size(); ++i)
                if (s.addInput(b.seat, b.first + static_cast<std::uint32_t>(i), b.inputs[i]) == RollbackSession::Take::Refused) refused = true;
        if (refused) ++dropped.refused_inputs;
        for (std::size_t i = 0; i < m.hashes.size(); ++i) {
            const std::uint32_t f = m.first_hash + static_cast<std::uint32_t>(i);
            if (f < l.hash_next) continue;
            if (f > l.hash_next) {
                // The sender skipped frames too old to keep: they cannot be compared.
                l.hash_next = f;
                l.checked = std::max(l.checked, f);
            }
            l.hashes[f % kHashWindow] = m.hashes[i];
            l.hash_frame[f % kHashWindow] = f;
            l.hash_next = f + 1;
        }
    }

    /// A message from a connection; false when it was dropped.
    bool decode(const Transport::Event& e, Message& m, Link& l) {
        std::string why;
        if (!decodeMessage(e.data.data(), e.data.size(), match.seats() > 0 ? match.seats() : kMaxSeats, m, why)) {
            ++dropped.malformed;
            say("dropped a message from " + transport->address(e.connection) + ": " + why);
            return false;
        }
        if (is_host && l.state == Link::State::Hello && m.kind() != Kind::Hello) {
            ++dropped.out_of_place;  // nothing but a Hello before the Hello
            say(std::string("dropped a ") + kindName(m.kind()) + " before Hello from " + transport->address(l.conn));
            return false;
        }
        // Hello and Refuse come before a token; a client learns its own from
        // the Welcome. Anything else must carry this connection's.
        const bool before_token = m.kind() == Kind::Hello || m.kind() == Kind::Refuse || (!is_host && m.kind() == Kind::Welcome && l.token == 0);
        if (!before_token && !is_host && l.token == 0) {
            return false;  // the host's pings can overtake its Welcome: not a forgery, not ours yet
        }
        if (!before_token && (l.token == 0 || m.token != l.token)) {
            ++dropped.forged;
            say(std::string("dropped a ") + kindName(m.kind()) + " with another token from " + transport->address(e.connection));
            return false;
        }
        const bool unreliable_kind = m.kind() == Kind::Inputs;
        if (unreliable_kind != (e.channel == Transport::Channel::Unreliable)) {
            ++dropped.out_of_place;
            return false;
        }
        return true;
    }

    void compareHashes() {
        if (!session) return;
        const std::uint32_t final_frames = session->finalFrames();
        for (auto& [id, l] : links) {
            if (l.state != Link::State::Playing && l.state != Link::State::Finished) continue;
            const std::uint32_t until = std::min(final_frames, l.hash_next);
            for (; l.checked < until; ++l.checked) {
                const std::uint32_t f = l.checked;
                if (l.hash_frame[f % kHashWindow] != f || !session->hasHash(f)) continue;
                const std::uint64_t mine = session->hash(f), theirs = l.hashes[f % kHashWindow];
                if (mine == theirs) continue;
                ++desyncs;
                if (desyncs == 1) dumpDesync(f, mine, theirs, l);
            }
        }
    }

    void dumpDesync(std::uint32_t f, std::uint64_t mine, std::uint64_t theirs, const Link& l) {
        const std::string who = is_host ? "host" : my_seat >= 0 ? "seat" + std::to_string(my_seat + 1) : "spectator";
        const std::string other = is_host ? (l.seat >= 0 ? "seat " + std::to_string(l.seat + 1) : "a spectator") : "the host";
        std::string line = "DESYNC at frame " + std::to_string(f) + ": my hash " + hex(mine) + ", " + other + "'s " + hex(theirs);
        const std::uint32_t tick = f + 1;
        if (session->hasSlot(tick)) {
            const std::string path = opt.dump_dir + "/desync-tick" + std::to_string(tick) + "-" + who + ".state";
            const std::vector<std::uint8_t> bytes = session->stateBytesAt(tick);
            std::ofstream out(path, std::ios::binary | std::ios::trunc);
            out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
            if (out) {
                dumps.push_back(path);
                line += "; my state after it dumped to " + path;
            }
        }
        message = line;
        std::fprintf(stderr, "[%s] %s\n", who.c_str(), line.c_str());
    }

    // ---- frames ----
    void playFrames() {
        RollbackSession& s = *session;
        s.rollbackIfNeeded();
        compareHashes();
        const std::uint32_t due = clock.framesDue();
        const std::uint32_t limit = end_tick > 0 ? std::min(due, end_tick) : std::min(due, kMaxMatchTicks);
        // Time sync (time_sync.hpp): the host's clock is the match's; a
        // client waits when ahead of it and moves on when behind, at most
        // every kSyncEveryFrames.
        if (!is_host && s.frame() >= last_sync_frame + kSyncEveryFrames) {
            Link& l = hostLink();
            if (l.state == Link::State::Playing && l.sync.heardAny() && l.rtt.samples() >= 4) {
                const double adjust = l.sync.recommendAdjust(kMaxSyncAdjust);
                if (adjust != 0.0) {
                    clock.wait(adjust);
                    l.sync.acted(adjust);
                    last_sync_frame = s.frame();
                }
            }
        }
        bool barrier = false;
        for (int n = 0; n < kMaxFramesPerTurn && s.frame() < limit; ++n) {
            if (!s.canAdvance()) {
                barrier = true;
                break;
            }
            giveLocalInput();
            s.advance();
        }
        if (opt.verbose && s.frame() / 300 != last_report / 300) {
            last_report = s.frame();
            std::string line = "frame " + std::to_string(s.frame()) + " due " + std::to_string(due) + " confirmed " + std::to_string(s.confirmed());
            for (auto& [id, l] : links)
                line += "; link " + std::to_string(l.seat + 1) + ": heard frame " + std::to_string(l.heard_frame) + " adv " +
                        std::to_string(l.sync.localAdvantage()) + "/" + std::to_string(l.sync.remoteAdvantage()) + " rtt " +
                        std::to_string(l.rtt.meanMs());
            say(line);
        }
        if (due > last_due) {
            // Clock frames of the match (not those after its end, waiting for the others).
            const std::uint32_t end = end_tick > 0 ? end_tick : kMaxMatchTicks;
            const std::uint32_t fresh = last_due >= end ? 0 : std::min(due, end) - last_due;
            clock_frames += fresh;
            if (barrier && s.frame() < limit) stalled += fresh;
            last_due = due;
        }
    }

    void giveLocalInput() {
        if (my_seat < 0) return;
        RollbackSession& s = *session;
        const std::uint32_t f = s.frame(), target = f + input_delay;
        if (!s.needs(my_seat, target) && s.realNext(my_seat) > target) return;
        WireInput chosen{};
        const VehicleId car = game->seats()[static_cast<std::size_t>(my_seat)].car;
        if (car != 0 && opt.driver == LocalDriver::Ai && ai) {
            if (game->world().vehicles().size() != ai_sees) {  // a car came: the AI sees it too
                ai->setRivals(game->world().vehicles());
                ai_sees = game->world().vehicles().size();
            }
            chosen = quantize(ai->drive(game->world(), car));
        }
        else if (opt.driver != LocalDriver::Ai) chosen = quantize(local_input);
        // Frames between the last given and this one (the first input-delay
        // frames of a car) get neutral inputs.
        for (std::uint32_t g = s.realNext(my_seat); g <= target && g != kNever; ++g)
            if (s.needs(my_seat, g)) s.addInput(my_seat, g, g == target ? chosen : WireInput{});
    }

    void makeAi() {
        if (opt.driver != LocalDriver::Ai || my_seat < 0) return;
        RaceDriverConfig c;
        c.seed = static_cast<std::uint64_t>(my_seat);
        ai.emplace(match.course, c);
        ai->setRivals(game->world().vehicles());
        ai_sees = game->world().vehicles().size();
    }

    // ---- shared turn pieces ----
    void sendInputsIfDue() {
        const std::uint32_t due = clock.framesDue();
        if (due == last_sent_due) return;
        last_sent_due = due;
        for (auto& [id, l] : links)
            if (l.state == Link::State::Lobby || l.state == Link::State::Playing || l.state == Link::State::Finished ||
                (!is_host && l.state != Link::State::Gone && phase != Phase::Connecting))
                sendInputs(l);
    }

    void checkSilence() {
        const double now = wallMs();
        for (auto& [id, l] : links) {
            if (l.state == Link::State::Gone) continue;
            const double since = l.last_valid_wall > 0.0 ? l.last_valid_wall : l.connected_wall;
            if (is_host && l.state == Link::State::Hello && now - l.connected_wall > kHelloWithinS * 1000.0) {
                say("dropped " + transport->address(l.conn) + ": no Hello within " + std::to_string(static_cast<int>(kHelloWithinS)) + " s");
                transport->drop(l.conn);
                l.state = Link::State::Gone;
                continue;
            }
            // Before the race a peer may be busy a while (a joiner computes
            // the course when it hears the match): the lobby allows more.
            const bool racing = l.state == Link::State::Playing && phase == Phase::Running;
            const double allowed_s = racing ? opt.silence_s : std::max(opt.silence_s, kLobbySilenceS);
            if (now - since > allowed_s * 1000.0 && l.state != Link::State::Finished) {
                if (is_host) {
                    say((l.seat >= 0 ? "seat " + std::to_string(l.seat + 1) : std::string("a spectator")) + " is silent: taken as gone");
                    transport->disconnect(l.conn);
                    leave(l);
                } else {
                    fail("the host is silent (nothing valid for " + std::to_string(static_cast<int>(opt.silence_s)) + " s)");
                }
            }
        }
    }

    // ---- host ----
    std::vector<LobbySeat> lobbySeats() const {
        std::vector<LobbySeat> seats(static_cast<std::size_t>(match.seats()));
        seats[0] = LobbySeat{SeatKind::Player, true, true, 0, opt.name};
        for (int s = match.players; s < match.seats(); ++s)
            seats[static_cast<std::size_t>(s)] = LobbySeat{SeatKind::Bot, true, true, 0, "bot " + std::to_string(s + 1)};
        for (const auto& [id, l] : links) {
            if (l.seat < 0 || l.state == Link::State::Gone || l.state == Link::State::Hello) continue;
            LobbySeat& seat = seats[static_cast<std::size_t>(l.seat)];
            seat.kind = SeatKind::Player;
            seat.connected = true;
            seat.ready = l.ready;
            seat.ping_ms = static_cast<std::uint16_t>(std::min(65535.0, l.rtt.meanMs()));
            seat.name = l.name;
        }
        if (game) {
            const auto& gs = game->seats();
            for (std::size_t s = 0; s < gs.size(); ++s)
                if (gs[s].kind == SeatKind::Bot) {
                    seats[s].kind = SeatKind::Bot;
                    seats[s].connected = true;
                }
        }
        return seats;
    }

    void broadcastLobby() {
        last_lobby_wall = wallMs();
        const Lobby seats{lobbySeats()};
        for (auto& [id, l] : links)
            if (l.state == Link::State::Lobby || l.state == Link::State::Waiting || l.state == Link::State::Playing) sendReliable(l, seats);
    }

    int freeSeat() const {
        for (int s = 1; s < match.players; ++s) {
            bool taken = false;
            for (const auto& [id, l] : links) taken = taken || (l.seat == s && l.state != Link::State::Gone);
            // A seat whose player left mid-race is a bot's now.
            if (game && game->seats()[static_cast<std::size_t>(s)].kind != SeatKind::Open) taken = true;
            if (session && session->from(s) != kNever) taken = true;
            if (!taken) return s;
        }
        return -1;
    }

    void refuse(Link& l, const std::string& why) {
        say("refused " + transport->address(l.conn) + ": " + why);
        Message m;
        m.payload = Refuse{why.substr(0, kMaxReasonBytes)};
        transport->send(l.conn, Transport::Channel::Reliable, encodeMessage(m));
        transport->disconnect(l.conn);
        l.state = Link::State::Gone;
        l.seat = -1;
    }

    void hostMessage(Link& l, const Message& m) {
        if (l.state == Link::State::Hello && m.kind() != Kind::Hello) {
            ++dropped.out_of_place;
            say(std::string("dropped a ") + kindName(m.kind()) + " before Hello from " + transport->address(l.conn));
            return;
        }
        switch (m.kind()) {
            case Kind::Hello: {
                if (l.state != Link::State::Hello) {
                    ++dropped.out_of_place;
                    return;
                }
                const Hello& h = std::get<Hello>(m.payload);
                if (h.protocol != kProtocolVersion)
                    return refuse(l, "protocol version " + std::to_string(h.protocol) + ", the host speaks " + std::to_string(kProtocolVersion));
                if (h.determinism != determinismIdentity())
                    return refuse(l, "this build steps the World differently from the host's (determinism identity " + hex(h.determinism) +
                                         ", the host's " + hex(determinismIdentity()) + ")");
                l.name = h.name.empty() ? "player" : h.name;
                l.spectator = h.spectator;
                l.join_at = h.join_at;
                if (h.spectator) {
                    int watching = 0;
                    for (const auto& [id, o] : links) watching += o.spectator && o.state != Link::State::Gone && o.state != Link::State::Hello;
                    if (watching >= opt.spectators)
                        return refuse(l, opt.spectators == 0 ? "this match takes no spectators"
                                                             : "the match has its " + std::to_string(opt.spectators) + " spectators");
                } else {
                    l.seat = freeSeat();
                    if (l.seat < 0) return refuse(l, "the match is full (" + std::to_string(match.players) + " players)");
                }
                l.token = randomToken();
                l.state = Link::State::Lobby;
                l.last_valid_wall = wallMs();
                Welcome w = welcome;
                w.seat = l.seat < 0 ? kNoSeat : static_cast<std::uint8_t>(l.seat);
                w.running = session != nullptr;
                sendReliable(l, w);
                say((l.seat >= 0 ? "seat " + std::to_string(l.seat + 1) : std::string("a spectator")) + ": " + l.name + " from " +
                    transport->address(l.conn));
                broadcastLobby();
                return;
            }
            case Kind::Ready: {
                if (l.state != Link::State::Lobby && l.state != Link::State::Waiting) {
                    ++dropped.out_of_place;
                    return;
                }
                const Ready& r = std::get<Ready>(m.payload);
                if (r.level_hash != welcome.level_hash)
                    return refuse(l, "your level \"" + welcome.level + "\" differs from the host's (content hash " + hex(r.level_hash) +
                                         ", the host's " + hex(welcome.level_hash) + ")");
                if (r.vehicle_hash != welcome.vehicle_hash)
                    return refuse(l, "your vehicle \"" + welcome.vehicle + "\" differs from the host's (content hash " + hex(r.vehicle_hash) +
                                         ", the host's " + hex(welcome.vehicle_hash) + ")");
                if (!l.loaded) l.loaded_wall = wallMs();
                l.loaded = true;
                l.ready = r.ready;
                if (session && l.state == Link::State::Lobby) {
                    // The race is under way: a late joiner or spectator, served at
                    // once or at the tick it asked for (seatLateJoiners).
                    l.state = Link::State::Waiting;
                }
                broadcastLobby();
                return;
            }
            case Kind::Inputs: {
                if (l.state == Link::State::Hello) {
                    ++dropped.out_of_place;
                    return;
                }
                heardInputs(l, std::get<Inputs>(m.payload));
                return;
            }
            case Kind::FinAck: {
                if (!l.fin_sent) {
                    ++dropped.out_of_place;
                    return;
                }
                l.fin_acked = true;
                l.state = Link::State::Finished;
                if (std::get<FinAck>(m.payload).hash != fin->hash) {
                    ++desyncs;
                    say((l.seat >= 0 ? "seat " + std::to_string(l.seat + 1) : std::string("a spectator")) + " ended at another hash");
                }
                return;
            }
            case Kind::Leave: {
                say((l.seat >= 0 ? "seat " + std::to_string(l.seat + 1) : std::string("a spectator")) + " left");
                transport->disconnect(l.conn);
                leave(l);
                return;
            }
            default:
                // What only a host sends (Welcome, Lobby, Start, State, Event, Fin, Refuse) never comes to one.
                ++dropped.out_of_place;
                say(std::string("dropped a ") + kindName(m.kind()) + " from " + transport->address(l.conn) + ": only a host sends it");
                return;
        }
    }

    void addEvent(SeatEvent e) {
        e.index = session->eventsKnown();
        if (session->addEvent(e) != RollbackSession::Take::Taken) return;
        for (auto& [id, l] : links)
            if (l.state == Link::State::Playing) sendReliable(l, e);
    }

    void leave(Link& l) {
        const Link::State was = l.state;
        l.state = Link::State::Gone;
        if (was == Link::State::Finished) return;
        if (l.seat >= 0 && session && session->from(l.seat) != kNever && session->until(l.seat) == kNever) {
            // Its car goes on with an AI driver from the first frame of its
            // inputs the host does not have: no peer can have confirmed it.
            SeatEvent e;
            e.type = SeatEvent::Type::ToBot;
            e.seat = static_cast<std::uint8_t>(l.seat);
            e.frame = std::max(session->realNext(l.seat), session->confirmed());
            addEvent(e);
            say("seat " + std::to_string(l.seat + 1) + "'s car goes on as a bot from frame " + std::to_string(e.frame));
        }
        broadcastLobby();
    }

    void serveState(Link& l, const SeatEvent* join) {
        RollbackSession& s = *session;
        const std::uint32_t t = s.finalFrames();
        State st;
        st.tick = t;
        st.hash = t > s.startFrame() ? s.hash(t - 1) : initial_hash;
        st.host_frame = s.frame();
        st.input_delay = static_cast<std::uint8_t>(input_delay);
        st.max_prediction = static_cast<std::uint8_t>(max_prediction);
        st.events = s.events();
        st.bytes = s.stateBytesAt(t);
        l.start = t;
        l.acked.fill(t);
        l.hash_ack = t;
        l.hash_next = t;
        l.checked = t;
        l.state = Link::State::Playing;
        sendReliable(l, st);
        say("sent the state of tick " + std::to_string(t) + " (" + std::to_string(st.bytes.size()) + " bytes) to " +
            (l.seat >= 0 ? "seat " + std::to_string(l.seat + 1) : std::string("a spectator")) +
            (join ? ", its car from frame " + std::to_string(join->frame) : std::string()));
    }

    void seatLateJoiners() {
        for (auto& [id, l] : links) {
            if (l.state != Link::State::Waiting || !l.loaded || session->frame() < l.join_at) continue;
            if (l.spectator) {
                serveState(l, nullptr);
                continue;
            }
            SeatEvent e;
            e.type = SeatEvent::Type::AddPlayer;
            e.seat = static_cast<std::uint8_t>(l.seat);
            // The first frame of the host's own inputs it has not given yet:
            // no peer can have confirmed it.
            e.frame = std::max(session->realNext(0), session->confirmed());
            const Pose p = game->placeFor(l.seat);
            e.x = p.position.x;
            e.y = p.position.y;
            e.heading = p.heading_rad;
            addEvent(e);  // to the others; the joiner gets it in the state
            serveState(l, &e);
        }
    }

    bool mayStart() const {
        if (session || phase != Phase::Lobby) return false;
        // Every client ready, and its round trip measured (or, from one that
        // does not answer the pings, 2 s of waiting for it).
        const double now = wallMs();
        for (const auto& [id, l] : links)
            if (l.state == Link::State::Lobby &&
                (!(l.loaded && l.ready) || (l.rtt.samples() < kRttSamplesToStart && now - l.loaded_wall < kRttWaitMs)))
                return false;
        // A window's host starts when asked (the seats still open take late joiners);
        // a headless one when every player seat is taken.
        if (!opt.auto_start) return start_requested;
        for (int s = 1; s < match.players; ++s) {
            bool here = false;
            for (const auto& [id, l] : links) here = here || (l.seat == s && l.state == Link::State::Lobby);
            if (!here) return false;
        }
        return true;
    }

    void startRace() {
        double rtt = 0.0;
        for (const auto& [id, l] : links)
            if (l.state == Link::State::Lobby) rtt = std::max(rtt, l.rtt.medianMs());
        input_delay = opt.input_delay >= 0 ? static_cast<std::uint32_t>(opt.input_delay)
                                           : inputDelayFor(rtt, clock.frameMs(), kMaxAutoInputDelay);
        std::vector<bool> starting(static_cast<std::size_t>(match.seats()), false);
        starting[0] = true;
        for (const auto& [id, l] : links)
            if (l.seat >= 0 && l.state == Link::State::Lobby && l.join_at == 0 && l.loaded) starting[static_cast<std::size_t>(l.seat)] = true;
        std::uint8_t mask = 0;
        for (int s = 0; s < match.seats(); ++s)
            if (starting[static_cast<std::size_t>(s)] || s >= match.players) mask = static_cast<std::uint8_t>(mask | (1u << s));
        game = std::make_unique<RaceGame>(match, starting, slots);
        if (opt.inject_desync_at > 0) game->injectDesyncAt(opt.inject_desync_at);
        initial_hash = game->hash();
        session = std::make_unique<RollbackSession>(*game, match.seats(), max_prediction, slots);
        makeAi();
        clock.startAt(0);
        last_due = 0;
        Start st{static_cast<std::uint8_t>(input_delay), static_cast<std::uint8_t>(max_prediction), mask};
        for (auto& [id, l] : links) {
            if (l.state != Link::State::Lobby) continue;
            if ((l.seat >= 0 && !starting[static_cast<std::size_t>(l.seat)]) || (l.spectator && l.join_at > 0)) {
                // Late (it asked for a tick, or has not loaded the match yet):
                // its car comes when it is ready and the host at its tick.
                l.state = Link::State::Waiting;
                continue;
            }
            l.start = 0;
            l.acked.fill(0);
            l.state = Link::State::Playing;
            sendReliable(l, st);
        }
        phase = Phase::Running;
        say("the race starts: " + std::to_string(match.seats()) + " seats, input delay " + std::to_string(input_delay) +
            " frames (round trip " + std::to_string(static_cast<int>(rtt)) + " ms), prediction up to " + std::to_string(max_prediction));
        broadcastLobby();
    }

    void hostEnd() {
        RollbackSession& s = *session;
        if (end_tick == 0 && s.finalFrames() == s.frame() && s.frame() > 0 && game->allFinished()) {
            end_tick = s.frame();
            say("every car has its laps at frame " + std::to_string(end_tick));
        }
        if (end_tick == 0 && s.frame() >= kMaxMatchTicks) end_tick = kMaxMatchTicks;
        if (end_tick == 0 || s.finalFrames() < end_tick) return;
        const double now = wallMs();
        if (!fin) {
            fin = Fin{end_tick, s.hash(end_tick - 1)};
            end_wall = now;
        }
        // A joiner that has not confirmed the end kFinWaitS after the host
        // had it (it sends no hashes, or lags hopelessly) does not hold the
        // match open: the host ends without it.
        const bool waited_enough = now - end_wall > kFinWaitS * 1000.0;
        bool all = true;
        for (auto& [id, l] : links) {
            if (l.state == Link::State::Gone || l.state == Link::State::Hello) continue;
            if (l.state == Link::State::Lobby || l.state == Link::State::Waiting) {
                // Never got its car: the match is over for it too.
                sendReliable(l, *fin);
                transport->disconnect(l.conn);
                l.state = Link::State::Gone;
                continue;
            }
            if (!l.fin_sent && l.hash_next >= end_tick && l.checked >= end_tick) {
                sendReliable(l, *fin);
                l.fin_sent = true;
                l.fin_sent_wall = now;
            }
            if (!l.fin_acked) {
                all = false;
                if ((l.fin_sent && now - l.fin_sent_wall > kFinWaitS * 1000.0) || waited_enough) {
                    say((l.seat >= 0 ? "seat " + std::to_string(l.seat + 1) : std::string("a spectator")) + " did not confirm the end");
                    l.state = Link::State::Gone;
                }
            }
        }
        if (all) {
            phase = Phase::Finished;
            finished_wall = now;
            for (auto& [id, l] : links)
                if (l.state == Link::State::Finished) transport->disconnect(l.conn);
        }
    }

    void hostTurn() {
        if (relay) relay->pump();
        Transport::Event e;
        while (transport->poll(e)) {
            if (e.type == Transport::Event::Type::Connect) {
                Link l;
                l.conn = e.connection;
                l.connected_wall = wallMs();
                l.hash_frame.assign(kHashWindow, kNever);
                links[e.connection] = std::move(l);
                continue;
            }
            auto it = links.find(e.connection);
            if (it == links.end()) continue;
            Link& l = it->second;
            if (e.type == Transport::Event::Type::Disconnect) {
                if (l.state != Link::State::Gone) {
                    say((l.seat >= 0 ? "seat " + std::to_string(l.seat + 1) : std::string("a connection")) + " disconnected");
                    leave(l);
                }
                continue;
            }
            if (l.state == Link::State::Gone) continue;
            Message m;
            if (!decode(e, m, l)) continue;
            l.last_valid_wall = wallMs();
            hostMessage(l, m);
        }
        if (phase == Phase::Connecting) phase = Phase::Lobby;
        if (mayStart()) startRace();
        if (session && phase == Phase::Running) {
            seatLateJoiners();
            playFrames();
            compareHashes();
            hostEnd();
        }
        sendInputsIfDue();
        if (wallMs() - last_lobby_wall > kLobbyEveryMs) broadcastLobby();
        checkSilence();
        if (relay) relay->pump();
        transport->flush();
        // Forget the links that are gone (their seats are free or a bot's).
        for (auto it = links.begin(); it != links.end();)
            it = it->second.state == Link::State::Gone && !transport->connected(it->first) ? links.erase(it) : std::next(it);
    }

    // ---- client ----
    Link& hostLink() { return links.begin()->second; }

    void clientMessage(Link& l, const Message& m) {
        switch (m.kind()) {
            case Kind::Refuse:
                fail("the host refused: " + std::get<Refuse>(m.payload).reason);
                return;
            case Kind::Welcome: {
                if (phase != Phase::Connecting) {
                    ++dropped.out_of_place;
                    return;
                }
                welcome = std::get<Welcome>(m.payload);
                l.token = m.token;
                my_token = m.token;
                my_seat = welcome.seat == kNoSeat ? -1 : welcome.seat;
                try {
                    match = loader(welcome.level, welcome.vehicle);
                } catch (const std::exception& ex) {
                    fail("the host's match (level \"" + welcome.level + "\", vehicle \"" + welcome.vehicle + "\") does not load here: " + ex.what());
                    return;
                }
                match.players = welcome.players;
                match.bots = welcome.seats - welcome.players;
                match.laps = welcome.laps;
                try {
                    // Now, not when the race starts: it takes a while, and the clock would start that late.
                    match.course = computeCourse(*match.level, *match.vehicle);
                } catch (const std::exception& ex) {
                    fail("the host's level \"" + welcome.level + "\" gives no racing line here: " + ex.what());
                    return;
                }
                const std::uint64_t lh = contentHash(*match.level), vh = contentHash(*match.vehicle);
                if (lh != welcome.level_hash) {
                    fail("the host's level \"" + welcome.level + "\" is not mine (content hash " + hex(welcome.level_hash) + " there, " + hex(lh) + " here)");
                    return;
                }
                if (vh != welcome.vehicle_hash) {
                    fail("the host's vehicle \"" + welcome.vehicle + "\" is not mine (content hash " + hex(welcome.vehicle_hash) + " there, " +
                         hex(vh) + " here)");
                    return;
                }
                end_tick = welcome.ticks;
                phase = Phase::Lobby;
                say("welcome: " + std::string(my_seat >= 0 ? "seat " + std::to_string(my_seat + 1) : "a spectator") + " of " +
                    std::to_string(welcome.seats) + " on " + welcome.level);
                sendReliable(l, Ready{ready || opt.auto_start, lh, vh});
                return;
            }
            case Kind::Lobby: {
                if (phase == Phase::Connecting) {
                    ++dropped.out_of_place;
                    return;
                }
                const Lobby& lob = std::get<Lobby>(m.payload);
                if (static_cast<int>(lob.seats.size()) != match.seats()) {
                    ++dropped.malformed;
                    return;
                }
                lobby = lob.seats;
                return;
            }
            case Kind::Start: {
                if (phase != Phase::Lobby || session) {
                    ++dropped.out_of_place;
                    return;
                }
                const Start& st = std::get<Start>(m.payload);
                input_delay = st.input_delay;
                max_prediction = st.max_prediction;
                slots = slotsFor(max_prediction);
                std::vector<bool> starting(static_cast<std::size_t>(match.seats()));
                for (int s = 0; s < match.seats(); ++s) starting[static_cast<std::size_t>(s)] = (st.starting >> s) & 1u;
                if (!starting[0] || (my_seat >= 0 && !starting[static_cast<std::size_t>(my_seat)])) {
                    ++dropped.malformed;
                    return;
                }
                game = std::make_unique<RaceGame>(match, starting, slots);
                if (opt.inject_desync_at > 0) game->injectDesyncAt(opt.inject_desync_at);
                initial_hash = game->hash();
                session = std::make_unique<RollbackSession>(*game, match.seats(), max_prediction, slots);
                beginPlaying(l, 0, 0);
                say("the race starts: input delay " + std::to_string(input_delay) + " frames");
                return;
            }
            case Kind::State: {
                if (phase != Phase::Lobby || session) {
                    ++dropped.out_of_place;
                    return;
                }
                const State& st = std::get<State>(m.payload);
                input_delay = st.input_delay;
                max_prediction = st.max_prediction;
                slots = slotsFor(max_prediction);
                auto g = std::make_unique<RaceGame>(match, slots);
                try {
                    g->restoreBytes(st.bytes);
                } catch (const std::exception& ex) {
                    fail(std::string("the host's state does not restore here: ") + ex.what());
                    return;
                }
                if (g->tick() != st.tick || g->hash() != st.hash) {
                    fail("the host's state restores to another hash (tick " + std::to_string(g->tick()) + ", hash " + hex(g->hash()) +
                         "; the host's " + hex(st.hash) + ")");
                    return;
                }
                game = std::move(g);
                initial_hash = game->hash();
                session = std::make_unique<RollbackSession>(*game, match.seats(), max_prediction, slots);
                for (const SeatEvent& e : st.events) session->addEvent(e);
                session->setEventsAnnounced(static_cast<std::uint32_t>(st.events.size()));
                beginPlaying(l, st.tick, st.host_frame);
                say("restored the host's state of tick " + std::to_string(st.tick) + " from " + std::to_string(st.bytes.size()) + " bytes");
                return;
            }
            case Kind::Event: {
                if (!session) {
                    ++dropped.out_of_place;
                    return;
                }
                const SeatEvent& e = std::get<SeatEvent>(m.payload);
                if (session->addEvent(e) == RollbackSession::Take::Refused) {
                    ++dropped.out_of_place;
                    say("dropped an event the session refused");
                    return;
                }
                if (e.type == SeatEvent::Type::ToBot) say("seat " + std::to_string(e.seat + 1) + "'s car goes on as a bot from frame " + std::to_string(e.frame));
                else say("seat " + std::to_string(e.seat + 1) + " joins at frame " + std::to_string(e.frame));
                return;
            }
            case Kind::Inputs:
                heardInputs(l, std::get<Inputs>(m.payload));
                return;
            case Kind::Fin: {
                const Fin& f = std::get<Fin>(m.payload);
                // A Fin ends nothing by itself: this peer ends when it has
                // played and confirmed the match's frames; the Fin's tick must
                // be the match's end as this peer knows it.
                if (!session || f.tick == 0 || (welcome.ticks != 0 && f.tick != welcome.ticks) || f.tick < session->startFrame()) {
                    ++dropped.out_of_place;
                    say("dropped a Fin for tick " + std::to_string(f.tick));
                    if (!session) fail("the match ended before this peer's car came");
                    return;
                }
                fin = f;
                end_tick = f.tick;
                return;
            }
            default:
                ++dropped.out_of_place;
                say(std::string("dropped a ") + kindName(m.kind()) + " from the host: only a client sends it");
                return;
        }
    }

    void beginPlaying(Link& l, std::uint32_t start, std::uint32_t host_frame) {
        l.start = start;
        l.acked.fill(start);
        l.hash_ack = l.hash_next = l.checked = start;
        l.state = Link::State::Playing;
        phase = Phase::Running;
        // The host is half a round trip further on than it said.
        const double ahead = l.rtt.any() ? l.rtt.meanMs() / 2.0 / clock.frameMs() : 0.0;
        clock.startAt(std::max(start, static_cast<std::uint32_t>(std::lround(host_frame + ahead))));
        last_due = clock.framesDue();
        last_sync_frame = start;
        makeAi();
    }

    void clientEnd() {
        RollbackSession& s = *session;
        Link& l = hostLink();
        if (!fin || end_tick == 0) return;
        if (s.finalFrames() < end_tick || s.frame() < end_tick || l.checked < end_tick) return;
        const std::uint64_t mine = s.hash(end_tick - 1);
        if (mine != fin->hash) {
            ++desyncs;
            say("the host ended at hash " + hex(fin->hash) + ", this peer at " + hex(mine));
        }
        sendReliable(l, FinAck{mine});
        transport->disconnect(l.conn);
        l.state = Link::State::Finished;
        phase = Phase::Finished;
        finished_wall = wallMs();
    }

    std::vector<LobbySeat> lobby;

    void clientTurn() {
        if (relay) relay->pump();
        Transport::Event e;
        while (transport->poll(e)) {
            if (links.empty()) break;
            Link& l = hostLink();
            if (e.type == Transport::Event::Type::Connect) {
                l.connected_wall = wallMs();
                l.last_valid_wall = wallMs();
                Hello h;
                h.determinism = determinismIdentity();
                h.spectator = opt.spectator;
                h.ai = opt.driver == LocalDriver::Ai;
                h.join_at = opt.join_at;
                h.name = opt.name.substr(0, kMaxNameBytes);
                Message m;
                m.payload = h;
                transport->send(l.conn, Transport::Channel::Reliable, encodeMessage(m));
                continue;
            }
            if (e.type == Transport::Event::Type::Disconnect) {
                if (phase == Phase::Connecting && l.last_valid_wall == 0.0) fail("cannot connect to " + opt.host + ":" + std::to_string(opt.port));
                else if (phase != Phase::Finished) fail(fin ? "the host ended the match" : "the host left");
                l.state = Link::State::Gone;
                continue;
            }
            Message m;
            if (!decode(e, m, l)) continue;
            l.last_valid_wall = wallMs();
            clientMessage(l, m);
            if (phase == Phase::Failed) return;
        }
        if (phase == Phase::Connecting && wallMs() - start_wall > 10000.0) fail("cannot connect to " + opt.host + ":" + std::to_string(opt.port));
        if (session && phase == Phase::Running) {
            playFrames();
            compareHashes();
            clientEnd();
            if (opt.vanish_at > 0 && session->frame() >= opt.vanish_at) {
                std::fprintf(stderr, "netplay: vanishing at frame %u (--vanish-at)\n", session->frame());
                std::_Exit(3);
            }
            if (opt.leave_at > 0 && phase == Phase::Running && session->frame() >= opt.leave_at) {
                Link& l = hostLink();
                sendReliable(l, Leave{});
                transport->disconnect(l.conn);
                l.state = Link::State::Finished;
                phase = Phase::Finished;
                say("left the match at frame " + std::to_string(session->frame()));
            }
        }
        if (phase != Phase::Connecting) sendInputsIfDue();
        if (phase == Phase::Running || phase == Phase::Lobby) checkSilence();
        if (relay) relay->pump();
        transport->flush();
    }
};

Peer::Peer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Peer::~Peer() {
    if (impl_ && impl_->transport) {
        for (auto& [id, l] : impl_->links) impl_->transport->disconnect(id);
        impl_->transport->flush();
    }
}

std::unique_ptr<Peer> Peer::host(const PeerOptions& options, const MatchDef& match) {
    auto m = std::make_unique<Impl>(options);
    m->is_host = true;
    m->match = match;
    if (!m->match.course) m->match.course = computeCourse(*match.level, *match.vehicle);
    m->my_seat = 0;
    if (match.players < 1 || match.seats() > kMaxSeats || match.seats() < 1)
        throw std::invalid_argument("netplay: 1 to 8 seats (players and bots)");
    m->welcome.seats = static_cast<std::uint8_t>(match.seats());
    m->welcome.players = static_cast<std::uint8_t>(match.players);
    m->welcome.laps = static_cast<std::uint16_t>(match.laps);
    m->welcome.ticks = options.ticks;
    m->welcome.level = options.level_ref;
    m->welcome.vehicle = options.vehicle_ref;
    m->welcome.level_hash = contentHash(*match.level);
    m->welcome.vehicle_hash = contentHash(*match.vehicle);
    m->end_tick = options.ticks;
    // Players, spectators, and room for connections that are refused.
    const std::size_t peers = static_cast<std::size_t>(match.players + std::max(0, options.spectators)) + 8;
    if (options.link.active()) {
        // ENet on a loopback port of its own; the relay has the match's port.
        m->transport = Transport::listen("127.0.0.1", 0, peers);
        m->relay = std::make_unique<LinkRelay>(options.link, m->clock, options.bind, options.port, "127.0.0.1", m->transport->port());
    } else {
        m->transport = Transport::listen(options.bind, options.port, peers);
    }
    return std::unique_ptr<Peer>(new Peer(std::move(m)));
}

std::unique_ptr<Peer> Peer::join(const PeerOptions& options, Loader load) {
    auto m = std::make_unique<Impl>(options);
    m->loader = load;
    if (options.link.active()) {
        m->relay = std::make_unique<LinkRelay>(options.link, m->clock, "127.0.0.1", 0, options.host, options.port);
        m->transport = Transport::connect("127.0.0.1", m->relay->port());
    } else {
        m->transport = Transport::connect(options.host, options.port);
    }
    Link l;
    l.conn = 1;
    l.connected_wall = wallMs();
    l.seat = 0;
    m->links[1] = std::move(l);
    return std::unique_ptr<Peer>(new Peer(std::move(m)));
}

bool Peer::update() {
    Impl& m = *impl_;
    if (m.phase == Phase::Finished || m.phase == Phase::Failed) return false;
    try {
        if (m.is_host) m.hostTurn();
        else m.clientTurn();
    } catch (const std::exception& e) {
        m.fail(std::string("netplay: ") + e.what());
    }
    if (m.phase != Phase::Finished && m.phase != Phase::Failed && wallMs() - m.start_wall > m.opt.timeout_s * 1000.0)
        m.fail("the match took longer than its " + std::to_string(static_cast<int>(m.opt.timeout_s)) + " s");
    return m.phase != Phase::Finished && m.phase != Phase::Failed;
}

double Peer::idleMs() const {
    const Impl& m = *impl_;
    // A quarter of a frame, or less when the link simulator has a datagram due sooner.
    double ms = std::min(1.0, m.clock.wallMs(m.clock.frameMs()) / 4.0);
    if (m.relay) ms = std::min(ms, m.relay->msUntilDue());
    return std::max(0.0, ms);
}

PeerResults Peer::run() {
    while (update()) std::this_thread::sleep_for(std::chrono::microseconds(static_cast<std::int64_t>(idleMs() * 1000.0)));
    // Let the last reliable messages (a FinAck, a disconnect) go out.
    Impl& m = *impl_;
    const double until = wallMs() + 200.0;
    Transport::Event e;
    while (wallMs() < until) {
        if (m.relay) m.relay->pump();
        while (m.transport->poll(e)) {
        }
        m.transport->flush();
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return results();
}

void Peer::setLocalInput(const DriverInput& in) { impl_->local_input = in; }

void Peer::setReady(bool ready) {
    Impl& m = *impl_;
    m.ready = ready;
    if (!m.is_host && m.phase == Phase::Lobby && !m.links.empty() && m.match.level)
        m.sendReliable(m.hostLink(), Ready{ready, contentHash(*m.match.level), contentHash(*m.match.vehicle)});
}

void Peer::start() { impl_->start_requested = true; }

std::uint16_t Peer::port() const {
    const Impl& m = *impl_;
    return m.relay && m.is_host ? m.relay->port() : m.transport->port();
}

PeerStatus Peer::status() const {
    const Impl& m = *impl_;
    PeerStatus s;
    s.phase = m.phase;
    s.host = m.is_host;
    s.my_seat = m.my_seat;
    s.seats = m.is_host ? m.lobbySeats() : m.lobby;
    s.frame = m.session ? m.session->frame() : 0;
    s.ticks = m.end_tick;
    s.input_delay = m.input_delay;
    for (const auto& [id, l] : m.links) s.rtt_ms = std::max(s.rtt_ms, l.rtt.meanMs());
    s.message = m.message;
    return s;
}

const RaceGame* Peer::game() const { return impl_->game.get(); }

VehicleId Peer::localCar() const {
    const Impl& m = *impl_;
    if (!m.game || m.my_seat < 0) return 0;
    return m.game->seats()[static_cast<std::size_t>(m.my_seat)].car;
}

PeerResults Peer::results() const {
    const Impl& m = *impl_;
    PeerResults r;
    r.ok = m.phase == Phase::Finished;
    r.error = m.error;
    r.desyncs = m.desyncs;
    r.dumps = m.dumps;
    r.stalled_frames = m.stalled;
    r.clock_frames = m.clock_frames;
    r.waited_frames = m.clock.waitedFrames();
    r.input_delay = m.input_delay;
    for (const auto& [id, l] : m.links) r.rtt_ms = std::max(r.rtt_ms, l.rtt.meanMs());
    r.dropped = m.dropped;
    const TransportStats& ts = m.transport->stats();
    r.dropped.unknown_source += ts.unknown_source;
    r.dropped.oversized += ts.oversized;
    if (m.relay) r.link = m.relay->stats();
    if (m.session) {
        const RollbackStats& st = m.session->stats();
        r.rollbacks = st.rollbacks;
        r.max_depth = st.max_depth;
        r.resimulated = st.resimulated;
        r.predicted_frames = st.predicted_frames;
        r.frames_played = st.frames_played;
        const std::uint32_t end = m.end_tick > 0 ? std::min(m.end_tick, m.session->finalFrames()) : m.session->finalFrames();
        r.ticks = end;
        r.state_hash = end > m.session->startFrame() && m.session->hasHash(end - 1) ? m.session->hash(end - 1) : m.initial_hash;
        r.checkpoints = m.game->checkpointsPassed();
        for (const SeatState& s : m.game->seats()) r.seats.push_back(s.kind);
    }
    return r;
}

std::string resultLine(const PeerResults& r) {
    return "state hash " + hashToHex(r.state_hash) + ", desyncs " + std::to_string(r.desyncs) + ", rollbacks " + std::to_string(r.rollbacks) +
           ", max depth " + std::to_string(r.max_depth) + ", stalled frames " + std::to_string(r.stalled_frames);
}

std::string droppedLine(const DropCounts& d) {
    return "dropped " + std::to_string(d.total()) + " (unknown source " + std::to_string(d.unknown_source) + ", oversized " +
           std::to_string(d.oversized) + ", malformed " + std::to_string(d.malformed) + ", forged " + std::to_string(d.forged) +
           ", out of place " + std::to_string(d.out_of_place) + ", refused inputs " + std::to_string(d.refused_inputs) + ")";
}

}  // namespace traction::netplay
