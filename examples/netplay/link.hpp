#pragma once
// The simulated link, and how time is modelled.
//
// Time: every process counts frames of 1/60 s (its "frame clock"); a frame
// is one turn of its loop, whether the World steps in it or stalls. All link
// times are in milliseconds of that clock (frame × 16.67 ms), never of the
// wall clock, so the processes run as fast as they can and the link still
// delays by 100 ms: a packet sent in frame 10 is read in frame 16 or 17,
// whatever the machine's speed.
//
// The link: each packet's fate is drawn at the sender from a seeded
// generator (the same seed, the same fates): lost with probability `loss`,
// else delivered after delay ± jitter (uniform), at the first frame of the
// receiver whose clock has reached that time. Jitter reorders packets, as
// a real route does.
//
// Conservative coupling: every datagram goes out at once over real UDP with
// its deliver frame written in it (a lost one too, marked lost, so that its
// frame number still counts). The receiver in frame F reads the packets due
// by F; it first waits, really, until it has every datagram the sender sent
// up to frame F − minDelayFrames (no packet sent later can be due by F). So
// what each process sees in each frame is decided by the seeds alone, never
// by the scheduler: rollback counts are the same on every run and machine.
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "wire.hpp"

namespace netplay {

struct LinkConfig {
    double frame_ms = 1000.0 / 60.0;  ///< one frame of the clock, ms
    double delay_ms = 100.0;          ///< one-way delay, ms
    double jitter_ms = 20.0;          ///< ± this, uniform, ms
    double loss = 0.05;               ///< probability a packet is lost
};

/// Seeded fates for one direction of a link (at the sender).
class LinkModel {
public:
    LinkModel(LinkConfig config, std::uint64_t seed);
    /// The frame the receiver reads a packet sent in `send_frame` at, or kLost.
    std::uint32_t fate(std::uint32_t send_frame);
    /// No packet is delivered sooner than this many frames after it was sent.
    std::uint32_t minDelayFrames() const { return min_delay_; }
    std::uint64_t sent() const { return sent_; }
    std::uint64_t lost() const { return lost_; }

private:
    double uniform();  ///< [0, 1)
    LinkConfig config_;
    std::uint64_t state_;
    std::uint32_t min_delay_;
    std::uint64_t sent_ = 0, lost_ = 0;
};

/// The receiving end: datagrams as they came in over UDP, handed out at
/// their deliver frames.
class LinkInbox {
public:
    /// A datagram of this link came in (already parsed header, its payload bytes).
    void arrived(const Header& h, std::vector<std::uint8_t> payload);
    /// Every datagram the sender sent in frames 0..clock()-1 has arrived.
    std::uint32_t clock() const { return clock_; }
    /// The sender said its clock stops (Kind::Fin): wait for it no more.
    void finish() { finished_ = true; }
    bool finished() const { return finished_; }
    /// Whether the packets due by `frame` are all known (see the coupling above).
    bool readyFor(std::uint32_t frame, std::uint32_t min_delay) const {
        return finished_ || frame < min_delay || clock_ > frame - min_delay;
    }
    /// The payloads due by `frame`, in the order they are due (then by send frame).
    std::vector<std::vector<std::uint8_t>> due(std::uint32_t frame);

private:
    std::vector<bool> seen_;  ///< by send frame
    std::uint32_t clock_ = 0;
    bool finished_ = false;
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::uint8_t>> pending_;  ///< (deliver, send) → payload
};

/// A link whose delay is kept at the sender (for the late joiner, which is
/// not on the frame clock): a packet goes out over UDP when the sender's
/// clock reaches its deliver frame.
class HeldLink {
public:
    HeldLink(LinkConfig config, std::uint64_t seed) : model_(config, seed) {}
    /// Queues a packet sent in `frame` (or drops it, as its fate says).
    void send(std::uint32_t frame, std::vector<std::uint8_t> datagram);
    /// The datagrams due by `frame`, to go out now.
    std::vector<std::vector<std::uint8_t>> due(std::uint32_t frame);
    const LinkModel& model() const { return model_; }

private:
    LinkModel model_;
    std::multimap<std::uint32_t, std::vector<std::uint8_t>> queue_;
};

}  // namespace netplay
