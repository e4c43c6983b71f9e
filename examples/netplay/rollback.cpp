#include "rollback.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>

namespace netplay {

RollbackSession::RollbackSession(traction::World& world, int local_player, std::uint32_t max_prediction)
    : world_(world), cars_(world.vehicles()), local_(local_player), max_prediction_(max_prediction),
      inputs_(cars_.size()), real_(cars_.size()), known_(cars_.size(), 0) {
    snapshots_[frame()] = world_.saveState();
}

std::uint32_t RollbackSession::confirmed() const { return *std::min_element(known_.begin(), known_.end()); }

std::uint32_t RollbackSession::finalFrames() const {
    // A frame played with a wrong input is not final until replayed.
    return std::min({confirmed(), frame(), wrong_from_});
}

const WireInput& RollbackSession::input(int player, std::uint32_t f) const { return inputs_[static_cast<std::size_t>(player)][f]; }

void RollbackSession::addInput(int player, std::uint32_t f, const WireInput& in) {
    const auto p = static_cast<std::size_t>(player);
    auto& ins = inputs_[p];
    auto& real = real_[p];
    if (f >= ins.size()) {
        ins.resize(f + 1);
        real.resize(f + 1, false);
    }
    if (real[f]) return;
    // Played already with a prediction that turned out wrong: roll back to it.
    if (f < frame() && ins[f] != in) {
        ++stats_.mispredicted;
        wrong_from_ = std::min(wrong_from_, f);
    }
    ins[f] = in;
    real[f] = true;
    while (known_[p] < real.size() && real[known_[p]]) ++known_[p];
}

WireInput RollbackSession::used(int player, std::uint32_t f) const {
    const auto p = static_cast<std::size_t>(player);
    if (f < real_[p].size() && real_[p][f]) return inputs_[p][f];
    // The prediction: the last input known without a gap (neutral before any).
    return known_[p] > 0 ? inputs_[p][known_[p] - 1] : WireInput{};
}

void RollbackSession::play(std::uint32_t f) {
    for (std::size_t p = 0; p < cars_.size(); ++p) {
        const int player = static_cast<int>(p);
        const WireInput in = used(player, f);
        if (f >= inputs_[p].size()) {
            inputs_[p].resize(f + 1);
            real_[p].resize(f + 1, false);
        }
        inputs_[p][f] = in;  // what this play used: what a real input is compared with
        world_.setInput(cars_[p], expand(in));
    }
    if (before_step_) before_step_(world_, f);
    world_.step();
    snapshots_[f + 1] = world_.saveState();
    if (hashes_.size() <= f) hashes_.resize(f + 1);
    hashes_[f] = world_.stateHash();
}

void RollbackSession::rollbackIfNeeded() {
    if (wrong_from_ >= frame()) {
        wrong_from_ = UINT32_MAX;
        return;
    }
    const auto start = std::chrono::steady_clock::now();
    const std::uint32_t now = frame(), from = wrong_from_;
    const auto snap = snapshots_.find(from);
    if (snap == snapshots_.end()) throw std::logic_error("rollback: no snapshot of that tick (the barrier should keep it)");
    world_.restoreState(snap->second);
    for (std::uint32_t f = from; f < now; ++f) play(f);
    wrong_from_ = UINT32_MAX;
    const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
    ++stats_.rollbacks;
    stats_.max_depth = std::max<std::uint64_t>(stats_.max_depth, now - from);
    stats_.resimulated += now - from;
    stats_.rollback_us_total += us;
    stats_.rollback_us_max = std::max(stats_.rollback_us_max, us);
}

void RollbackSession::advance() {
    const std::uint32_t f = frame();
    for (std::size_t p = 0; p < cars_.size(); ++p)
        if (static_cast<int>(p) != local_ && !(f < real_[p].size() && real_[p][f])) {
            ++stats_.predicted_frames;
            break;
        }
    ++stats_.frames_played;
    play(f);
}

std::vector<std::uint8_t> RollbackSession::stateBytesAt(std::uint32_t tick) {
    const auto snap = snapshots_.find(tick);
    if (snap == snapshots_.end()) throw std::logic_error("no snapshot of that tick");
    if (tick == frame()) return world_.saveStateBytes();
    // Restoring and coming back is neutral (neutral_saves): the run goes on as before.
    const traction::WorldSnapshot now = world_.saveState();
    world_.restoreState(snap->second);
    std::vector<std::uint8_t> bytes = world_.saveStateBytes();
    world_.restoreState(now);
    return bytes;
}

void RollbackSession::forgetBefore(std::uint32_t tick) {
    snapshots_.erase(snapshots_.begin(), snapshots_.lower_bound(std::min(tick, frame())));
}

}  // namespace netplay
