#include "race_env.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <map>
#include <random>
#include <stdexcept>
#include <utility>

#include "traction/level_driving_line.hpp"
#include "traction/render/scene.hpp"
#include "traction/speed_plan.hpp"

namespace traction::python {

namespace {

constexpr double kPi = 3.14159265358979323846;

// SplitMix64: the same numbers on every platform (std::uniform_*_distribution
// are not specified bit for bit).
std::uint64_t nextRandom(std::uint64_t& s) {
    std::uint64_t z = (s += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}
// Uniform in [−1, 1).
double symmetric(std::uint64_t& s) {
    return static_cast<double>(nextRandom(s) >> 11) * (2.0 / 9007199254740992.0) - 1.0;
}

// One course per level and vehicle in the process: computeCourse takes 0.1 s.
std::shared_ptr<const RaceCourse> courseFor(const std::shared_ptr<const LevelDef>& level,
                                            const std::shared_ptr<const VehicleDef>& vehicle) {
    static std::mutex mutex;
    static std::map<std::pair<const LevelDef*, const VehicleDef*>,
                    std::pair<std::pair<std::shared_ptr<const LevelDef>, std::shared_ptr<const VehicleDef>>,
                              std::shared_ptr<const RaceCourse>>>
        cache;
    std::lock_guard<std::mutex> lock(mutex);
    auto& entry = cache[{level.get(), vehicle.get()}];
    if (!entry.second) entry = {{level, vehicle}, computeCourse(*level, *vehicle)};
    return entry.second;
}

float clampf(float v, float lo, float hi) { return std::isnan(v) ? 0.0f : std::min(hi, std::max(lo, v)); }

}  // namespace

std::vector<std::string> obsNames(const EnvConfig& c) {
    std::vector<std::string> n = {"speed_mps", "yaw_rate_rad_s", "body_slip_rad", "steer_rad"};
    for (const char* t : {"fl", "fr", "rl", "rr"}) n.push_back(std::string("wheel_speed_mps_") + t);
    for (const char* t : {"fl", "fr", "rl", "rr"}) n.push_back(std::string("mu_") + t);
    for (int i = 0; i < c.num_rays; ++i) n.push_back("ray_m_" + std::to_string(i));
    n.push_back("checkpoint_cos");
    n.push_back("checkpoint_sin");
    n.push_back("checkpoint_distance_m");
    n.push_back("progress_laps");
    return n;
}

RaceEnvCore::RaceEnvCore(EnvConfig config) : config_(std::move(config)) {
    if (!config_.level) throw std::invalid_argument("RaceEnv: no level");
    if (!config_.vehicle) throw std::invalid_argument("RaceEnv: no vehicle");
    if (config_.laps < 1) throw std::invalid_argument("RaceEnv: laps >= 1");
    if (config_.max_steps < 1) throw std::invalid_argument("RaceEnv: max_steps >= 1");
    if (config_.ticks_per_step < 1 || config_.ticks_per_step > 100)
        throw std::invalid_argument("RaceEnv: ticks_per_step within 1..100");
    if (config_.num_rays < 0 || config_.num_rays > 360) throw std::invalid_argument("RaceEnv: num_rays within 0..360");
    if (!(config_.ray_length_m > 0.0 && config_.ray_length_m <= 1000.0))
        throw std::invalid_argument("RaceEnv: ray_length_m within (0, 1000]");
    if (config_.opponents < 0 || static_cast<std::size_t>(config_.opponents) + 1 > config_.level->spawns.size())
        throw std::invalid_argument("RaceEnv: " + std::to_string(config_.opponents) + " opponents, but level " +
                                    config_.level->name + " has " + std::to_string(config_.level->spawns.size()) +
                                    " spawns (one is the agent's)");
    if (config_.level->checkpoints.empty()) throw std::invalid_argument("RaceEnv: the level has no checkpoints");
    if (config_.pixel_size < 8 || config_.pixel_size > 1024) throw std::invalid_argument("RaceEnv: pixel_size within 8..1024");
    if (!(config_.pixel_view_m >= 5.0 && config_.pixel_view_m <= 1000.0))
        throw std::invalid_argument("RaceEnv: pixel_view_m within 5..1000");

    // The lap's path: the driving line, or else the checkpoints' midpoints.
    path_ = drivingLinePath(config_.level->driving_line, 1.0);
    if (path_.size() < 3) {
        path_.clear();
        const auto& cps = config_.level->checkpoints;
        for (std::size_t i = 0; i < cps.size(); ++i) {
            const Vec2 a = (cps[i].a + cps[i].b) * 0.5;
            const Vec2 b = (cps[(i + 1) % cps.size()].a + cps[(i + 1) % cps.size()].b) * 0.5;
            const int n = std::max(1, static_cast<int>(std::ceil((b - a).length())));
            for (int k = 0; k < n; ++k) path_.push_back(a + (b - a) * (static_cast<double>(k) / n));
        }
    }
    // The path may run either way round: it should run the way the
    // checkpoints are crossed (0 → 1).
    path_s_.assign(path_.size(), 0.0);
    for (std::size_t i = 1; i < path_.size(); ++i) path_s_[i] = path_s_[i - 1] + (path_[i] - path_[i - 1]).length();
    path_length_ = path_s_.back() + (path_.front() - path_.back()).length();
    if (config_.level->checkpoints.size() >= 2) {
        auto nearest = [&](Vec2 p) {
            std::size_t best = 0;
            double bd = 1e300;
            for (std::size_t i = 0; i < path_.size(); ++i) {
                const double d = (path_[i] - p).length();
                if (d < bd) bd = d, best = i;
            }
            return path_s_[best];
        };
        const auto& c0 = config_.level->checkpoints[0];
        const auto& c1 = config_.level->checkpoints[1];
        double ds = nearest((c1.a + c1.b) * 0.5) - nearest((c0.a + c0.b) * 0.5);
        if (ds > 0.5 * path_length_) ds -= path_length_;
        if (ds < -0.5 * path_length_) ds += path_length_;
        if (ds < 0.0) {
            std::reverse(path_.begin(), path_.end());
            path_s_.assign(path_.size(), 0.0);
            for (std::size_t i = 1; i < path_.size(); ++i)
                path_s_[i] = path_s_[i - 1] + (path_[i] - path_[i - 1]).length();
        }
    }

    if (config_.opponents > 0) course_ = courseFor(config_.level, config_.vehicle);
    if (config_.pixels) {
        render::SceneOptions o;
        // North up, big enough that the turned picture's corners are inside.
        const int side = static_cast<int>(std::ceil(config_.pixel_size * std::sqrt(2.0))) + 2;
        o.width = o.height = side;
        o.follow_view_height_m = config_.pixel_view_m * side / config_.pixel_size;
        o.hud = false;
        o.skid_marks = false;
        renderer_ = std::make_unique<render::SceneRenderer>(config_.level, o);
    }
    std::random_device rd;
    rng_ = (static_cast<std::uint64_t>(rd()) << 32) ^ rd();
}

RaceEnvCore::~RaceEnvCore() = default;

int RaceEnvCore::obsSize() const {
    return config_.pixels ? config_.pixel_size * config_.pixel_size * 3 : StateLayout::size(config_);
}

void RaceEnvCore::reset(std::optional<std::uint64_t> seed, void* obs) {
    if (seed) rng_ = *seed;
    WorldConfig wc;
    wc.tick_hz = config_.tick_hz;
    world_ = std::make_unique<World>(config_.level, wc);
    Pose start = world_->spawnPose(0);
    if (config_.randomize_start) {
        const Vec2 fwd{std::cos(start.heading_rad), std::sin(start.heading_rad)};
        const Vec2 left{-fwd.y, fwd.x};
        const double along = symmetric(rng_) * config_.start_jitter_m;
        const double side = symmetric(rng_) * config_.start_jitter_m;
        start.position = start.position + fwd * along + left * side;
        start.heading_rad += symmetric(rng_) * config_.start_jitter_rad;
    }
    agent_ = world_->addVehicle(config_.vehicle, start);
    rivals_.clear();
    drivers_.clear();
    for (int i = 0; i < config_.opponents; ++i) {
        rivals_.push_back(world_->addVehicle(config_.vehicle, world_->spawnPose(i + 1)));
        RaceDriverConfig dc;
        dc.seed = nextRandom(rng_);
        dc.skill = 0.5 + 0.5 * (0.5 + 0.5 * symmetric(rng_));
        drivers_.emplace_back(course_, dc);
    }
    std::vector<VehicleId> all = rivals_;
    all.push_back(agent_);
    for (RaceDriver& d : drivers_) d.setRivals(all);

    // Where along the path the car starts: the nearest point of all.
    const Vec2 p = world_->state(agent_).position;
    double bd = 1e300;
    for (std::size_t i = 0; i < path_.size(); ++i) {
        const double d = (path_[i] - p).length();
        if (d < bd) bd = d, path_index_ = i;
    }
    path_last_s_ = trackProgress(p);
    progress_m_ = 0.0;
    episode_reward_ = 0.0;
    steps_ = 0;
    wall_hits_ = 0;
    lap_times_.clear();
    if (renderer_) renderer_->clearSkidMarks();
    observe(obs);
}

double RaceEnvCore::trackProgress(Vec2 p) {
    // The nearest segment within a window round the last one (a car moves a
    // few metres a step; the path's points are 1 m apart).
    const std::size_t n = path_.size();
    constexpr int kWindow = 30;
    double best_d = 1e300, best_s = path_s_[path_index_];
    std::size_t best_i = path_index_;
    for (int k = -kWindow; k <= kWindow; ++k) {
        const long long wrapped = (static_cast<long long>(path_index_) + k) % static_cast<long long>(n);
        const std::size_t i = static_cast<std::size_t>(wrapped < 0 ? wrapped + static_cast<long long>(n) : wrapped);
        const std::size_t j = (i + 1) % n;
        const Vec2 a = path_[i], ab = path_[j] - a;
        const double len2 = dot(ab, ab);
        const double t = len2 > 0.0 ? std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
        const double d = (a + ab * t - p).length();
        if (d < best_d) {
            best_d = d;
            best_i = i;
            best_s = path_s_[i] + t * std::sqrt(len2);
        }
    }
    path_index_ = best_i;
    return best_s;
}

StepResult RaceEnvCore::step(const float* action, void* obs) {
    if (!world_) throw std::logic_error("RaceEnv: step before reset");
    DriverInput in;
    in.steer = clampf(action[0], -1.0f, 1.0f);
    in.throttle = clampf(action[1], 0.0f, 1.0f);
    in.brake = clampf(action[2], 0.0f, 1.0f);
    if (config_.handbrake) in.handbrake = clampf(action[3], 0.0f, 1.0f);
    world_->setInput(agent_, in);
    StepResult r;
    int hits = 0;
    for (int t = 0; t < config_.ticks_per_step; ++t) {
        for (std::size_t i = 0; i < drivers_.size(); ++i) world_->setInput(rivals_[i], drivers_[i].drive(*world_, rivals_[i]));
        const std::uint64_t lap_start = world_->progress(agent_).lap_start_tick;
        world_->step();
        for (const ContactEvent& c : world_->contacts())
            if (c.a.kind == BodyKind::Vehicle && c.a.id == agent_ &&
                (c.b.kind == BodyKind::Wall || c.b.kind == BodyKind::Obstacle))
                ++hits;
        for (const WorldEvent& e : world_->events())
            if (e.vehicle == agent_ && e.kind == WorldEvent::Kind::Lap)
                lap_times_.push_back(static_cast<double>(e.tick - lap_start) * world_->dt());
    }
    const double s = trackProgress(world_->state(agent_).position);
    double ds = s - path_last_s_;
    if (ds > 0.5 * path_length_) ds -= path_length_;
    if (ds < -0.5 * path_length_) ds += path_length_;
    path_last_s_ = s;
    progress_m_ += ds;
    wall_hits_ += hits;
    ++steps_;
    r.reward = config_.progress_weight * ds - config_.time_cost - config_.wall_penalty * hits;
    episode_reward_ += r.reward;
    r.terminated = world_->progress(agent_).laps >= config_.laps || world_->held(agent_);
    r.truncated = !r.terminated && steps_ >= config_.max_steps;
    observe(obs);
    return r;
}

void RaceEnvCore::observe(void* obs) {
    if (config_.pixels) observePixels(static_cast<std::uint8_t*>(obs));
    else observeState(static_cast<float*>(obs));
}

void RaceEnvCore::observeState(float* out) {
    const VehicleState& s = world_->state(agent_);
    const VehicleDef& def = *config_.vehicle;
    out[StateLayout::kSpeed] = static_cast<float>(s.speed_mps);
    out[StateLayout::kYawRate] = static_cast<float>(s.yaw_rate);
    out[StateLayout::kBodySlip] =
        s.speed_mps > 0.5 ? static_cast<float>(std::atan2(s.local_velocity.y, std::abs(s.local_velocity.x))) : 0.0f;
    out[StateLayout::kSteer] = static_cast<float>(s.steer_rad);
    for (int k = 0; k < 4; ++k) {
        const TyreState& t = s.tyres[static_cast<std::size_t>(k)];
        out[StateLayout::kWheelSpeed + k] = static_cast<float>(t.spin_rad_s * def.tyres.radius_m);
        out[StateLayout::kMu + k] = static_cast<float>(t.surface ? t.surface->adhesion : 0.0);
    }
    // Range finders from the body's edge (so they do not see the car itself).
    const double hl = 0.5 * def.body.length_m + 0.05, hw = 0.5 * def.body.width_m + 0.05;
    const int n = config_.num_rays;
    const double fov = config_.ray_fov_deg * kPi / 180.0;
    for (int i = 0; i < n; ++i) {
        const double rel = n == 1 ? 0.0 : -0.5 * fov + fov * i / (fov >= 2.0 * kPi - 1e-9 ? n : n - 1);
        // Rays count from the car's right (−90°) round to its left.
        const double a = s.heading_rad + rel;
        const Vec2 dir{std::cos(a), std::sin(a)};
        const double c = std::abs(std::cos(rel)), sn = std::abs(std::sin(rel));
        const double edge = std::min(c > 1e-9 ? hl / c : 1e300, sn > 1e-9 ? hw / sn : 1e300);
        const Vec2 from = s.position + dir * edge;
        const auto hit = world_->rayCast(from, from + dir * config_.ray_length_m);
        out[StateLayout::kRays + i] = static_cast<float>(hit ? hit->fraction * config_.ray_length_m : config_.ray_length_m);
    }
    const RaceProgress& pr = world_->progress(agent_);
    const auto& cp = config_.level->checkpoints[static_cast<std::size_t>(pr.next_checkpoint)];
    const Vec2 d = (cp.a + cp.b) * 0.5 - s.position;
    const double dist = d.length();
    const double rel = std::atan2(d.y, d.x) - s.heading_rad;
    const int k = StateLayout::checkpoint(config_);
    out[k] = static_cast<float>(std::cos(rel));
    out[k + 1] = static_cast<float>(std::sin(rel));
    out[k + 2] = static_cast<float>(dist);
    out[StateLayout::progress(config_)] = static_cast<float>(progress_m_ / path_length_);
}

void RaceEnvCore::observePixels(std::uint8_t* out) {
    const render::SceneSnapshot scene = render::captureScene(*world_);
    // The agent is the first car (added first): the camera follows it.
    renderer_->draw(scene, render::CameraMode::Follow, 0);
    const render::Canvas& frame = renderer_->frame();
    frame.copyPixels(frame_);
    const int w = frame.width(), h = frame.height();
    const render::View& view = renderer_->view();
    const VehicleState& s = world_->state(agent_);
    const render::PointF c = view.toScreen(s.position);
    // Output pixel (x, y) shows the car-frame point fwd = (half − y − ½)·mpp,
    // right = (x + ½ − half)·mpp; the source frame is north up at ppm.
    const int size = config_.pixel_size;
    const double mpp = config_.pixel_view_m / size;
    const double k = mpp * view.pixels_per_metre;  // source px per output px
    const double ch = std::cos(s.heading_rad), sh = std::sin(s.heading_rad);
    // World offset of an output step: along x (car's right) = (sh, −ch); along y (back) = (−ch, −sh).
    // In source pixels (x right = world +x, y down = world −y):
    const double dxx = sh * k, dxy = ch * k;    // per output x: source (dx, dy)
    const double dyx = -ch * k, dyy = sh * k;   // per output y
    const double half = 0.5 * size;
    const auto* px = reinterpret_cast<const std::uint32_t*>(frame_.data());
    for (int y = 0; y < size; ++y) {
        const double oy = y + 0.5 - half;
        double sx = c.x + (0.5 - half) * dxx + oy * dyx;
        double sy = c.y + (0.5 - half) * dxy + oy * dyy;
        std::uint8_t* row = out + static_cast<std::size_t>(y) * static_cast<std::size_t>(size) * 3;
        for (int x = 0; x < size; ++x, sx += dxx, sy += dxy) {
            const int ix = std::clamp(static_cast<int>(std::floor(sx)), 0, w - 1);
            const int iy = std::clamp(static_cast<int>(std::floor(sy)), 0, h - 1);
            std::uint32_t v;
            std::memcpy(&v, px + static_cast<std::size_t>(iy) * static_cast<std::size_t>(w) + ix, sizeof v);
            row[3 * x] = static_cast<std::uint8_t>(v >> 16);
            row[3 * x + 1] = static_cast<std::uint8_t>(v >> 8);
            row[3 * x + 2] = static_cast<std::uint8_t>(v);
        }
    }
}

// ---- the pool ----------------------------------------------------------------

ThreadPool::ThreadPool(unsigned threads) {
    for (unsigned i = 1; i < std::max(1u, threads); ++i) workers_.emplace_back([this] { work(); });
}

ThreadPool::~ThreadPool() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_ = true;
        stop_flag_ = true;
    }
    wake_.notify_all();
    for (auto& t : workers_) t.join();
}

void ThreadPool::drain() {
    for (std::size_t i; (i = next_++) < n_;) {
        try {
            (*job_)(i);
        } catch (...) {
            std::lock_guard<std::mutex> lock(mutex_);
            if (!error_) error_ = std::current_exception();
        }
    }
}

namespace {
// A step of 64 envs takes a few hundred µs: a thread spins this long for the
// next before it sleeps, since waking a sleeping thread can cost as much.
constexpr auto kSpin = std::chrono::microseconds(300);
}  // namespace

void ThreadPool::work() {
    std::uint64_t seen = 0;
    for (;;) {
        const auto until = std::chrono::steady_clock::now() + kSpin;
        while (generation_.load(std::memory_order_acquire) == seen && !stop_flag_.load(std::memory_order_relaxed) &&
               std::chrono::steady_clock::now() < until) {
        }
        {
            std::unique_lock<std::mutex> lock(mutex_);
            wake_.wait(lock, [&] { return stop_ || generation_.load() != seen; });
            if (stop_) return;
            seen = generation_.load();
            ++busy_;
        }
        drain();
        bool last;
        {
            std::lock_guard<std::mutex> lock(mutex_);
            last = --busy_ == 0;
        }
        if (last) done_.notify_all();
    }
}

void ThreadPool::run(std::size_t n, const std::function<void(std::size_t)>& f) {
    if (workers_.empty() || n <= 1) {
        for (std::size_t i = 0; i < n; ++i) f(i);
        return;
    }
    {
        std::lock_guard<std::mutex> lock(mutex_);
        job_ = &f;
        n_ = n;
        next_ = 0;
        generation_.fetch_add(1, std::memory_order_release);
    }
    wake_.notify_all();
    drain();
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [&] { return busy_ == 0 && next_ >= n_; });
    if (error_) {
        std::exception_ptr e = error_;
        error_ = nullptr;
        std::rethrow_exception(e);
    }
}

// ---- the vector env ------------------------------------------------------------

VectorEnvCore::VectorEnvCore(int num_envs, const EnvConfig& config, unsigned threads) : pool_(threads) {
    if (num_envs < 1 || num_envs > 100000) throw std::invalid_argument("VectorRaceEnv: num_envs within 1..100000");
    for (int i = 0; i < num_envs; ++i) envs_.push_back(std::make_unique<RaceEnvCore>(config));
    obs_bytes_ = static_cast<std::size_t>(envs_[0]->obsSize()) * (config.pixels ? 1 : sizeof(float));
}

void VectorEnvCore::reset(std::optional<std::uint64_t> seed, std::uint8_t* obs) {
    pool_.run(envs_.size(), [&](std::size_t i) {
        std::optional<std::uint64_t> s;
        if (seed) s = *seed + i;
        envs_[i]->reset(s, obs + i * obs_bytes_);
    });
}

void VectorEnvCore::step(const float* actions, std::uint8_t* obs, double* rewards, bool* terminated, bool* truncated,
                         std::uint8_t* final_obs) {
    const std::size_t na = static_cast<std::size_t>(envs_[0]->actionSize());
    pool_.run(envs_.size(), [&](std::size_t i) {
        const StepResult r = envs_[i]->step(actions + i * na, obs + i * obs_bytes_);
        rewards[i] = r.reward;
        terminated[i] = r.terminated;
        truncated[i] = r.truncated;
        if (r.terminated || r.truncated) {
            std::memcpy(final_obs + i * obs_bytes_, obs + i * obs_bytes_, obs_bytes_);
            envs_[i]->reset(std::nullopt, obs + i * obs_bytes_);
        }
    });
}

}  // namespace traction::python
