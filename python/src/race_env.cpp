#include "race_env.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <random>
#include <stdexcept>
#include <tuple>
#include <utility>

#include "traction/level_driving_line.hpp"
#include "traction/level_ground.hpp"
#include "traction/render/scene.hpp"
#include "traction/speed_plan.hpp"

namespace traction::python {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kReverseBelowMps = 0.5;  // braking slower than this engages reverse
constexpr double kStuckMetres = 2.0;      // less than this along the lap in stuck_seconds: stuck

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
// Uniform in [0, 1).
double unit(std::uint64_t& s) { return 0.5 * (symmetric(s) + 1.0); }

// One course per fixed level and vehicle in the process: computeCourse takes
// 0.1–0.3 s. Generated levels are not cached (each is used for an episode).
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

// A value into [lo, hi]; NaN to 0 clamped (the state went bad: held by the World).
float clip(double v, float lo, float hi) {
    if (std::isnan(v)) return std::min(hi, std::max(lo, 0.0f));
    return static_cast<float>(std::min<double>(hi, std::max<double>(lo, v)));
}

void require(bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("RaceEnv: " + what);
}
bool within(double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; }

// The agent white, the opponents orange: apart in grayscale from every
// built-in surface, the walls (92) and each other (255, 177; asphalt 65,
// grass 119, dirt 122, gravel 161, ice 205, snow 239).
const Rgb kAgentColor{255, 255, 255};
const Rgb kOpponentColor{250, 170, 20};

double curvature3(Vec2 a, Vec2 b, Vec2 c) {
    const double ab = (b - a).length(), bc = (c - b).length(), ca = (a - c).length();
    const double den = ab * bc * ca;
    return den > 0.0 ? 2.0 * cross(b - a, c - b) / den : 0.0;
}

// The lap's path: the driving line, or else the checkpoints' midpoints, `step` m apart.
std::vector<Vec2> lapPath(const LevelDef& level, double step) {
    std::vector<Vec2> path = drivingLinePath(level.driving_line, step);
    if (path.size() >= 3) return path;
    path.clear();
    const auto& cps = level.checkpoints;
    for (std::size_t i = 0; i < cps.size(); ++i) {
        const Vec2 a = (cps[i].a + cps[i].b) * 0.5;
        const Vec2 b = (cps[(i + 1) % cps.size()].a + cps[(i + 1) % cps.size()].b) * 0.5;
        const int n = std::max(1, static_cast<int>(std::ceil((b - a).length() / step)));
        for (int k = 0; k < n; ++k) path.push_back(a + (b - a) * (static_cast<double>(k) / n));
    }
    return path;
}

}  // namespace

void checkConfig(const EnvConfig& c) {
    require(c.vehicle != nullptr, "no vehicle");
    require(c.random_level || c.level != nullptr, "no level");
    require(c.track_length_m == 0.0 || within(c.track_length_m, kMinGeneratedLength, kMaxGeneratedLength),
            "track_length_m 0 (the style's) or within 400..5000 m");
    require(c.laps >= 1 && c.laps <= 1000, "laps within 1..1000");
    require(c.max_steps >= 0 && c.max_steps <= 1000000000, "max_steps within 0..1e9 (0: from the pace)");
    require(within(c.max_seconds, 0.0, 1e7), "max_seconds within 0..1e7 s (0: from the pace)");
    require(within(c.stuck_seconds, 0.0, 1e6), "stuck_seconds within 0..1e6 s (0: never)");
    require(c.opponents >= 0 && c.opponents <= 255, "opponents within 0..255");
    require(within(c.opponent_skill_lo, 0.0, 1.0) && within(c.opponent_skill_hi, c.opponent_skill_lo, 1.0),
            "opponent_skill within 0..1 (lo <= hi)");
    require(c.ticks_per_step >= 1 && c.ticks_per_step <= 100, "ticks_per_step within 1..100");
    require(within(c.tick_hz, 30.0, 2000.0), "tick_hz within 30..2000");
    require(c.num_rays >= 0 && c.num_rays <= 360, "num_rays within 0..360");
    require(within(c.ray_fov_deg, 0.0, 360.0), "ray_fov_deg within 0..360");
    require(within(c.ray_length_m, 1e-3, 1000.0), "ray_length_m within (0, 1000]");
    require(within(c.start_jitter_m, 0.0, 50.0), "start_jitter_m within 0..50");
    require(within(c.start_jitter_rad, 0.0, kPi), "start_jitter_rad within 0..pi");
    require(within(c.progress_weight, -1e6, 1e6), "progress_weight finite, |x| <= 1e6");
    require(within(c.time_cost, -1e6, 1e6), "time_cost finite, |x| <= 1e6");
    require(within(c.wall_penalty, -1e6, 1e6), "wall_penalty finite, |x| <= 1e6");
    for (const auto& [name, v] : {std::pair<const char*, double>{"randomize_grip", c.randomize_grip},
                                  {"randomize_mass", c.randomize_mass},
                                  {"randomize_power", c.randomize_power},
                                  {"randomize_tyre_peak", c.randomize_tyre_peak}})
        require(within(v, 0.0, 0.9), std::string(name) + " within 0..0.9");
    require(c.pixel_size >= 8 && c.pixel_size <= 1024, "pixel_size within 8..1024");
    require(within(c.pixel_view_m, 5.0, 1000.0), "pixel_view_m within 5..1000");
    require(within(c.pixel_car_y, 0.1, 0.9), "pixel_car_y within 0.1..0.9");
    require(c.render_width >= 16 && c.render_width <= 4096 && c.render_height >= 16 && c.render_height <= 4096,
            "render_width and render_height within 16..4096");
}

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

void obsBounds(const EnvConfig& c, std::vector<float>& low, std::vector<float>& high) {
    const int n = StateLayout::size(c);
    low.assign(static_cast<std::size_t>(n), 0.0f);
    high.assign(static_cast<std::size_t>(n), 0.0f);
    auto set = [&](int i, float lo, float hi) {
        low[static_cast<std::size_t>(i)] = lo;
        high[static_cast<std::size_t>(i)] = hi;
    };
    set(StateLayout::kSpeed, 0.0f, 150.0f);       // m/s (540 km/h)
    set(StateLayout::kYawRate, -20.0f, 20.0f);    // rad/s
    set(StateLayout::kBodySlip, -1.5708f, 1.5708f);
    set(StateLayout::kSteer, -1.0f, 1.0f);        // rad, more than any car's lock
    for (int k = 0; k < 4; ++k) {
        set(StateLayout::kWheelSpeed + k, -200.0f, 200.0f);
        set(StateLayout::kMu + k, 0.0f, 2.0f);    // the format's largest adhesion
    }
    for (int i = 0; i < c.num_rays; ++i) set(StateLayout::kRays + i, 0.0f, static_cast<float>(c.ray_length_m));
    const int k = StateLayout::checkpoint(c);
    set(k, -1.0f, 1.0f);
    set(k + 1, -1.0f, 1.0f);
    set(k + 2, 0.0f, 30000.0f);                   // the world's diagonal, m
    set(StateLayout::progress(c), -static_cast<float>(c.laps + 1), static_cast<float>(c.laps + 1));
}

double paceSeconds(const LevelDef& level, const VehicleDef& vehicle) {
    const std::vector<Vec2> path = lapPath(level, 2.0);
    const std::size_t n = path.size();
    if (n < 8) return 60.0;
    std::vector<PlanPoint> points(n);
    for (std::size_t i = 0; i < n; ++i) {
        PlanPoint& p = points[i];
        p.ds_m = std::max(1e-3, (path[(i + 1) % n] - path[i]).length());
        // Over ±6 m: the driving line's corners are small arcs every 10 m.
        p.curvature = curvature3(path[(i + n - 3) % n], path[i], path[(i + 3) % n]);
    }
    // The ground under each point.
    const LevelGround ground(level);
    for (std::size_t i = 0; i < n; ++i) {
        const GroundSample g = ground.sample(path[i]);
        if (!g.surface) continue;
        points[i].mu_road = g.surface->adhesion;
        points[i].rolling_resistance = g.surface->rolling_resistance;
        points[i].sink_drag_per_mps = g.surface->sink_drag_per_mps;
    }
    return planSpeeds(points, planCar(vehicle)).lap_time_s;
}

ThreadGuard::Hold::Hold(ThreadGuard& g, const char* what) : g_(g) {
    if (g_.busy_.exchange(true, std::memory_order_acquire))
        throw std::runtime_error(std::string(what) + " is in use by another thread: one thread at a time per " + what +
                                 " (give each thread its own)");
}
ThreadGuard::Hold::~Hold() { g_.busy_.store(false, std::memory_order_release); }

RaceEnvCore::RaceEnvCore(EnvConfig config) : config_(std::move(config)) {
    checkConfig(config_);
    vehicle_ = config_.vehicle;
    random_ = config_.random_level;
    if (!config_.pixels) obsBounds(config_, low_, high_);
    if (!random_) useLevel(config_.level);
    std::random_device rd;
    rng_ = (static_cast<std::uint64_t>(rd()) << 32) ^ rd();
}

RaceEnvCore::~RaceEnvCore() = default;

int RaceEnvCore::obsSize() const {
    return config_.pixels ? config_.pixel_size * config_.pixel_size * 3 : StateLayout::size(config_);
}

int RaceEnvCore::actionSize() const { return config_.discrete ? 1 : (config_.handbrake ? 4 : 3); }

void RaceEnvCore::useLevel(std::shared_ptr<const LevelDef> level) {
    if (level->checkpoints.empty()) throw std::invalid_argument("RaceEnv: the level has no checkpoints");
    if (static_cast<std::size_t>(config_.opponents) + 1 > level->spawns.size())
        throw std::invalid_argument("RaceEnv: " + std::to_string(config_.opponents) + " opponents, but level " +
                                    level->name + " has " + std::to_string(level->spawns.size()) +
                                    " spawns (one is the agent's)");
    level_ = std::move(level);
    drawn_level_ = level_;
    course_.reset();
    renderer_.reset();
    viewer_.reset();

    // The lap's path, running the way the checkpoints are crossed (0 → 1).
    path_ = lapPath(*level_, 1.0);
    path_s_.assign(path_.size(), 0.0);
    for (std::size_t i = 1; i < path_.size(); ++i) path_s_[i] = path_s_[i - 1] + (path_[i] - path_[i - 1]).length();
    path_length_ = path_s_.back() + (path_.front() - path_.back()).length();
    if (level_->checkpoints.size() >= 2) {
        auto nearest = [&](Vec2 p) {
            std::size_t best = 0;
            double bd = 1e300;
            for (std::size_t i = 0; i < path_.size(); ++i) {
                const double d = (path_[i] - p).length();
                if (d < bd) bd = d, best = i;
            }
            return path_s_[best];
        };
        const auto& c0 = level_->checkpoints[0];
        const auto& c1 = level_->checkpoints[1];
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
    pace_s_ = paceSeconds(*level_, *config_.vehicle);
    if (config_.max_steps > 0) {
        max_steps_ = config_.max_steps;
    } else {
        const double seconds = config_.max_seconds > 0.0 ? config_.max_seconds : 2.0 * config_.laps * pace_s_;
        const double steps = std::ceil(seconds * config_.tick_hz / config_.ticks_per_step);
        max_steps_ = static_cast<int>(std::clamp(steps, 1.0, 1e9));
    }
}

void RaceEnvCore::reset(const ResetRequest& request, void* obs) {
    if (request.seed) rng_ = *request.seed;
    if (request.level) {
        random_ = false;
        track_seed_.reset();
        if (request.level != level_) useLevel(request.level);
    } else if (request.random) {
        random_ = true;
    }
    if (random_) {
        const std::uint64_t ts = request.track_seed ? *request.track_seed : nextRandom(rng_);
        if (!level_ || !track_seed_ || *track_seed_ != ts) {
            GenerateOptions g;
            g.seed = ts;
            g.style = config_.style;
            g.length_m = config_.track_length_m;
            useLevel(std::make_shared<const LevelDef>(generateLevel(g)));
        }
        track_seed_ = ts;
    }

    // Domain randomisation, from the episode's stream.
    std::vector<std::pair<std::string, SurfaceDef>> surfaces;
    if (config_.randomize_grip > 0.0)
        for (const SurfaceDef& s : level_->surfaces) {
            SurfaceDef v = s;
            const double f = 1.0 + config_.randomize_grip * symmetric(rng_);
            v.adhesion = std::min(2.0, s.adhesion * f);
            v.sliding_adhesion = std::min(2.0, s.sliding_adhesion * f);
            surfaces.push_back({s.name, v});
        }
    if (config_.randomize_mass > 0.0 || config_.randomize_power > 0.0 || config_.randomize_tyre_peak > 0.0) {
        auto v = std::make_shared<VehicleDef>(*config_.vehicle);
        v->body.mass_kg *= 1.0 + config_.randomize_mass * symmetric(rng_);
        const double power = 1.0 + config_.randomize_power * symmetric(rng_);
        for (auto& point : v->engine.torque_curve) point.torque_nm *= power;
        v->tyres.peak_mu *= 1.0 + config_.randomize_tyre_peak * symmetric(rng_);
        vehicle_ = std::move(v);
    } else {
        vehicle_ = config_.vehicle;
    }
    if (config_.randomize_colors && config_.pixels) {
        auto drawn = std::make_shared<LevelDef>(*level_);
        for (SurfaceDef& s : drawn->surfaces) {
            auto jitter = [&](std::uint8_t c) {
                return static_cast<std::uint8_t>(std::clamp(c + static_cast<int>(std::lround(40.0 * symmetric(rng_))), 0, 255));
            };
            s.color = Rgb{jitter(s.color.r), jitter(s.color.g), jitter(s.color.b)};
        }
        drawn_level_ = std::move(drawn);
        renderer_.reset();
        viewer_.reset();
    }

    WorldConfig wc;
    wc.tick_hz = config_.tick_hz;
    world_ = std::make_unique<World>(level_, wc);
    for (const auto& [name, values] : surfaces) world_->setSurface(name, values);
    Pose start = world_->spawnPose(0);
    if (config_.randomize_start) {
        const Vec2 fwd{std::cos(start.heading_rad), std::sin(start.heading_rad)};
        const Vec2 left{-fwd.y, fwd.x};
        const double along = symmetric(rng_) * config_.start_jitter_m;
        const double side = symmetric(rng_) * config_.start_jitter_m;
        start.position = start.position + fwd * along + left * side;
        start.heading_rad += symmetric(rng_) * config_.start_jitter_rad;
        // A jitter of up to 50 m can cross a wall (the city's outer wall is
        // 8 m from spawn 0): the start stays this side of it, its half
        // diagonal short of the first wall the way there meets.
        const Vec2 spawn = world_->spawnPose(0).position, way = start.position - spawn;
        const QueryFilter statics{kMaskAll, kCategoryStatic, 0};
        if (const std::optional<RayHit> hit = world_->rayCast(spawn, start.position, statics)) {
            const double room = hit->fraction * way.length() - 0.5 * std::hypot(vehicle_->body.length_m, vehicle_->body.width_m);
            start.position = spawn + way * (std::max(0.0, room) / way.length());
        }
    }
    // A start the jitter put into a wall, and a rival's spawn the agent's
    // jittered car stands on, move to the nearest place the car fits (this
    // side of the walls: World::Placement::Nearest); a car that fits nowhere
    // within 50 m raises ValueError naming what is in the way.
    agent_ = world_->addVehicle(vehicle_, start, World::Placement::Nearest);
    rivals_.clear();
    drivers_.clear();
    if (config_.opponents > 0 && !course_) course_ = random_ ? computeCourse(*level_, *config_.vehicle) : courseFor(level_, config_.vehicle);
    for (int i = 0; i < config_.opponents; ++i) {
        rivals_.push_back(world_->addVehicle(config_.vehicle, world_->spawnPose(i + 1), World::Placement::Nearest));
        RaceDriverConfig dc;
        dc.seed = nextRandom(rng_);
        dc.skill = config_.opponent_skill_lo + (config_.opponent_skill_hi - config_.opponent_skill_lo) * unit(rng_);
        drivers_.emplace_back(course_, dc);
    }
    std::vector<VehicleId> all = rivals_;
    all.push_back(agent_);
    for (RaceDriver& d : drivers_) d.setRivals(all);
    expert_.reset();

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
    reversing_ = false;
    stuck_ = false;
    yaw_rate_ = 0.0;
    const double window = std::ceil(config_.stuck_seconds * config_.tick_hz / config_.ticks_per_step);
    progress_history_.assign(config_.stuck_seconds > 0.0 ? static_cast<std::size_t>(std::clamp(window, 1.0, 1e7)) : 0, 0.0);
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

DriverInput RaceEnvCore::inputFor(const float* action) {
    DriverInput in;
    bool explicit_reverse = false;
    if (config_.discrete) {
        const float a = action[0];
        const int n = discreteActions();
        if (!(a >= 0.0f && a < static_cast<float>(n)) || a != std::floor(a))
            throw std::invalid_argument("RaceEnv: a discrete action is 0.." + std::to_string(n - 1) + ", got " +
                                        std::to_string(a));
        switch (static_cast<int>(a)) {
            case 1: in.steer = 0.6; break;   // right, as CarRacing's 1
            case 2: in.steer = -0.6; break;  // left
            case 3: in.throttle = 1.0; break;
            case 4: in.brake = 0.8; break;
            case 5: explicit_reverse = true; break;
            default: break;
        }
    } else {
        const int n = actionSize();
        for (int i = 0; i < n; ++i)
            if (!std::isfinite(action[i]))
                throw std::invalid_argument("RaceEnv: action[" + std::to_string(i) + "] is not finite (" +
                                            std::to_string(action[i]) + ")");
        in.steer = std::clamp(action[0], -1.0f, 1.0f);
        in.throttle = std::clamp(action[1], 0.0f, 1.0f);
        in.brake = std::clamp(action[2], 0.0f, 1.0f);
        if (config_.handbrake) in.handbrake = std::clamp(action[3], 0.0f, 1.0f);
    }
    // Arcade reverse: braking at a standstill engages reverse and the brake
    // pedal drives backwards, until it is let go or the gas is pressed.
    const VehicleState& s = world_->state(agent_);
    if (explicit_reverse) {
        reversing_ = true;
        in.brake = 0.6;
    } else if (!reversing_) {
        if (in.brake > 0.1 && in.throttle < 0.1 && s.speed_mps < kReverseBelowMps) reversing_ = true;
    } else if (in.throttle > 0.1 || in.brake < 0.1) {
        reversing_ = false;
    }
    if (reversing_) {
        in.reverse = true;
        in.throttle = in.brake;
        in.brake = 0.0;
    } else if (s.gear < 0 && in.throttle > 0.0) {
        // Still in reverse, rolling back: the gas brakes it until drive engages.
        in.brake = std::max(in.brake, in.throttle);
        in.throttle = 0.0;
    }
    return in;
}

StepResult RaceEnvCore::step(const float* action, void* obs) {
    if (!world_) throw std::logic_error("RaceEnv: step before reset");
    world_->setInput(agent_, inputFor(action));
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
    const double seconds = config_.ticks_per_step * world_->dt();
    r.reward = config_.progress_weight * ds - config_.time_cost * seconds - config_.wall_penalty * hits;
    episode_reward_ += r.reward;
    if (!progress_history_.empty()) {
        // A ring of the last w steps' progress: slot k % w holds step k − w's
        // (slot 0 the start's) until step k writes its own.
        const std::size_t w = progress_history_.size(), k = static_cast<std::size_t>(steps_);
        if (k >= w && progress_m_ - progress_history_[k % w] < kStuckMetres) stuck_ = true;
        progress_history_[k % w] = progress_m_;
    }
    r.terminated = world_->progress(agent_).laps >= config_.laps || world_->held(agent_) || stuck_;
    r.truncated = !r.terminated && steps_ >= max_steps_;
    observe(obs);
    return r;
}

void RaceEnvCore::expertAction(float* out) {
    if (!world_) throw std::logic_error("RaceEnv: expert_action before reset");
    if (!expert_) {
        if (!course_) course_ = random_ ? computeCourse(*level_, *config_.vehicle) : courseFor(level_, config_.vehicle);
        expert_ = std::make_unique<RaceDriver>(course_, RaceDriverConfig{});
        std::vector<VehicleId> all = rivals_;
        all.push_back(agent_);
        expert_->setRivals(all);
        expert_tick_ = world_->tick() + 1;  // never this tick
    }
    // Once a tick: the driver keeps timers that a second call would run twice.
    if (expert_tick_ != world_->tick()) {
        expert_input_ = expert_->drive(*world_, agent_);
        expert_tick_ = world_->tick();
    }
    const DriverInput& in = expert_input_;
    // Its reverse is this env's brake at a standstill.
    const double throttle = in.reverse ? 0.0 : in.throttle;
    const double brake = in.reverse ? std::max(0.2, in.throttle) : in.brake;
    if (config_.discrete) {
        int a = 0;
        if (in.reverse) a = config_.discrete_reverse ? 5 : 4;
        else if (std::fabs(in.steer) > 0.3) a = in.steer > 0.0 ? 1 : 2;
        else if (brake > 0.3) a = 4;
        else if (throttle > 0.1) a = 3;
        out[0] = static_cast<float>(a);
        return;
    }
    out[0] = static_cast<float>(in.steer);
    out[1] = static_cast<float>(throttle);
    out[2] = static_cast<float>(brake);
    if (config_.handbrake) out[3] = static_cast<float>(in.handbrake);
}

void RaceEnvCore::observe(void* obs) {
    if (config_.pixels) observePixels(static_cast<std::uint8_t*>(obs));
    else observeState(static_cast<float*>(obs));
}

void RaceEnvCore::observeState(float* out) {
    const VehicleState& s = world_->state(agent_);
    const VehicleDef& def = *vehicle_;
    auto put = [&](int i, double v) { out[i] = clip(v, low_[static_cast<std::size_t>(i)], high_[static_cast<std::size_t>(i)]); };
    put(StateLayout::kSpeed, s.speed_mps);
    put(StateLayout::kYawRate, s.yaw_rate);
    put(StateLayout::kBodySlip, s.speed_mps > 0.5 ? std::atan2(s.local_velocity.y, std::abs(s.local_velocity.x)) : 0.0);
    put(StateLayout::kSteer, s.steer_rad);
    for (int k = 0; k < 4; ++k) {
        const TyreState& t = s.tyres[static_cast<std::size_t>(k)];
        put(StateLayout::kWheelSpeed + k, t.spin_rad_s * def.tyres.radius_m);
        put(StateLayout::kMu + k, t.surface ? t.surface->adhesion : 0.0);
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
        put(StateLayout::kRays + i, hit ? hit->fraction * config_.ray_length_m : config_.ray_length_m);
    }
    const RaceProgress& pr = world_->progress(agent_);
    const auto& cp = level_->checkpoints[static_cast<std::size_t>(pr.next_checkpoint)];
    const Vec2 d = (cp.a + cp.b) * 0.5 - s.position;
    const double dist = d.length();
    const double rel = std::atan2(d.y, d.x) - s.heading_rad;
    const int k = StateLayout::checkpoint(config_);
    put(k, std::cos(rel));
    put(k + 1, std::sin(rel));
    put(k + 2, dist);
    put(StateLayout::progress(config_), progress_m_ / path_length_);
}

void RaceEnvCore::observePixels(std::uint8_t* out) {
    const int size = config_.pixel_size;
    const double car_row = config_.pixel_car_y * size;  // output rows from the top to the car
    if (!renderer_) {
        render::SceneOptions o;
        // North up, big enough that the turned picture's corners are inside
        // (the farthest corner from the car, twice, and a pixel each side).
        const double far = std::sqrt(0.25 + std::pow(std::max(config_.pixel_car_y, 1.0 - config_.pixel_car_y), 2.0));
        const int side = static_cast<int>(std::ceil(2.0 * far * size)) + 2;
        o.width = o.height = side;
        o.follow_view_height_m = config_.pixel_view_m * side / size;
        o.hud = false;
        o.skid_marks = false;
        o.car_colors.assign(1, kAgentColor);
        o.car_colors.resize(static_cast<std::size_t>(config_.opponents) + 1, kOpponentColor);
        renderer_ = std::make_unique<render::SceneRenderer>(drawn_level_, o);
    }
    const render::SceneSnapshot scene = render::captureScene(*world_);
    // The agent is the first car (added first): the camera follows it.
    renderer_->draw(scene, render::CameraMode::Follow, 0);
    const render::Canvas& frame = renderer_->frame();
    frame.copyPixels(frame_);
    const int w = frame.width(), h = frame.height();
    const render::View& view = renderer_->view();
    const VehicleState& s = world_->state(agent_);
    const render::PointF c = view.toScreen(s.position);
    // Output pixel (x, y) shows the car-frame point fwd = (car_row − y − ½)·mpp,
    // right = (x + ½ − half)·mpp; the source frame is north up at ppm.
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
        const double oy = y + 0.5 - car_row;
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
    if (config_.pixel_hud) drawHud(out);
}

// CarRacing's strip along the bottom (an eighth of the picture): the speed
// (white), each wheel's slip (blue fronts, purple rears: CarRacing's ABS
// sensors), the steering (green) and the yaw rate (red), each a bar.
void RaceEnvCore::drawHud(std::uint8_t* out) {
    const int size = config_.pixel_size;
    const int strip = std::max(4, size / 8);
    const int top = size - strip;
    auto fill = [&](int x0, int y0, int x1, int y1, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
        x0 = std::clamp(x0, 0, size), x1 = std::clamp(x1, 0, size);
        y0 = std::clamp(y0, top, size), y1 = std::clamp(y1, top, size);
        for (int y = y0; y < y1; ++y)
            for (int x = x0; x < x1; ++x) {
                std::uint8_t* p = out + (static_cast<std::size_t>(y) * static_cast<std::size_t>(size) + static_cast<std::size_t>(x)) * 3;
                p[0] = r, p[1] = g, p[2] = b;
            }
    };
    fill(0, top, size, size, 0, 0, 0);
    const VehicleState& s = world_->state(agent_);
    const double u = size / 96.0;  // CarRacing's unit: a pixel at 96
    auto vbar = [&](double x, double fraction, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
        const double f = std::clamp(std::isfinite(fraction) ? fraction : 0.0, 0.0, 1.0);
        const int h = static_cast<int>(std::lround(f * (strip - 2)));
        fill(static_cast<int>(x * u), size - 1 - h, static_cast<int>((x + 2.0) * u) , size - 1, r, g, b);
    };
    auto hbar = [&](double centre, double fraction, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
        const double f = std::clamp(std::isfinite(fraction) ? fraction : 0.0, -1.0, 1.0);
        const int x0 = static_cast<int>(std::lround(centre * u));
        const int x1 = static_cast<int>(std::lround((centre + f * 16.0) * u));
        const int y0 = top + strip / 3, y1 = top + 2 * strip / 3 + 1;
        fill(std::min(x0, x1), y0, std::max(x0, x1) + 1, y1, r, g, b);
    };
    vbar(2.0, s.speed_mps / 50.0, 255, 255, 255);
    for (int k = 0; k < 4; ++k)
        vbar(6.0 + 3.0 * k, s.tyres[static_cast<std::size_t>(k)].slip_speed_mps / 10.0, k < 2 ? 0 : 150, 0, 255);
    hbar(40.0, s.steer_rad / std::max(0.1, vehicle_->steering.max_angle_deg * kPi / 180.0), 0, 255, 0);
    hbar(72.0, s.yaw_rate / 3.0, 255, 0, 0);
}

InfoSnapshot RaceEnvCore::snapshot() const {
    InfoSnapshot i;
    if (!world_) return i;
    const World& w = *world_;
    const VehicleState& s = w.state(agent_);
    i.valid = true;
    i.state_hash = w.stateHash();
    i.lap_times = lap_times_;
    for (std::size_t k = 0; k < 4; ++k) i.surfaces[k] = s.tyres[k].surface ? s.tyres[k].surface->name : std::string();
    i.progress_m = progress_m_;
    i.laps = w.progress(agent_).laps;
    i.next_checkpoint = w.progress(agent_).next_checkpoint;
    i.steps = steps_;
    i.max_steps = max_steps_;
    i.wall_hits = wall_hits_;
    i.episode_reward = episode_reward_;
    i.speed_mps = s.speed_mps;
    i.stuck = stuck_;
    i.reversing = reversing_;
    i.level = level_->name;
    i.track_seed = track_seed_;
    return i;
}

void RaceEnvCore::renderFrame(std::vector<std::uint8_t>& rgb) {
    if (!world_) throw std::logic_error("RaceEnv: render before reset");
    if (!viewer_) {
        render::SceneOptions o;
        o.width = config_.render_width;
        o.height = config_.render_height;
        o.follow_view_height_m = 60.0;
        o.skid_marks = false;
        o.car_colors.assign(1, kAgentColor);
        o.car_colors.resize(static_cast<std::size_t>(config_.opponents) + 1, kOpponentColor);
        viewer_ = std::make_unique<render::SceneRenderer>(drawn_level_, o);
    }
    viewer_->draw(render::captureScene(*world_), render::CameraMode::Chase, 0);
    const render::Canvas& frame = viewer_->frame();
    std::vector<std::uint8_t> argb;
    frame.copyPixels(argb);
    const std::size_t n = static_cast<std::size_t>(frame.width()) * static_cast<std::size_t>(frame.height());
    rgb.resize(n * 3);
    for (std::size_t i = 0; i < n; ++i) {
        std::uint32_t v;
        std::memcpy(&v, argb.data() + 4 * i, sizeof v);
        rgb[3 * i] = static_cast<std::uint8_t>(v >> 16);
        rgb[3 * i + 1] = static_cast<std::uint8_t>(v >> 8);
        rgb[3 * i + 2] = static_cast<std::uint8_t>(v);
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
constexpr auto kSpin = std::chrono::microseconds(200);
}  // namespace

void ThreadPool::work() {
    std::uint64_t seen = 0;
    for (;;) {
        const auto until = std::chrono::steady_clock::now() + kSpin;
        while (generation_.load(std::memory_order_acquire) == seen && !stop_flag_.load(std::memory_order_relaxed) &&
               std::chrono::steady_clock::now() < until) {
            std::this_thread::yield();  // under load, another process's thread may run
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

void ThreadPool::run(std::size_t n, const std::function<void(std::size_t)>& f, bool serial) {
    if (serial || workers_.empty() || n <= 1) {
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

unsigned defaultEnvThreads() { return std::max(1u, std::min(kMaxEnvThreads, std::thread::hardware_concurrency())); }

std::size_t envMemoryEstimate(const EnvConfig& c) {
    // Measured: a World of the city with one buggy, its path and buffers,
    // about 300 kB (2,000 envs took 631 MB); a generated level of its own
    // about 200 kB more; a pixel env's renderer holds its frame and the
    // cached background at 4 bytes a pixel, twice over.
    std::size_t bytes = 320 * 1024 + static_cast<std::size_t>(c.opponents) * 64 * 1024;
    if (c.random_level) bytes += 256 * 1024;
    if (c.pixels) {
        const std::size_t side = static_cast<std::size_t>(2.2 * c.pixel_size) + 2;
        bytes += side * side * 4 * 3 + static_cast<std::size_t>(c.pixel_size) * c.pixel_size * 3 * 2;
    }
    return bytes;
}

VectorEnvCore::VectorEnvCore(const std::vector<EnvConfig>& configs, unsigned threads, Autoreset mode)
    : pool_(threads == 0 ? defaultEnvThreads() : std::min(threads, kMaxEnvThreads)), mode_(mode) {
    adaptive_ = threads == 0 && pool_.size() > 1;
    if (configs.empty() || configs.size() > static_cast<std::size_t>(kMaxEnvs))
        throw std::invalid_argument("VectorRaceEnv: num_envs within 1..100000");
    auto shape = [](const EnvConfig& c) {
        return std::make_tuple(c.pixels, c.pixels ? c.pixel_size : StateLayout::size(c),
                               c.discrete ? (c.discrete_reverse ? -6 : -5) : (c.handbrake ? 4 : 3));
    };
    for (const EnvConfig& c : configs) {
        checkConfig(c);
        if (shape(c) != shape(configs[0]))
            throw std::invalid_argument("VectorRaceEnv: every env needs the same observation and action shapes");
    }
    for (const EnvConfig& c : configs) envs_.push_back(std::make_unique<RaceEnvCore>(c));
    pending_.assign(envs_.size(), 0);
    obs_bytes_ = static_cast<std::size_t>(envs_[0]->obsSize()) * (configs[0].pixels ? 1 : sizeof(float));
}

RaceEnvCore& VectorEnvCore::env(long long i) {
    if (i < 0 || i >= static_cast<long long>(envs_.size()))
        throw std::out_of_range("VectorRaceEnv: env index " + std::to_string(i) + " out of range 0.." +
                                std::to_string(envs_.size() - 1));
    return *envs_[static_cast<std::size_t>(i)];
}

void VectorEnvCore::reset(const ResetRequest& request, std::uint8_t* obs) {
    std::fill(pending_.begin(), pending_.end(), 0);
    pool_.run(envs_.size(), [&](std::size_t i) {
        ResetRequest r = request;
        if (request.seed) r.seed = *request.seed + i;
        envs_[i]->reset(r, obs + i * obs_bytes_);
    }, !parallel_);
}

namespace {
constexpr int kProbeEvery = 200;  // steps between probes
constexpr int kProbe = 16;        // steps a probe runs, half each way
}  // namespace

void VectorEnvCore::step(const float* actions, std::uint8_t* obs, double* rewards, bool* terminated, bool* truncated,
                         std::uint8_t* final_obs, bool* reset_now) {
    const std::size_t na = static_cast<std::size_t>(envs_[0]->actionSize());
    bool parallel = parallel_;
    if (adaptive_) {
        if (probe_left_ == 0 && (since_probe_ == 0 || since_probe_ >= kProbeEvery)) {
            probe_left_ = kProbe;
            probe_us_[0] = probe_us_[1] = 0.0;
        }
        if (probe_left_ > 0) parallel = probe_left_ % 2 == 0;  // each way in turn
    }
    const auto start = std::chrono::steady_clock::now();
    pool_.run(envs_.size(), [&](std::size_t i) {
        reset_now[i] = false;
        if (mode_ == Autoreset::NextStep && pending_[i]) {
            // Finished last step: this step starts its next episode.
            envs_[i]->reset(ResetRequest{}, obs + i * obs_bytes_);
            pending_[i] = 0;
            rewards[i] = 0.0;
            terminated[i] = truncated[i] = false;
            reset_now[i] = true;
            return;
        }
        const StepResult r = envs_[i]->step(actions + i * na, obs + i * obs_bytes_);
        rewards[i] = r.reward;
        terminated[i] = r.terminated;
        truncated[i] = r.truncated;
        if (!(r.terminated || r.truncated)) return;
        if (mode_ == Autoreset::NextStep) {
            pending_[i] = 1;
            return;
        }
        std::memcpy(final_obs + i * obs_bytes_, obs + i * obs_bytes_, obs_bytes_);
        envs_[i]->keepFinalInfo();
        envs_[i]->reset(ResetRequest{}, obs + i * obs_bytes_);
    }, !parallel);
    if (!adaptive_) return;
    if (probe_left_ == 0) {
        ++since_probe_;
        return;
    }
    probe_us_[parallel ? 1 : 0] += std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
    if (--probe_left_ == 0) {
        parallel_ = probe_us_[1] <= probe_us_[0];
        since_probe_ = 1;
    }
}

}  // namespace traction::python
