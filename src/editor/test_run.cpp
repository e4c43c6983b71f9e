#include "test_run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "traction/racing_line.hpp"
#include "traction/speed_plan.hpp"

namespace traction::editor {

namespace {

// The worker publishes its progress every this many ticks (the window reads
// it once a frame: a few times a frame at most is plenty).
constexpr std::uint64_t kPublishTicks = 6;

float lerpAngle(float a, float b, float u) {
    float d = b - a;
    constexpr float kTwoPi = 6.28318530718f;
    while (d > kTwoPi / 2) d -= kTwoPi;
    while (d < -kTwoPi / 2) d += kTwoPi;
    return a + d * u;
}

}  // namespace

RaceFrames::Pose RaceFrames::at(int car, double t) const {
    const std::size_t n = frames();
    if (n == 0 || car < 0 || car >= cars) return {};
    const double f = std::clamp(t / (every_ticks * dt), 0.0, static_cast<double>(n - 1));
    const auto k = static_cast<std::size_t>(f);
    const std::size_t k1 = std::min(k + 1, n - 1);
    const auto u = static_cast<float>(f - static_cast<double>(k));
    const Pose& a = poses[k * static_cast<std::size_t>(cars) + static_cast<std::size_t>(car)];
    const Pose& b = poses[k1 * static_cast<std::size_t>(cars) + static_cast<std::size_t>(car)];
    return {a.x + (b.x - a.x) * u, a.y + (b.y - a.y) * u, lerpAngle(a.heading, b.heading, u)};
}

TestRun::TestRun(TestRunRequest request) : request_(std::move(request)) {
    frames_.cars = request_.config.cars;
    frames_.dt = 1.0 / request_.config.tick_hz;
    worker_ = std::thread([this] { work(); });
}

TestRun::~TestRun() {
    cancel_ = true;
    if (worker_.joinable()) worker_.join();
}

TestRunProgress TestRun::progress() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return progress_;
}

void TestRun::framesSince(std::size_t from_frame, RaceFrames& into) const {
    std::lock_guard<std::mutex> lock(mutex_);
    into.cars = frames_.cars;
    into.every_ticks = frames_.every_ticks;
    into.dt = frames_.dt;
    const std::size_t from = std::min(from_frame, frames_.frames()) * static_cast<std::size_t>(std::max(frames_.cars, 0));
    into.poses.insert(into.poses.end(), frames_.poses.begin() + static_cast<std::ptrdiff_t>(from), frames_.poses.end());
}

TestRunOutcome TestRun::take() {
    if (worker_.joinable()) worker_.join();
    return std::move(outcome_);
}

void TestRun::work() {
    TestRunOutcome& out = outcome_;
    try {
        try {
            out.course = computeCourse(*request_.level, *request_.vehicle);
        } catch (const RacingLineError& e) {
            out.error = std::string("the level gives no racing line: ") + e.what();
            done_ = true;
            return;
        }
        {
            std::lock_guard<std::mutex> lock(mutex_);
            progress_.course_ready = true;
        }
        RaceConfig cfg = request_.config;
        const int laps = std::max(cfg.laps, 1);
        const int checkpoints = static_cast<int>(request_.level->checkpoints.size());
        std::vector<RaceFrames::Pose> frame;
        cfg.after_tick = [&](World& w) {
            const std::vector<VehicleId> ids = w.vehicles();
            if (out.traces.size() < ids.size()) out.traces.resize(ids.size());
            for (std::size_t k = 0; k < ids.size(); ++k) addSample(out.traces[k], lapSample(w.state(ids[k]), w.input(ids[k])));
            const std::uint64_t tick = w.tick();
            const bool record = tick % static_cast<std::uint64_t>(frames_.every_ticks) == 0;
            if (record) {
                frame.clear();
                for (VehicleId id : ids) {
                    const VehicleState& s = w.state(id);
                    frame.push_back({static_cast<float>(s.position.x), static_cast<float>(s.position.y),
                                     static_cast<float>(s.heading_rad)});
                }
            }
            const bool publish = tick % kPublishTicks == 0;
            TestRunProgress p;
            if (publish) {
                long long passed = 0;
                for (VehicleId id : ids) {
                    const RaceProgress& rp = w.progress(id);
                    passed += std::min<long long>(static_cast<long long>(rp.laps) * checkpoints + rp.next_checkpoint,
                                                  static_cast<long long>(laps) * checkpoints);
                    p.finished += rp.laps >= laps;
                    p.leader_lap = std::max(p.leader_lap, std::min(rp.laps + 1, laps));
                }
                const long long all = static_cast<long long>(laps) * checkpoints * static_cast<long long>(ids.size());
                p.fraction = all > 0 ? static_cast<double>(passed) / static_cast<double>(all) : 0.0;
                p.race_s = static_cast<double>(tick) * w.dt();
                p.course_ready = true;
            }
            if (record || publish) {
                std::lock_guard<std::mutex> lock(mutex_);
                if (record) frames_.poses.insert(frames_.poses.end(), frame.begin(), frame.end());
                if (publish) progress_ = p;
            }
        };
        Race race("level.json", request_.level, request_.vehicle_ref, request_.vehicle, cfg, out.course);
        // Tick 0 first, so the animation starts on the grid.
        {
            std::lock_guard<std::mutex> lock(mutex_);
            for (VehicleId id : race.world().vehicles()) {
                const VehicleState& s = race.world().state(id);
                frames_.poses.push_back({static_cast<float>(s.position.x), static_cast<float>(s.position.y),
                                         static_cast<float>(s.heading_rad)});
            }
        }
        while (!race.over()) {
            if (cancel_) {
                out.cancelled = true;
                break;
            }
            race.step();
        }
        out.result = race.result();
        {
            std::lock_guard<std::mutex> lock(mutex_);
            progress_.fraction = out.cancelled ? progress_.fraction : 1.0;
            progress_.race_s = static_cast<double>(race.tick()) / cfg.tick_hz;
        }
    } catch (const std::exception& e) {
        out.error = e.what();
    }
    done_ = true;
}

std::string raceSummary(const RaceResult& r, const std::string& vehicle, int cars, int laps) {
    int finished = 0, walls = 0, contacts = 0;
    double stuck = 0.0;
    const RaceCarResult* out = nullptr;  // the first car (in the order) that did not finish
    for (int k : r.order) {
        const RaceCarResult& c = r.cars[static_cast<std::size_t>(k)];
        finished += c.finished;
        if (!c.finished && !out) out = &c;
    }
    for (const RaceCarResult& c : r.cars) {
        walls += c.wall_contacts;
        contacts += c.car_contacts;
        stuck = std::max(stuck, c.stuck_s);
    }
    char buf[400];
    std::string msg;
    std::snprintf(buf, sizeof buf, "AI race of %d %s, %d lap(s): %d of %d finished; ", cars, vehicle.c_str(), laps,
                  finished, cars);
    msg = buf;
    if (finished > 0) {
        // Finishers come first in the order, by their finish.
        const RaceCarResult& first = r.cars[static_cast<std::size_t>(r.order.front())];
        const RaceCarResult& last = r.cars[static_cast<std::size_t>(r.order[static_cast<std::size_t>(finished - 1)])];
        if (finished > 1)
            std::snprintf(buf, sizeof buf, "winner car %d in %.2f s, last finisher car %d +%.2f s; ", first.car + 1,
                          first.total_s, last.car + 1, last.total_s - first.total_s);
        else
            std::snprintf(buf, sizeof buf, "winner car %d in %.2f s; ", first.car + 1, first.total_s);
    } else {
        const RaceCarResult& lead = r.cars[static_cast<std::size_t>(r.order.front())];
        std::snprintf(buf, sizeof buf, "no winner after %.2f s, the leader car %d with %d of %d laps done; ",
                      static_cast<double>(r.ticks) * (r.replay.tick_hz > 0 ? 1.0 / r.replay.tick_hz : 1.0 / 60.0),
                      lead.car + 1, lead.laps, laps);
    }
    msg += buf;
    // Car contacts are counted by both cars of a pair.
    std::snprintf(buf, sizeof buf, "%d wall and %d car contact(s); most stuck %.1f s", walls, contacts / 2, stuck);
    msg += buf;
    if (out) msg += "; car " + std::to_string(out->car + 1) + " did not finish: " + out->why_not;
    return msg;
}

std::string runProgressText(const TestRunProgress& p, bool lap_only, int cars, int laps) {
    char buf[160];
    if (!p.course_ready) return "computing the racing line";
    if (lap_only)
        std::snprintf(buf, sizeof buf, "%.0f %% of the lap, %.1f s", p.fraction * 100.0, p.race_s);
    else
        std::snprintf(buf, sizeof buf, "%.0f %%, %.1f s, lap %d of %d, %d of %d finished", p.fraction * 100.0, p.race_s,
                      std::max(p.leader_lap, 1), laps, p.finished, cars);
    return buf;
}

}  // namespace traction::editor
