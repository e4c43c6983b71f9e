#include "link.hpp"

#include <algorithm>
#include <cmath>

namespace netplay {

LinkModel::LinkModel(LinkConfig config, std::uint64_t seed) : config_(config), state_(seed) {
    min_delay_ = static_cast<std::uint32_t>(std::max(0.0, std::ceil((config_.delay_ms - config_.jitter_ms) / config_.frame_ms)));
}

double LinkModel::uniform() {
    // splitmix64: small, seedable, the same numbers on every platform.
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) * 0x1.0p-53;
}

std::uint32_t LinkModel::fate(std::uint32_t send_frame) {
    ++sent_;
    // Both draws are made for every packet, so one fate never shifts the next.
    const double lose = uniform(), jitter = (2.0 * uniform() - 1.0) * config_.jitter_ms;
    if (lose < config_.loss) {
        ++lost_;
        return kLost;
    }
    const double arrive_ms = send_frame * config_.frame_ms + config_.delay_ms + jitter;
    const auto frame = static_cast<std::uint32_t>(std::ceil(arrive_ms / config_.frame_ms - 1e-9));
    return std::max(frame, send_frame + min_delay_);
}

void LinkInbox::arrived(const Header& h, std::vector<std::uint8_t> payload) {
    if (h.send_frame >= seen_.size()) seen_.resize(h.send_frame + 1, false);
    if (seen_[h.send_frame]) return;  // a duplicate
    seen_[h.send_frame] = true;
    while (clock_ < seen_.size() && seen_[clock_]) ++clock_;
    if (h.deliver_frame != kLost) pending_.emplace(std::make_pair(h.deliver_frame, h.send_frame), std::move(payload));
}

std::vector<std::vector<std::uint8_t>> LinkInbox::due(std::uint32_t frame) {
    std::vector<std::vector<std::uint8_t>> out;
    while (!pending_.empty() && pending_.begin()->first.first <= frame) {
        out.push_back(std::move(pending_.begin()->second));
        pending_.erase(pending_.begin());
    }
    return out;
}

void HeldLink::send(std::uint32_t frame, std::vector<std::uint8_t> datagram) {
    const std::uint32_t at = model_.fate(frame);
    if (at != kLost) queue_.emplace(at, std::move(datagram));
}

std::vector<std::vector<std::uint8_t>> HeldLink::due(std::uint32_t frame) {
    std::vector<std::vector<std::uint8_t>> out;
    while (!queue_.empty() && queue_.begin()->first <= frame) {
        out.push_back(std::move(queue_.begin()->second));
        queue_.erase(queue_.begin());
    }
    return out;
}

}  // namespace netplay
