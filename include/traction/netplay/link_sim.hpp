#pragma once
// The seeded link simulator (docs/netplay.md, "The link simulator"): a UDP
// relay in the process between its ENet host and the other side, that
// delays each datagram by delay ± jitter (uniform, so datagrams reorder as
// on a real route), loses it with probability `loss`, sends it twice with
// probability `duplicate`. ENet above it sees a real lossy link: its
// reliable packets are resent, its fragments reassembled, its round trip
// measured through the delay. Each datagram's fate comes from a seeded
// generator (splitmix64), one per direction of each client, so a seed
// gives the same fates in the same order; when each datagram is sent
// still depends on the scheduler, so runs differ in their timing, not in
// their link. Delays are game ms: with a FrameClock of speed k, k times
// shorter in wall time.
//
// A joiner puts the relay in front of its own connection (it listens on a
// loopback port its ENet host connects to and relays to the host); a host
// puts it in front of its ENet host (it listens on the match's port and
// relays every client's datagrams, each from a socket of its own, to the
// host's port on loopback). Either way both directions of that link are
// simulated.
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>

#include "traction/netplay/time_sync.hpp"

namespace traction::netplay {

struct LinkConfig {
    double delay_ms = 0.0;   ///< one way, game ms
    double jitter_ms = 0.0;  ///< ± this, uniform, game ms (≤ delay_ms)
    double loss = 0.0;       ///< probability a datagram is lost, 0..1
    double duplicate = 0.0;  ///< probability a datagram is sent twice (the copy 0..jitter later), 0..1
    std::uint64_t seed = 1;
    bool active() const { return delay_ms > 0.0 || jitter_ms > 0.0 || loss > 0.0 || duplicate > 0.0; }
};
/// Throws std::invalid_argument naming the field for a value out of range
/// (delay 0..2000 ms, jitter 0..delay, loss and duplicate 0..0.5).
void checkLinkConfig(const LinkConfig& c);

/// The fates of one direction's datagrams, in order.
class LinkFates {
public:
    LinkFates(const LinkConfig& config, std::uint64_t stream);
    struct Fate {
        bool lost = false;
        double delay_ms = 0.0;       ///< game ms
        bool duplicated = false;
        double copy_delay_ms = 0.0;  ///< the copy's, game ms
    };
    Fate next();

private:
    double uniform();  ///< [0, 1)
    LinkConfig config_;
    std::uint64_t state_;
};

struct LinkStats {
    std::uint64_t relayed = 0, lost = 0, duplicated = 0, overflowed = 0;
};

class LinkRelay {
public:
    /// Listens on `listen_host`:`listen_port` (0: any free port) and relays
    /// to `target_host`:`target_port`. Throws std::runtime_error naming the
    /// address when a socket cannot be had.
    LinkRelay(const LinkConfig& config, const FrameClock& clock, const std::string& listen_host, std::uint16_t listen_port,
              const std::string& target_host, std::uint16_t target_port);
    ~LinkRelay();
    LinkRelay(const LinkRelay&) = delete;
    LinkRelay& operator=(const LinkRelay&) = delete;

    std::uint16_t port() const;
    /// Reads every datagram waiting and sends every one due; call often.
    void pump();
    /// Wall ms until the next datagram is due (a large number for none).
    double msUntilDue() const;
    const LinkStats& stats() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace traction::netplay
