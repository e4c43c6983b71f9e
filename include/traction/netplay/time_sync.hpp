#pragma once
// Time: the frame clock, the input delay chosen from the round trip, and
// GGPO's time sync by frame advantage (docs/netplay.md, "Time").
//
// A peer plays a frame whenever its clock says one is due (60 Hz of the
// wall clock; `--fast` runs the same clock `speed` times faster, for tests,
// the link simulator's delays scaled alike). Clocks of two processes drift
// and start apart (a Start resent by ENet, a slow first frame): the one
// that runs ahead predicts more, makes the other roll back more and stalls
// at its barrier. So each side tells the other its frame and its frame
// advantage (how far ahead of the other it thinks it is: its frame minus
// the other's last frame heard plus half the round trip in frames). Their
// disagreement halved is how far ahead I am (GGPO's
// TimeSync::recommend_frame_wait_duration). In a star the host's clock is
// the reference and each client corrects its whole lead over it as it
// measures it: it waits when ahead, and when behind moves its clock on and
// plays the frames it missed at once (what a late joiner does to catch up).
#include <chrono>
#include <cstdint>

namespace traction::netplay {

/// The game's clock: ms since it started, at `speed` times the wall clock.
class FrameClock {
public:
    explicit FrameClock(double speed = 1.0, double frame_ms = 1000.0 / 60.0);
    /// Game ms since the clock started.
    double nowMs() const;
    /// Wall ms for `game_ms` of game time.
    double wallMs(double game_ms) const { return game_ms / speed_; }
    double frameMs() const { return frame_ms_; }
    double speed() const { return speed_; }
    /// Frames due by now (since the start, less those waited).
    std::uint32_t framesDue() const;
    /// Plays `frames` fewer frames from now on (time sync's wait).
    void wait(double frames) { waited_frames_ += frames; }
    double waitedFrames() const { return waited_frames_; }
    /// Starts counting frames from `frame` now (a late joiner starts at its state's tick).
    void startAt(std::uint32_t frame);

private:
    double speed_, frame_ms_;
    std::chrono::steady_clock::time_point start_;
    double first_frame_ = 0.0, waited_frames_ = 0.0;
};

/// The input delay a round trip asks for, frames: the whole frames that hold
/// the one-way time, so that an input arrives by the frame it is played at
/// from a host to a client; at most max_delay. A star's two clients are two legs apart:
/// the host gives the largest of its clients' round trips.
std::uint32_t inputDelayFor(double rtt_ms, double frame_ms, std::uint32_t max_delay);

/// The frame advantage over one remote, and the wait it recommends.
class TimeSync {
public:
    /// A message from the remote: its frame when sent, its advantage over me
    /// (frames), and the round trip now (ms); my frame and the frame length.
    void heard(std::uint32_t remote_frame, double remote_advantage, double rtt_ms, std::uint32_t my_frame, double frame_ms);
    /// My advantage over the remote, frames (averaged).
    double localAdvantage() const { return local_; }
    double remoteAdvantage() const { return remote_; }
    /// Frames I should wait now: half the disagreement, when at least one
    /// whole frame; 0 otherwise, and at most `most`.
    double recommendWait(double most = 3.0) const;
    /// For a follower of a reference clock (a client of the host): my lead
    /// over it as I measure it, signed (negative: behind, frames to move on),
    /// 0 within a frame, within ±most.
    double recommendAdjust(double most) const;
    /// I moved my clock by `frames` (positive: waited): my advantage is that
    /// much less from now on (the mean would take its time to see it).
    void acted(double frames) { local_ -= frames; }
    bool heardAny() const { return heard_; }

private:
    double local_ = 0.0, remote_ = 0.0;
    bool heard_ = false;
};

/// Round trips (ms): an exponentially weighted mean, as ENet's own, and the
/// median of the last 15, which a peer's slow turn (a course computed, a
/// page fault) does not move: what the input delay is chosen from.
class RttMeter {
public:
    void sample(double rtt_ms);
    double meanMs() const { return mean_; }
    double medianMs() const;
    bool any() const { return samples_ > 0; }
    std::uint32_t samples() const { return samples_; }

private:
    static constexpr std::size_t kRecent = 15;
    double mean_ = 0.0;
    double recent_[kRecent] = {};
    std::uint32_t samples_ = 0;
};

}  // namespace traction::netplay
