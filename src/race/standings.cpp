#include "traction/race/standings.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "traction/level_driving_line.hpp"
#include "traction/level_ground.hpp"

namespace traction::race {

namespace {

/// x wrapped into [0, length).
double wrap(double x, double length) {
    double r = std::fmod(x, length);
    if (r < 0.0) r += length;
    return r >= length ? 0.0 : r;
}

bool finite(Vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }

/// The track a level gives: its driving line, else its checkpoints' middles.
std::vector<Vec2> levelTrack(const LevelDef& level) {
    if (level.driving_line.points.size() >= 3) return drivingLinePath(level.driving_line, 1.0);
    std::vector<Vec2> out;
    if (level.checkpoints.size() >= 2)
        for (const LevelCheckpoint& c : level.checkpoints) out.push_back((c.a + c.b) * 0.5);
    return out;
}

}  // namespace

Standings::Standings(std::shared_ptr<const LevelDef> level, StandingsConfig config, std::vector<Vec2> track)
    : level_(std::move(level)), config_(config), track_(std::move(track)) {
    if (!level_) throw std::invalid_argument("Standings: no level");
    if (config_.laps < 0) throw std::invalid_argument("Standings: laps must be >= 0");
    if (!(config_.wrong_way_speed_mps >= 0.0 && config_.wrong_way_speed_mps <= 1e3))
        throw std::invalid_argument("Standings: wrong_way_speed_mps must be within [0, 1000] m/s");
    if (!(config_.wrong_way_s >= 0.0 && config_.wrong_way_s <= 60.0))
        throw std::invalid_argument("Standings: wrong_way_s must be within [0, 60] s");
    if (config_.off_track_wheels < 1 || config_.off_track_wheels > 4)
        throw std::invalid_argument("Standings: off_track_wheels must be 1 to 4");
    if (!(config_.mark_m >= 0.1 && config_.mark_m <= 100.0))
        throw std::invalid_argument("Standings: mark_m must be within [0.1, 100] m");
    const bool given = !track_.empty();
    if (!given) track_ = levelTrack(*level_);
    if (given && track_.size() < 3) throw std::invalid_argument("Standings: a track needs at least 3 points");
    for (const Vec2& p : track_)
        if (!finite(p) || std::fabs(p.x) > limits::kWorldExtent || std::fabs(p.y) > limits::kWorldExtent)
            throw std::invalid_argument("Standings: a track point is not finite or outside the world");
    if (track_.size() < 3) {
        track_.clear();
        return;
    }
    auto measure = [&] {
        s_.assign(track_.size(), 0.0);
        length_ = 0.0;
        for (std::size_t i = 0; i < track_.size(); ++i) {
            s_[i] = length_;
            length_ += (track_[(i + 1) % track_.size()] - track_[i]).length();
        }
    };
    measure();
    if (!(length_ > 0.0)) throw std::invalid_argument("Standings: a track of no length");

    // The grid of segments: cells of 10 m, wider on a huge track (at most
    // 512 a side).
    Vec2 lo = track_[0], hi = track_[0];
    for (const Vec2& p : track_) {
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
    }
    cell_m_ = std::max({10.0, (hi.x - lo.x) / 512.0, (hi.y - lo.y) / 512.0});
    grid_origin_ = lo;
    grid_w_ = static_cast<int>((hi.x - lo.x) / cell_m_) + 1;
    grid_h_ = static_cast<int>((hi.y - lo.y) / cell_m_) + 1;
    auto build = [&] {
        grid_.assign(static_cast<std::size_t>(grid_w_) * static_cast<std::size_t>(grid_h_), {});
        for (std::size_t i = 0; i < track_.size(); ++i) {
            const Vec2 a = track_[i], b = track_[(i + 1) % track_.size()];
            const int x0 = static_cast<int>((std::min(a.x, b.x) - lo.x) / cell_m_);
            const int x1 = static_cast<int>((std::max(a.x, b.x) - lo.x) / cell_m_);
            const int y0 = static_cast<int>((std::min(a.y, b.y) - lo.y) / cell_m_);
            const int y1 = static_cast<int>((std::max(a.y, b.y) - lo.y) / cell_m_);
            for (int y = y0; y <= y1; ++y)
                for (int x = x0; x <= x1; ++x)
                    grid_[static_cast<std::size_t>(y) * static_cast<std::size_t>(grid_w_) + static_cast<std::size_t>(x)]
                        .push_back(static_cast<std::uint32_t>(i));
        }
    };
    build();

    // Each checkpoint's way along a lap from the line that completes one
    // (the last checkpoint). A track the other way round the checkpoints
    // goes round them (n − 1) times a lap: it is turned round.
    const auto& cps = level_->checkpoints;
    auto along = [&](const LevelCheckpoint& c) {
        double s = 0.0;
        segmentNear((c.a + c.b) * 0.5, &s, nullptr, nullptr);
        return s;
    };
    if (cps.size() >= 3) {
        double total = 0.0;
        for (std::size_t k = 0; k < cps.size(); ++k)
            total += wrap(along(cps[k]) - along(cps[(k + cps.size() - 1) % cps.size()]), length_);
        if (total > 1.5 * length_) {
            std::reverse(track_.begin(), track_.end());
            measure();
            build();
        }
    }
    if (!cps.empty()) {
        finish_s_ = along(cps.back());
        for (const LevelCheckpoint& c : cps) checkpoint_u_.push_back(wrap(along(c) - finish_s_, length_));
        checkpoint_u_.back() = length_;  // heading for the finish, the lap's end
    }

    // The road: the surfaces under the track, every 2 m.
    const LevelGround ground(*level_);
    for (std::size_t i = 0; i < track_.size(); ++i) {
        const Vec2 a = track_[i], b = track_[(i + 1) % track_.size()];
        const int steps = std::max(1, static_cast<int>((b - a).length() / 2.0));
        for (int k = 0; k < steps; ++k) {
            const GroundSample g = ground.sample(a + (b - a) * (static_cast<double>(k) / steps));
            if (g.surface && std::find(road_.begin(), road_.end(), g.surface->name) == road_.end())
                road_.push_back(g.surface->name);
        }
    }
}

std::size_t Standings::segmentNear(Vec2 p, double* s_out, Vec2* at_out, double* d_out) const {
    double best = 1e300, best_s = 0.0;
    Vec2 best_at = track_[0];
    std::size_t best_i = 0;
    auto test = [&](std::size_t i) {
        const Vec2 a = track_[i], b = track_[(i + 1) % track_.size()];
        const Vec2 ab = b - a;
        const double len2 = ab.x * ab.x + ab.y * ab.y;
        const double t = len2 > 0.0 ? std::clamp(((p - a).x * ab.x + (p - a).y * ab.y) / len2, 0.0, 1.0) : 0.0;
        const Vec2 q = a + ab * t;
        const double d = (p - q).length();
        // Ties go to the lower index: the same answer whatever order the cells come in.
        if (d < best || (d == best && i < best_i)) {
            best = d;
            best_i = i;
            best_at = q;
            best_s = s_[i] + t * std::sqrt(len2);
        }
    };
    const int cx = static_cast<int>(std::floor((p.x - grid_origin_.x) / cell_m_));
    const int cy = static_cast<int>(std::floor((p.y - grid_origin_.y) / cell_m_));
    if (cx < 0 || cy < 0 || cx >= grid_w_ || cy >= grid_h_) {
        for (std::size_t i = 0; i < track_.size(); ++i) test(i);  // off the grid: every segment
    } else {
        // Rings of cells round the point's own, until no nearer segment can be further out.
        const int most = std::max(grid_w_, grid_h_);
        for (int r = 0; r <= most; ++r) {
            for (int y = cy - r; y <= cy + r; ++y)
                for (int x = cx - r; x <= cx + r; ++x) {
                    if (std::max(std::abs(x - cx), std::abs(y - cy)) != r) continue;
                    if (x < 0 || y < 0 || x >= grid_w_ || y >= grid_h_) continue;
                    for (std::uint32_t i : grid_[static_cast<std::size_t>(y) * static_cast<std::size_t>(grid_w_) +
                                                 static_cast<std::size_t>(x)])
                        test(i);
                }
            if (best <= static_cast<double>(r) * cell_m_) break;
        }
    }
    if (s_out) *s_out = wrap(best_s, length_);
    if (at_out) *at_out = best_at;
    if (d_out) *d_out = best;
    return best_i;
}

std::optional<TrackPoint> Standings::nearestOnTrack(Vec2 point) const {
    if (track_.empty() || !finite(point)) return std::nullopt;
    TrackPoint t;
    const std::size_t i = segmentNear(point, &t.s_m, &t.position, &t.distance_m);
    const Vec2 d = track_[(i + 1) % track_.size()] - track_[i];
    t.heading_rad = std::atan2(d.y, d.x);
    return t;
}

double Standings::progressOf(double s, const RaceProgress& race) const {
    if (checkpoint_u_.empty()) return s;
    // The way along this lap from the finish line, put on the side of the
    // line the checkpoints say it is (behind it before the start).
    double u = wrap(s - finish_s_, length_);
    const auto k = static_cast<std::size_t>(race.next_checkpoint) % checkpoint_u_.size();
    const double lo = k == 0 ? 0.0 : checkpoint_u_[k - 1];
    const double hi = checkpoint_u_[k];
    const double centre = 0.5 * (lo + hi);
    if (u - centre > 0.5 * length_) u -= length_;
    else if (centre - u > 0.5 * length_) u += length_;
    return static_cast<double>(race.laps) * length_ + u;
}

bool Standings::onRoad(const SurfaceDef* s) {
    if (!s) return true;  // not sampled yet
    for (const auto& [seen, road] : road_seen_)
        if (seen == s) return road;
    const bool road = std::find(road_.begin(), road_.end(), s->name) != road_.end();
    road_seen_.emplace_back(s, road);
    return road;
}

double Standings::passedAt(const std::vector<Kept::Mark>& marks, double progress_m, double now) const {
    // When the car reached `progress_m`, between the marks either side;
    // `now` when it has not yet. The time as a function of the way along is
    // a cubic Hermite curve through both marks with the slopes their speeds
    // give (1 / speed): a car speeding up from rest covers its first metre
    // in many ticks and the next in few, which a straight line between two
    // marks would put ticks off.
    if (progress_m < 0.0 || marks.empty()) return now;
    const auto k = static_cast<std::size_t>(progress_m / config_.mark_m);
    if (k >= marks.size()) return now;
    const Kept::Mark& a = marks[k];
    if (k + 1 >= marks.size() || progress_m <= a.at_m) return a.tick;  // it was there by then
    const Kept::Mark& b = marks[k + 1];
    const double span = b.tick - a.tick, way = b.at_m - a.at_m;
    if (!(span > 0.0) || !(way > 0.0)) return a.tick;
    const double f = std::clamp((progress_m - a.at_m) / way, 0.0, 1.0);
    // Slopes in ticks across the interval (way / rate), each at most three
    // times its span (a car at rest: a finite slope), so that the curve
    // stays between the two marks' ticks.
    auto slope = [&](double rate) { return rate > 0.0 ? std::min(way / rate, 3.0 * span) : 3.0 * span; };
    const double s0 = slope(a.rate), s1 = slope(b.rate);
    const double f2 = f * f, f3 = f2 * f;
    const double t = (2 * f3 - 3 * f2 + 1) * a.tick + (f3 - 2 * f2 + f) * s0 + (-2 * f3 + 3 * f2) * b.tick + (f3 - f2) * s1;
    return std::clamp(t, a.tick, b.tick);
}

const CarStanding* Standings::car(VehicleId id) const {
    for (const CarStanding& c : cars_)
        if (c.vehicle == id) return &c;
    return nullptr;
}

void Standings::update(const World& world) {
    const std::vector<VehicleId> ids = world.vehicles();
    // Cars added or removed: keep what is known of those still here.
    bool same = ids.size() == cars_.size();
    for (std::size_t i = 0; same && i < ids.size(); ++i) same = cars_[i].vehicle == ids[i];
    if (!same) {
        std::vector<CarStanding> next(ids.size());
        std::vector<Kept> next_kept(ids.size());
        for (std::size_t i = 0; i < ids.size(); ++i) {
            next[i].vehicle = ids[i];
            next_kept[i].vehicle = ids[i];
            for (std::size_t j = 0; j < cars_.size(); ++j)
                if (cars_[j].vehicle == ids[i]) next[i] = cars_[j], next_kept[i] = std::move(kept_[j]);
        }
        cars_ = std::move(next);
        kept_ = std::move(next_kept);
    }
    const std::size_t n = cars_.size();
    order_.resize(n);
    passed_.resize(n);
    to_next_.resize(n);
    const std::uint64_t tick = world.tick();
    const double dt = world.dt();
    // The ring holds the wrong way's window and as many ticks again and 16
    // more: a rollback's ticks played ahead and taken back write over the
    // ring's oldest entries, which must not be the window's.
    const auto wrong_ticks = static_cast<std::uint64_t>(std::max(1.0, std::round(config_.wrong_way_s / dt)));
    const auto ring = static_cast<std::size_t>(2 * wrong_ticks + 16);
    const auto& cps = level_->checkpoints;
    const long per_lap = static_cast<long>(cps.size());
    for (std::size_t i = 0; i < n; ++i) {
        CarStanding& c = cars_[i];
        Kept& kept = kept_[i];
        const RaceProgress& p = world.progress(c.vehicle);
        const VehicleState& st = world.state(c.vehicle);
        order_[i] = i;
        c.next_checkpoint = p.next_checkpoint;
        c.laps = p.laps;
        passed_[i] = static_cast<long>(p.laps) * per_lap + p.next_checkpoint;
        to_next_[i] = 0.0;
        if (!cps.empty()) {
            const LevelCheckpoint& cp = cps[static_cast<std::size_t>(p.next_checkpoint) % cps.size()];
            to_next_[i] = (st.position - (cp.a + cp.b) * 0.5).length();
        }

        // Progress, and the marks it reached (those of ticks from this one
        // on are of a run a restore took back).
        double s = 0.0;
        const std::size_t seg = track_.empty() ? 0 : segmentNear(st.position, &s, nullptr, nullptr);
        c.progress_m = track_.empty() ? 0.0 : progressOf(s, p);
        // Wrong way: back along the track, facing back.
        bool wrong_now = false;
        double along_mps = 0.0;  // the speed along the track, m/s
        if (!track_.empty()) {
            Vec2 along = track_[(seg + 1) % track_.size()] - track_[seg];
            const double len = along.length();
            if (len > 0.0) {
                along = along * (1.0 / len);
                const Vec2 facing{std::cos(st.heading_rad), std::sin(st.heading_rad)};
                along_mps = st.velocity.x * along.x + st.velocity.y * along.y;
                wrong_now = along_mps < -config_.wrong_way_speed_mps && facing.x * along.x + facing.y * along.y < 0.0;
            }
        }
        if (kept.ring.size() != ring) kept.ring.assign(ring, {});
        kept.ring[tick % ring] = {tick + 1, wrong_now, c.progress_m};
        // ... without a break for wrong_way_s.
        c.wrong_way = tick + 1 >= wrong_ticks;
        for (std::uint64_t t = tick + 1 - std::min<std::uint64_t>(tick + 1, wrong_ticks); c.wrong_way && t <= tick; ++t)
            c.wrong_way = kept.ring[t % ring].tick_plus_1 == t + 1 && kept.ring[t % ring].wrong;

        // The marks it reached, when it crossed each between the last tick
        // and this (those of this tick and later are of a run a restore took
        // back: made again).
        const double now_t = static_cast<double>(tick);
        while (!kept.marks.empty() && kept.marks.back().tick > now_t - 1.0) kept.marks.pop_back();
        if (c.progress_m >= 0.0 && !track_.empty()) {
            const Kept::Tick& before = kept.ring[(tick + ring - 1) % ring];
            const bool known = tick > 0 && before.tick_plus_1 == tick;  // this run's last tick
            const double p0 = before.progress_m, p1 = c.progress_m;
            const auto mark = static_cast<std::size_t>(p1 / config_.mark_m);
            for (std::size_t k = kept.marks.size(); k <= mark; ++k) {
                const double at = static_cast<double>(k) * config_.mark_m;
                if (known && p1 > p0 && at > p0) kept.marks.push_back({now_t - 1.0 + (at - p0) / (p1 - p0), p1 - p0, at});
                else kept.marks.push_back({now_t, std::fabs(along_mps) * dt, p1});  // past it when first seen
            }
        }

        // Off track: the wheels on a surface the road is not.
        c.wheels_off = 0;
        for (const TyreState& t : st.tyres)
            if (!onRoad(t.surface)) ++c.wheels_off;
        c.off_track = !road_.empty() && c.wheels_off >= config_.off_track_wheels;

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
        else if (!c.finished) c.finish_tick = tick;
        c.finished = true;
        c.laps = config_.laps;
        passed_[i] = static_cast<long>(config_.laps) * per_lap;
    }
    if (cps.empty()) {
        for (std::size_t i = 0; i < n; ++i) cars_[i].position = static_cast<int>(i) + 1;
    } else {
        std::stable_sort(order_.begin(), order_.end(), [&](std::size_t a, std::size_t b) {
            const CarStanding &x = cars_[a], &y = cars_[b];
            if (x.finished != y.finished) return x.finished;
            if (x.finished) return x.finish_tick < y.finish_tick;
            if (passed_[a] != passed_[b]) return passed_[a] > passed_[b];
            return to_next_[a] < to_next_[b];
        });
        for (std::size_t k = 0; k < n; ++k) cars_[order_[k]].position = static_cast<int>(k) + 1;
    }

    // Gaps: how long ago the car ahead (and the leader) was where this one is.
    const double now = static_cast<double>(tick);
    for (std::size_t k = 0; k < n; ++k) {
        CarStanding& c = cars_[order_[k]];
        c.gap_to_leader_s = c.gap_to_ahead_s = 0.0;
        if (k == 0) continue;
        auto gap = [&](std::size_t other) {
            const CarStanding& o = cars_[other];
            if (c.finished && o.finished) return static_cast<double>(c.finish_tick - o.finish_tick) * dt;
            return std::max(0.0, now - passedAt(kept_[other].marks, c.progress_m, now)) * dt;
        };
        c.gap_to_leader_s = gap(order_[0]);
        c.gap_to_ahead_s = gap(order_[k - 1]);
    }
}

}  // namespace traction::race
