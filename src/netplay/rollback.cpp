#include "traction/netplay/rollback.hpp"

#include <algorithm>
#include <stdexcept>

namespace traction::netplay {

RollbackSession::RollbackSession(NetGame& game, int seats, std::uint32_t max_prediction, std::size_t slots)
    : game_(game), seats_(seats), max_prediction_(max_prediction), slots_(slots), start_(game.tick()),
      inputs_(static_cast<std::size_t>(seats), std::vector<Cell>(kInputWindow)), from_(static_cast<std::size_t>(seats), kNever),
      until_(static_cast<std::size_t>(seats), kNever), real_next_(static_cast<std::size_t>(seats), kNever),
      slot_tick_(slots, kNever), hashes_(kHashWindow, 0), hash_frame_(kHashWindow, kNever) {
    if (seats < 1 || seats > kMaxSeats) throw std::invalid_argument("RollbackSession: 1 to 8 seats");
    if (max_prediction < 1 || slots < max_prediction + 2)
        throw std::invalid_argument("RollbackSession: slots must be at least the prediction barrier + 2");
    for (int s = 0; s < seats; ++s)
        if (game.needsInput(s)) from_[static_cast<std::size_t>(s)] = real_next_[static_cast<std::size_t>(s)] = start_;
    frame_input_.seats.resize(static_cast<std::size_t>(seats));
    frame_input_.events.reserve(kMaxEvents);
    events_.reserve(kMaxEvents);
    game_.save(start_ % slots_);
    slot_tick_[start_ % slots_] = start_;
    confirmed_ = start_;
    refreshConfirmed();
}

bool RollbackSession::needs(int seat, std::uint32_t f) const {
    if (seat < 0 || seat >= seats_) return false;
    const auto s = static_cast<std::size_t>(seat);
    return from_[s] != kNever && f >= from_[s] && f < until_[s];
}

std::uint32_t RollbackSession::known(int seat) const {
    const auto s = static_cast<std::size_t>(seat);
    if (from_[s] == kNever || real_next_[s] >= until_[s]) return kNever;
    return real_next_[s];
}

void RollbackSession::refreshConfirmed() {
    std::uint32_t c = kNever;
    for (int s = 0; s < seats_; ++s) c = std::min(c, known(s));
    // With every seat a bot's, nothing waits for inputs: the frames played are all there is.
    if (c == kNever) c = std::max(confirmed_, frame());
    // An event announced but not here may be for any frame after those
    // confirmed so far: confirm nothing more until it comes.
    if (events_announced_ > eventsKnown()) c = std::min(c, confirmed_);
    confirmed_ = std::max(confirmed_, c);
}

RollbackSession::Take RollbackSession::addInput(int seat, std::uint32_t f, const WireInput& in) {
    if (seat < 0 || seat >= seats_) return Take::Refused;
    if (!needs(seat, f)) return f < frame() && f >= start_ ? Take::Duplicate : Take::Refused;
    const auto s = static_cast<std::size_t>(seat);
    if (f < real_next_[s]) return Take::Duplicate;
    if (f >= confirmed_ + static_cast<std::uint64_t>(kInputWindow) - 1) return Take::Refused;
    Cell& c = cell(seat, f);
    if (c.frame == f && c.has_real) return Take::Duplicate;
    if (c.frame != f) {
        // A frame not played yet (or this cell's older frame, long confirmed).
        c.frame = f;
        c.used = in;
        c.has_real = false;
        if (f < frame()) throw std::logic_error("RollbackSession: a played frame left the window");
    } else if (f < frame() && c.used != in) {
        ++stats_.mispredicted;
        wrong_from_ = std::min(wrong_from_, f);
    }
    c.real = in;
    c.has_real = true;
    while (real_next_[s] < until_[s]) {
        const Cell& n = cell(seat, real_next_[s]);
        if (n.frame != real_next_[s] || !n.has_real) break;
        ++real_next_[s];
    }
    refreshConfirmed();
    return Take::Taken;
}

RollbackSession::Take RollbackSession::addEvent(const SeatEvent& e) {
    if (e.index < eventsKnown()) return Take::Duplicate;
    if (e.index != eventsKnown() || events_.size() >= kMaxEvents || e.seat >= seats_) return Take::Refused;
    if (e.frame < start_) {
        // Already in the state this session started from (a late joiner's list).
        events_.push_back(e);
        refreshConfirmed();
        return Take::Taken;
    }
    if (e.frame < confirmed_) return Take::Refused;
    const auto s = static_cast<std::size_t>(e.seat);
    if (e.type == SeatEvent::Type::ToBot) {
        if (from_[s] == kNever || until_[s] != kNever || e.frame < from_[s]) return Take::Refused;
        until_[s] = e.frame;
    } else {
        if (from_[s] != kNever) return Take::Refused;  // the seat has its car already
        if (e.type == SeatEvent::Type::AddPlayer) from_[s] = real_next_[s] = e.frame;
    }
    events_.push_back(e);
    if (e.frame < frame()) wrong_from_ = std::min(wrong_from_, e.frame);
    refreshConfirmed();
    return Take::Taken;
}

void RollbackSession::setEventsAnnounced(std::uint32_t n) {
    events_announced_ = std::max(events_announced_, std::min<std::uint32_t>(n, kMaxEvents));
    refreshConfirmed();
}

WireInput RollbackSession::predicted(int seat, std::uint32_t f) const {
    const auto s = static_cast<std::size_t>(seat);
    const std::uint32_t k = real_next_[s];
    if (k > from_[s] && k - 1 < f) {
        const Cell& last = cell(seat, k - 1);
        if (last.frame == k - 1 && last.has_real) return last.real;
    }
    return WireInput{};
}

WireInput RollbackSession::input(int seat, std::uint32_t f) const {
    if (!needs(seat, f)) return WireInput{};
    const Cell& c = cell(seat, f);
    return c.frame == f && c.has_real ? c.real : WireInput{};
}

bool RollbackSession::hasInput(int seat, std::uint32_t f) const {
    if (!needs(seat, f)) return false;
    const Cell& c = cell(seat, f);
    return c.frame == f && c.has_real;
}

void RollbackSession::play(std::uint32_t f) {
    for (int s = 0; s < seats_; ++s) {
        WireInput v{};
        if (needs(s, f)) {
            Cell& c = cell(s, f);
            if (c.frame != f) {
                c.frame = f;
                c.has_real = false;
            }
            v = c.has_real ? c.real : predicted(s, f);
            c.used = v;
        }
        frame_input_.seats[static_cast<std::size_t>(s)] = v;
    }
    frame_input_.events.clear();
    for (const SeatEvent& e : events_)
        if (e.frame == f) frame_input_.events.push_back(e);
    game_.step(frame_input_);
    const std::size_t slot = (f + 1) % slots_;
    game_.save(slot);
    slot_tick_[slot] = f + 1;
    hashes_[f % kHashWindow] = game_.hash();
    hash_frame_[f % kHashWindow] = f;
}

void RollbackSession::rollbackIfNeeded() {
    const std::uint32_t now = frame();
    if (wrong_from_ >= now) {
        wrong_from_ = kNever;
        return;
    }
    const std::uint32_t from = wrong_from_;
    if (slot_tick_[from % slots_] != from) throw std::logic_error("RollbackSession: no slot of the tick to roll back to");
    game_.restore(from % slots_);
    for (std::uint32_t f = from; f < now; ++f) play(f);
    wrong_from_ = kNever;
    ++stats_.rollbacks;
    stats_.max_depth = std::max<std::uint64_t>(stats_.max_depth, now - from);
    stats_.resimulated += now - from;
}

void RollbackSession::advance() {
    const std::uint32_t f = frame();
    for (int s = 0; s < seats_; ++s)
        if (needs(s, f)) {
            const Cell& c = cell(s, f);
            if (!(c.frame == f && c.has_real)) {
                ++stats_.predicted_frames;
                break;
            }
        }
    ++stats_.frames_played;
    play(f);
    refreshConfirmed();
}

std::uint32_t RollbackSession::finalFrames() const { return std::min({confirmed_, frame(), wrong_from_}); }

bool RollbackSession::hasHash(std::uint32_t f) const { return hash_frame_[f % kHashWindow] == f && f < frame(); }

std::uint64_t RollbackSession::hash(std::uint32_t f) const { return hasHash(f) ? hashes_[f % kHashWindow] : 0; }

bool RollbackSession::hasSlot(std::uint32_t tick) const { return slot_tick_[tick % slots_] == tick && tick <= frame(); }

std::vector<std::uint8_t> RollbackSession::stateBytesAt(std::uint32_t tick) {
    const std::uint32_t now = frame();
    if (tick == now) return game_.saveBytes();
    if (!hasSlot(tick) || !hasSlot(now)) throw std::logic_error("RollbackSession: no slot of that tick");
    game_.restore(tick % slots_);
    std::vector<std::uint8_t> bytes = game_.saveBytes();
    game_.restore(now % slots_);  // neutral saves: the run goes on as before
    return bytes;
}

}  // namespace traction::netplay
