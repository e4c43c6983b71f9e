// A player's process: its car driven by its AI "player", the other car by
// inputs from the network (predicted until they arrive; rollback.hpp), the
// hash exchange (desync.hpp) and, on the host, the late joiner's feed.
//
// One turn of the loop is one frame of the clock (link.hpp):
//   1. wait until the other peer's datagrams due by this frame are all here
//   2. read what the link delivers now: inputs, acks, hashes
//   3. roll back if an input differs from what was predicted
//   4. compare the hashes of frames final on both sides; dump on a desync
//   5. play this frame (the AI picks the local input) or stall at the barrier
//   6. send: my unacknowledged inputs and hashes (the redundancy)
//   7. host: feed the late joiner
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>

#include "desync.hpp"
#include "link.hpp"
#include "match.hpp"
#include "results.hpp"
#include "roles.hpp"
#include "rollback.hpp"
#include "traction/replay.hpp"
#include "udp.hpp"
#include "wire.hpp"

namespace netplay {

namespace {

/// How long a peer waits for a datagram it needs before it gives up, ms of
/// the wall clock (the other process died or hangs).
constexpr int kSilenceMs = 10000;

/// What the host knows of the late joiner.
struct JoinerLink {
    std::optional<sockaddr_in> address;
    std::uint32_t state_tick = 0;
    std::uint64_t state_hash = 0;
    std::vector<std::uint8_t> state;
    bool has_state = false;
    std::uint32_t next = 0;  ///< the first frame it still needs
};

std::vector<std::uint8_t> payloadOf(const std::vector<std::uint8_t>& datagram) {
    return std::vector<std::uint8_t>(datagram.begin() + static_cast<std::ptrdiff_t>(kHeaderSize), datagram.end());
}

}  // namespace

int runPeer(const Options& o) {
    const int me = o.index, them = 1 - o.index;
    const std::string name = "peer" + std::to_string(me);
    const Match match = loadMatch();
    auto world = startWorld(match);
    const std::vector<traction::VehicleId> cars = world->vehicles();
    traction::RaceDriver player = makePlayer(match, me, cars);
    RollbackSession session(*world, me, kMaxPrediction);
    if (o.inject_desync_at >= 0 && me == 1)
        // A bug that only this peer has: a shove of 3 kN·s (a crash that did not
        // happen on the other side), every time this frame is played.
        session.setBeforeStep([&](traction::World& w, std::uint32_t f) {
            if (f == static_cast<std::uint32_t>(o.inject_desync_at)) w.applyImpulse(cars[1], {0.0, 3000.0});
        });

    UdpSocket socket(o.fd);
    const LinkConfig link;
    LinkModel out(link, o.seed * 2 + static_cast<std::uint64_t>(me));  // one seed per direction
    LinkInbox in;
    const std::uint32_t min_delay = out.minDelayFrames();
    DesyncCheck check;
    std::uint32_t their_input_ack = 0, their_hash_ack = 0;  // what they have of mine
    bool fin_sent = false;
    int notify_fd = o.notify_fd;
    JoinerLink joiner;
    HeldLink to_joiner(link, o.seed * 2 + 7);
    const bool serve_joiner = me == 0 && o.join_at > 0;
    std::optional<Mismatch> first_desync;
    std::string dump_path;
    int idle_frames = 0;  // frames of at least 1 ms each with no word from the joiner, once the game is over

    // Physical receive: every datagram goes to where it belongs at once.
    std::vector<std::uint8_t> datagram;
    sockaddr_in from{};
    std::uint32_t frame_now = 0;
    auto receive = [&](int timeout_ms) {
        if (!socket.receive(datagram, from, timeout_ms)) return false;
        try {
            Reader r(datagram);
            const Header h = readHeader(r);
            switch (h.kind) {
                case Kind::Game:
                    // A frame far beyond ours cannot come from an honest peer
                    // (the coupling keeps us within a few frames): dropped
                    // before it makes us allocate for it.
                    if (h.sender == them && h.send_frame < frame_now + 1000) in.arrived(h, payloadOf(datagram));
                    break;
                case Kind::Fin:
                    if (h.sender == them) in.finish();
                    break;
                case Kind::Join:
                    if (serve_joiner && !joiner.address) joiner.address = from;
                    break;
                case Kind::FeedAck:
                    if (serve_joiner && joiner.address && joiner.address->sin_port == from.sin_port) {
                        const FeedAckPayload a = readFeedAck(r);
                        joiner.has_state = joiner.has_state || a.have_state != 0;
                        joiner.next = std::max(joiner.next, a.next_frame);
                    }
                    break;
                default: break;
            }
        } catch (const BadPacket&) {
            // Not ours or damaged: dropped, as a game must.
        }
        return true;
    };

    for (std::uint32_t frame = 0;; ++frame) {
        frame_now = frame;
        // 1. Every datagram that can be due by now has arrived (link.hpp).
        while (receive(0)) {
        }
        while (!fin_sent && !in.readyFor(frame, min_delay))
            if (!receive(kSilenceMs)) throw std::runtime_error(name + ": the other peer is silent");

        // 2. What the link delivers in this frame.
        for (const auto& payload : in.due(frame)) {
            GamePayload g;
            try {
                Reader r(payload);
                g = readGame(r);
            } catch (const BadPacket&) {
                continue;
            }
            // Acks and frames beyond the match are no one's: ignored.
            their_input_ack = std::max(their_input_ack, std::min(g.input_ack, session.known(me)));
            their_hash_ack = std::max(their_hash_ack, std::min(g.hash_ack, session.finalFrames()));
            for (std::uint32_t i = 0; i < g.inputs.size() && i < o.ticks && g.first_input < o.ticks - i; ++i)
                session.addInput(them, g.first_input + i, g.inputs[i]);
            for (std::uint32_t i = 0; i < g.hashes.size() && i < o.ticks && g.first_hash < o.ticks - i; ++i) check.addRemote(g.first_hash + i, g.hashes[i]);
        }
        // A Fin says they have everything of mine.
        if (in.finished()) their_input_ack = their_hash_ack = o.ticks;

        // 3. Rollback.
        session.rollbackIfNeeded();

        // 4. Hashes of frames final on both sides.
        for (const Mismatch& m : check.check(session)) {
            if (first_desync) continue;
            first_desync = m;
            // The state after the frame whose hashes differ, as bytes.
            dump_path = dumpState(o.out, m.frame + 1, me, session.stateBytesAt(m.frame + 1));
            std::printf("[%s] DESYNC at frame %u: my hash %s, theirs %s; my state after it dumped to %s\n", name.c_str(), m.frame,
                        traction::hashToHex(m.mine).c_str(), traction::hashToHex(m.theirs).c_str(), dump_path.c_str());
        }
        // Snapshots still needed: rollbacks go back to frames not yet
        // confirmed, a dump to the tick after the first frame not yet compared.
        session.forgetBefore(std::min(session.finalFrames(), check.checked() + 1));

        // 5. Play a frame, or stall at the prediction barrier. With an input
        // delay the input chosen now is for a later frame (the first frames
        // get none: neutral), and is sent with this frame's datagram.
        if (session.frame() < o.ticks) {
            if (session.canAdvance()) {
                const std::uint32_t f = session.frame();
                if (f == 0)
                    for (std::uint32_t k = 0; k < o.input_delay && k < o.ticks; ++k) session.addInput(me, k, WireInput{});
                if (f + o.input_delay < o.ticks)
                    session.addInput(me, f + o.input_delay,
                                     quantize(player.drive(session.world(), cars[static_cast<std::size_t>(me)])));
                session.advance();
            } else {
                session.stall();
            }
        }
        if (notify_fd >= 0 && session.frame() >= o.join_at) {
            const char byte = 'j';  // the parent starts the joiner now
            (void)::write(notify_fd, &byte, 1);
            ::close(notify_fd);
            notify_fd = -1;
        }

        // 6. Send: through the simulated link, a lost one as its frame number only.
        if (!fin_sent) {
            Header h{Kind::Game, static_cast<std::uint8_t>(me), frame, out.fate(frame)};
            Writer w;
            writeHeader(w, h);
            if (h.deliver_frame != kLost) {
                GamePayload g;
                g.input_ack = session.known(them);
                g.hash_ack = check.remoteKnown();
                g.first_input = their_input_ack;
                for (std::uint32_t f = their_input_ack; f < session.known(me) && g.inputs.size() < kMaxRedundant; ++f)
                    g.inputs.push_back(session.input(me, f));
                g.first_hash = their_hash_ack;
                for (std::uint32_t f = their_hash_ack; f < session.finalFrames() && g.hashes.size() < kMaxRedundant; ++f)
                    g.hashes.push_back(session.hash(f));
                writeGame(w, g);
            }
            socket.sendTo(o.remote_port, w.data());
        }

        // 7. The late joiner: the state once, then the confirmed frames since.
        if (serve_joiner && joiner.address) {
            if (joiner.state.empty()) {
                joiner.state_tick = session.finalFrames();
                joiner.state_hash = joiner.state_tick > 0 ? session.hash(joiner.state_tick - 1) : 0;
                joiner.state = session.stateBytesAt(joiner.state_tick);
                // One datagram holds it (~2.3 KB a car here); a game with more
                // would send it in pieces.
                if (joiner.state.size() > 60000) throw std::runtime_error(name + ": the state is too big for one datagram");
                joiner.next = joiner.state_tick;
                std::printf("[%s] late joiner at frame %u: sending the state of tick %u as %zu bytes\n", name.c_str(), frame,
                            joiner.state_tick, joiner.state.size());
            }
            Writer w;
            if (!joiner.has_state) {
                writeHeader(w, {Kind::State, 0, frame, 0});
                writeState(w, {joiner.state_tick, joiner.state_hash, joiner.state});
            } else {
                FeedPayload feed;
                feed.first = joiner.next;
                for (std::uint32_t f = joiner.next; f < session.finalFrames() && feed.frames.size() < 32; ++f)
                    feed.frames.push_back({{session.input(0, f), session.input(1, f)}, session.hash(f)});
                writeHeader(w, {Kind::Feed, 0, frame, 0});
                writeFeed(w, feed);
            }
            to_joiner.send(frame, std::move(w.data()));
        }
        for (const auto& d : to_joiner.due(frame)) socket.sendTo(*joiner.address, d);

        // Done with the other peer: everything played, confirmed and
        // compared, and they have all of mine.
        const std::uint32_t n = o.ticks;
        if (!fin_sent && session.frame() == n && session.finalFrames() == n && check.checked() == n && their_input_ack == n &&
            their_hash_ack == n) {
            Writer w;
            writeHeader(w, {Kind::Fin, static_cast<std::uint8_t>(me), frame, 0});
            for (int i = 0; i < 3; ++i) socket.sendTo(o.remote_port, w.data());
            fin_sent = true;
        }
        if (fin_sent && (!serve_joiner || joiner.next >= n)) break;
        // Only the joiner is left: no peer paces the clock now, so pace it
        // here (1 ms a frame) rather than flood the joiner with feeds.
        if (fin_sent) {
            const std::uint32_t had = joiner.next;
            receive(1);
            idle_frames = joiner.next == had ? idle_frames + 1 : 0;
            if (idle_frames > kSilenceMs) throw std::runtime_error(name + ": the late joiner never came or went silent");
        }
    }

    std::vector<std::uint64_t> hashes;
    for (std::uint32_t f = 0; f < o.ticks; ++f) hashes.push_back(session.hash(f));
    writeHashes(hashesPath(o.out, name), 0, hashes);
    const RollbackStats& s = session.stats();
    Figures fig{{"frames", std::to_string(s.frames_played)},
                {"input_delay", std::to_string(o.input_delay)},
                {"predicted", std::to_string(s.predicted_frames)},
                {"mispredicted", std::to_string(s.mispredicted)},
                {"rollbacks", std::to_string(s.rollbacks)},
                {"max_depth", std::to_string(s.max_depth)},
                {"resimulated", std::to_string(s.resimulated)},
                {"stalls", std::to_string(s.stalls)},
                {"rollback_us_mean", std::to_string(s.rollbacks ? s.rollback_us_total / static_cast<double>(s.rollbacks) : 0.0)},
                {"rollback_us_max", std::to_string(s.rollback_us_max)},
                {"packets_sent", std::to_string(out.sent())},
                {"packets_lost", std::to_string(out.lost())},
                {"desyncs", std::to_string(check.desyncs())},
                {"final_hash", traction::hashToHex(session.world().stateHash())}};
    // How far each car got: the AI players really race.
    for (std::size_t c = 0; c < cars.size(); ++c) {
        const traction::RaceProgress& pr = session.world().progress(cars[c]);
        fig["car" + std::to_string(c) + "_laps"] = std::to_string(pr.laps);
        fig["car" + std::to_string(c) + "_checkpoints"] =
            std::to_string(pr.laps * static_cast<int>(match.level->checkpoints.size()) + pr.next_checkpoint);
    }
    if (first_desync) {
        fig["desync_frame"] = std::to_string(first_desync->frame);
        fig["dump"] = dump_path;
    }
    if (serve_joiner) fig["joiner_state_tick"] = std::to_string(joiner.state_tick);
    writeFigures(figuresPath(o.out, name), fig);
    std::printf("[%s] %u frames: %llu rollbacks (max depth %llu, %llu ticks re-simulated), %llu stalls, %llu of %llu packets lost, "
                "%llu desynced frames; final hash %s\n",
                name.c_str(), o.ticks, static_cast<unsigned long long>(s.rollbacks), static_cast<unsigned long long>(s.max_depth),
                static_cast<unsigned long long>(s.resimulated), static_cast<unsigned long long>(s.stalls),
                static_cast<unsigned long long>(out.lost()), static_cast<unsigned long long>(out.sent()),
                static_cast<unsigned long long>(check.desyncs()), traction::hashToHex(session.world().stateHash()).c_str());
    return check.desyncs() > 0 ? kExitDesync : kExitOk;
}

}  // namespace netplay
