#include "traction/input_tape.hpp"

namespace traction {

void TapeEntry::applyTo(DriverInput& in) const {
    if (throttle) in.throttle = *throttle;
    if (brake) in.brake = *brake;
    if (steer) in.steer = *steer;
    if (handbrake) in.handbrake = *handbrake;
    if (reverse) in.reverse = *reverse;
    in.shift = shift;
}

const DriverInput& TapePlayer::inputAt(std::uint64_t tick) {
    current_.shift = 0;  // a shift request lasts one tick
    while (next_ < tape_.size() && tape_[next_].tick <= tick) {
        tape_[next_].applyTo(current_);
        ++next_;
    }
    return current_;
}

void TapePlayer::seek(std::uint64_t tick) {
    next_ = 0;
    current_ = DriverInput{};
    while (next_ < tape_.size() && tape_[next_].tick < tick) {
        tape_[next_].applyTo(current_);
        ++next_;
    }
    current_.shift = 0;
}

void TapeRecorder::record(std::uint64_t tick, const DriverInput& in) {
    TapeEntry e;
    e.tick = tick;
    if (in.throttle != last_.throttle) e.throttle = in.throttle;
    if (in.brake != last_.brake) e.brake = in.brake;
    if (in.steer != last_.steer) e.steer = in.steer;
    if (in.handbrake != last_.handbrake) e.handbrake = in.handbrake;
    if (in.reverse != last_.reverse) e.reverse = in.reverse;
    e.shift = in.shift;
    if (e.throttle || e.brake || e.steer || e.handbrake || e.reverse || e.shift != 0)
        tape_.push_back(e);
    last_ = in;
    last_.shift = 0;
}

}  // namespace traction
