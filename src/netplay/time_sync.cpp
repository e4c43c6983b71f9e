#include "traction/netplay/time_sync.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace traction::netplay {

namespace {
// The weight of a new sample in the advantage and round-trip means: about
// the last 16 messages (GGPO averages its last 40 frames).
constexpr double kWeight = 1.0 / 16.0;
}  // namespace

FrameClock::FrameClock(double speed, double frame_ms)
    : speed_(speed), frame_ms_(frame_ms), start_(std::chrono::steady_clock::now()) {
    if (!(speed >= 0.1 && speed <= 100.0)) throw std::invalid_argument("FrameClock: speed 0.1 to 100");
    if (!(frame_ms > 0.0)) throw std::invalid_argument("FrameClock: a frame must last");
}

double FrameClock::nowMs() const {
    const double wall = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count();
    return wall * speed_;
}

std::uint32_t FrameClock::framesDue() const {
    const double due = first_frame_ + nowMs() / frame_ms_ - waited_frames_;
    return due <= 0.0 ? 0u : static_cast<std::uint32_t>(std::min(due, 4.0e9));
}

void FrameClock::startAt(std::uint32_t frame) {
    first_frame_ = static_cast<double>(frame) - nowMs() / frame_ms_ + waited_frames_;
}

std::uint32_t inputDelayFor(double rtt_ms, double frame_ms, std::uint32_t max_delay) {
    if (!(rtt_ms > 0.0) || !(frame_ms > 0.0)) return 0;
    // Whole frames that hold the one-way time (a twentieth of a frame over
    // is noise, not a frame more).
    const double frames = std::max(0.0, std::ceil(rtt_ms / 2.0 / frame_ms - 0.05));
    return static_cast<std::uint32_t>(std::min<double>(frames, max_delay));
}

void TimeSync::heard(std::uint32_t remote_frame, double remote_advantage, double rtt_ms, std::uint32_t my_frame, double frame_ms) {
    // Where the remote is now: its frame then, and half a round trip since.
    const double remote_now = static_cast<double>(remote_frame) + rtt_ms / 2.0 / frame_ms;
    const double local = static_cast<double>(my_frame) - remote_now;
    if (!heard_) {
        local_ = local;
        remote_ = remote_advantage;
        heard_ = true;
        return;
    }
    local_ += kWeight * (local - local_);
    remote_ += kWeight * (remote_advantage - remote_);
}

double TimeSync::recommendWait(double most) const {
    if (!heard_) return 0.0;
    const double wait = (local_ - remote_) / 2.0;
    if (wait < 1.0) return 0.0;
    return std::min(std::floor(wait), most);
}

double TimeSync::recommendAdjust(double most) const {
    if (!heard_) return 0.0;
    // The follower's own measure of its lead (the reference does not move,
    // so its word on the advantage would only lag behind this one).
    const double lead = local_;
    if (std::abs(lead) < 1.0) return 0.0;
    return std::clamp(std::trunc(lead), -most, most);
}

void RttMeter::sample(double rtt_ms) {
    if (!(rtt_ms >= 0.0) || rtt_ms > 60000.0) return;
    mean_ = samples_ == 0 ? rtt_ms : mean_ + 0.125 * (rtt_ms - mean_);
    recent_[samples_ % kRecent] = rtt_ms;
    ++samples_;
}

double RttMeter::medianMs() const {
    const std::size_t n = std::min<std::size_t>(samples_, kRecent);
    if (n == 0) return 0.0;
    double v[kRecent];
    std::copy(recent_, recent_ + n, v);
    std::nth_element(v, v + n / 2, v + n);
    return v[n / 2];
}

}  // namespace traction::netplay
