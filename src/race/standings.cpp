#include "traction/race/standings.hpp"

#include <algorithm>
#include <stdexcept>

namespace traction::race {

Standings::Standings(std::shared_ptr<const LevelDef> level, StandingsConfig config)
    : level_(std::move(level)), config_(config) {
    if (!level_) throw std::invalid_argument("Standings: no level");
    if (config_.laps < 0) throw std::invalid_argument("Standings: laps must be >= 0");
}

void Standings::update(const World& world) {
    const std::vector<VehicleId> ids = world.vehicles();
    // Cars added or removed: keep what is known of those still here.
    bool same = ids.size() == cars_.size();
    for (std::size_t i = 0; same && i < ids.size(); ++i) same = cars_[i].vehicle == ids[i];
    if (!same) {
        std::vector<CarStanding> next(ids.size());
        for (std::size_t i = 0; i < ids.size(); ++i) {
            next[i].vehicle = ids[i];
            for (const CarStanding& c : cars_)
                if (c.vehicle == ids[i]) next[i] = c;
        }
        cars_ = std::move(next);
    }
    const std::size_t n = cars_.size();
    order_.resize(n);
    passed_.resize(n);
    to_next_.resize(n);
    const auto& cps = level_->checkpoints;
    const long per_lap = static_cast<long>(cps.size());
    for (std::size_t i = 0; i < n; ++i) {
        CarStanding& c = cars_[i];
        const RaceProgress& p = world.progress(c.vehicle);
        order_[i] = i;
        c.next_checkpoint = p.next_checkpoint;
        c.laps = p.laps;
        passed_[i] = static_cast<long>(p.laps) * per_lap + p.next_checkpoint;
        to_next_[i] = 0.0;
        if (!cps.empty()) {
            const LevelCheckpoint& cp = cps[static_cast<std::size_t>(p.next_checkpoint) % cps.size()];
            to_next_[i] = (world.state(c.vehicle).position - (cp.a + cp.b) * 0.5).length();
        }
        // A finisher stays where it finished. Its finish is the start of the
        // lap after the race's last (the World's lap_start_tick), so a
        // restore or a rollback needs no history; beyond it, as first seen.
        const bool done = config_.laps > 0 && !cps.empty() && p.laps >= config_.laps;
        if (!done) {
            c.finished = false;
            c.finish_tick = 0;
            continue;
        }
        if (p.laps == config_.laps) c.finish_tick = p.lap_start_tick;
        else if (!c.finished) c.finish_tick = world.tick();
        c.finished = true;
        c.laps = config_.laps;
        passed_[i] = static_cast<long>(config_.laps) * per_lap;
    }
    if (cps.empty()) {
        for (std::size_t i = 0; i < n; ++i) cars_[i].position = static_cast<int>(i) + 1;
        return;
    }
    std::stable_sort(order_.begin(), order_.end(), [&](std::size_t a, std::size_t b) {
        const CarStanding &x = cars_[a], &y = cars_[b];
        if (x.finished != y.finished) return x.finished;
        if (x.finished) return x.finish_tick < y.finish_tick;
        if (passed_[a] != passed_[b]) return passed_[a] > passed_[b];
        return to_next_[a] < to_next_[b];
    });
    for (std::size_t k = 0; k < n; ++k) cars_[order_[k]].position = static_cast<int>(k) + 1;
}

}  // namespace traction::race
