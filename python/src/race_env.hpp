#pragma once
// The racing environment's C++ side (traction.RaceEnv, traction.VectorRaceEnv;
// docs/python.md, "RaceEnv"): a World of one level (a fixed one, or a new
// generated track each episode) with the agent's car (and AI opponents),
// CarRacing-style actions in, a float32 state vector or a 96×96×3 heading-up
// picture out, the reward worked out per step. No Python here: the
// bindings hand it numpy buffers, and VectorEnvCore steps many on a pool.
#include <array>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "traction/level.hpp"
#include "traction/level_generate.hpp"
#include "traction/race_driver.hpp"
#include "traction/render/scene_renderer.hpp"
#include "traction/vehicle_def.hpp"
#include "traction/world.hpp"

namespace traction::python {

struct EnvConfig {
    std::shared_ptr<const LevelDef> level;  ///< the level (unused while random_level)
    std::shared_ptr<const VehicleDef> vehicle;
    /// A new generated track each episode (traction/level_generate.hpp), from
    /// the episode's seed: the same seed, the same track.
    bool random_level = false;
    TrackStyle style = TrackStyle::Circuit;
    double track_length_m = 0.0;  ///< 0: the style's own
    bool pixels = false;          ///< observations: false the state vector, true 96×96×3 pixels
    bool handbrake = false;       ///< a fourth action, handbrake 0..1
    /// CarRacing's 5 discrete actions (nothing, right, left, gas, brake)
    /// instead of the continuous ones; discrete_reverse adds a 6th, reverse.
    bool discrete = false;
    bool discrete_reverse = false;
    int laps = 1;                 ///< terminated after this many laps
    /// Truncated after this many steps; 0: max_seconds, or else twice the
    /// laps at the level's predicted pace (paceSeconds).
    int max_steps = 0;
    double max_seconds = 0.0;     ///< simulated s; 0: see max_steps
    /// Terminated when the car has gained less than 2 m along the lap in the
    /// last stuck_seconds simulated seconds (0: never).
    double stuck_seconds = 0.0;
    int opponents = 0;            ///< AI cars (RaceDriver) at spawns 1..n
    double opponent_skill_lo = 0.5, opponent_skill_hi = 1.0;  ///< each opponent's, uniform, by the seed
    int ticks_per_step = 1;       ///< World ticks per env step (the action held)
    double tick_hz = 60.0;
    int num_rays = 9;             ///< range finders
    double ray_fov_deg = 180.0;   ///< spread evenly over this, centred ahead
    double ray_length_m = 50.0;
    bool randomize_start = true;  ///< the spawn moved and turned a little, by the seed
    double start_jitter_m = 1.0;  ///< at most this far sideways and along, m
    double start_jitter_rad = 0.1;
    // Reward per step: progress_weight × metres along the lap (backwards
    // counts negative) − time_cost × simulated seconds − wall_penalty ×
    // impacts with walls and obstacles that began in the step.
    double progress_weight = 1.0;
    double time_cost = 3.0;       ///< per simulated second (0.05 a step at 60 Hz)
    double wall_penalty = 5.0;
    // Domain randomisation (CarRacing's domain_randomize), each episode from
    // its seed: a factor uniform in [1 − f, 1 + f] on each surface's grip, the
    // car's mass, its engine's torque, its tyres' peak μ; colours of the
    // surfaces in the pictures. 0 / false: off.
    double randomize_grip = 0.0;
    double randomize_mass = 0.0;
    double randomize_power = 0.0;
    double randomize_tyre_peak = 0.0;
    bool randomize_colors = false;
    // Pixels.
    int pixel_size = 96;
    double pixel_view_m = 48.0;   ///< world shown across the picture, m
    double pixel_car_y = 0.5;     ///< where the car sits, a fraction down the picture (0.7: most of it ahead)
    bool pixel_hud = false;       ///< CarRacing's strip at the bottom: speed, wheel slip, steering, yaw rate
    // env.render() frames (render_mode "rgb_array").
    int render_width = 600, render_height = 400;
};

/// Throws std::invalid_argument naming the first option out of range or not finite.
void checkConfig(const EnvConfig& c);

/// The state vector's layout (obsNames gives each entry's name).
struct StateLayout {
    static constexpr int kSpeed = 0, kYawRate = 1, kBodySlip = 2, kSteer = 3;
    static constexpr int kWheelSpeed = 4;  ///< 4 entries, ω·r, m/s, FL FR RL RR
    static constexpr int kMu = 8;          ///< 4 entries, μ_road under each tyre
    static constexpr int kRays = 12;       ///< num_rays entries, m
    static int checkpoint(const EnvConfig& c) { return kRays + c.num_rays; }  ///< cos, sin, distance m
    static int progress(const EnvConfig& c) { return kRays + c.num_rays + 3; }
    static int size(const EnvConfig& c) { return kRays + c.num_rays + 4; }
};
std::vector<std::string> obsNames(const EnvConfig& c);
/// Each entry's bounds; observations are clipped to them.
void obsBounds(const EnvConfig& c, std::vector<float>& low, std::vector<float>& high);

/// What a step gives besides the observation.
struct StepResult {
    double reward = 0.0;
    bool terminated = false;
    bool truncated = false;
};

/// What an env's info dict says, taken at one moment (the vector env keeps
/// the last one of a finished episode for final_info).
struct InfoSnapshot {
    bool valid = false;
    std::uint64_t state_hash = 0;
    std::vector<double> lap_times;
    std::array<std::string, 4> surfaces;
    double progress_m = 0.0, episode_reward = 0.0, speed_mps = 0.0;
    int laps = 0, next_checkpoint = 0, steps = 0, max_steps = 0, wall_hits = 0;
    bool stuck = false, reversing = false;
    std::string level;
    std::optional<std::uint64_t> track_seed;
};

/// What a reset may change besides the seed.
struct ResetRequest {
    std::optional<std::uint64_t> seed;
    std::shared_ptr<const LevelDef> level;   ///< this level from now on
    bool random = false;                     ///< generated tracks from now on
    std::optional<std::uint64_t> track_seed; ///< this generated track (random levels)
};

/// The lap time the speed plan predicts along the level's driving line (or
/// its checkpoints' midpoints), s: slower than a racing line, so twice it
/// is a generous time for a lap.
double paceSeconds(const LevelDef& level, const VehicleDef& vehicle);

/// Refuses a second thread: held for a call, it throws std::runtime_error
/// when another thread holds it.
class ThreadGuard {
public:
    class Hold {
    public:
        Hold(ThreadGuard& g, const char* what);
        ~Hold();
        Hold(const Hold&) = delete;
        Hold& operator=(const Hold&) = delete;

    private:
        ThreadGuard& g_;
    };

private:
    std::atomic<bool> busy_{false};
};

class RaceEnvCore {
public:
    explicit RaceEnvCore(EnvConfig config);
    ~RaceEnvCore();

    int obsSize() const;  ///< floats (state) or bytes (pixels)
    int actionSize() const;  ///< floats a continuous action has; 1 for a discrete one
    int discreteActions() const { return config_.discrete ? (config_.discrete_reverse ? 6 : 5) : 0; }
    const EnvConfig& config() const { return config_; }

    /// A new episode: a fresh World; the seed reseeds the generator (else it goes on).
    void reset(const ResetRequest& request, void* obs);
    /// One step: action[actionSize()] (steer −1..1, gas 0..1, brake 0..1
    /// [, handbrake 0..1]; or the discrete action's index as a float), the
    /// observation written to obs. Throws std::invalid_argument for a
    /// non-finite value or a discrete index out of range.
    StepResult step(const float* action, void* obs);
    bool started() const { return world_ != nullptr; }

    /// The AI driver's controls for the agent's car now, as this env's
    /// action (continuous: 3 or 4 floats; discrete: the nearest action's
    /// index in out[0]). The driver is made on first use in an episode (its
    /// course: a fraction of a second, cached per level and car for fixed
    /// levels) and called once a step after that.
    void expertAction(float* out);

    /// The info now (invalid before the first reset).
    InfoSnapshot snapshot() const;
    /// The info at the end of the last finished episode (VectorEnvCore keeps it before its reset).
    const InfoSnapshot& finalInfo() const { return final_info_; }
    void keepFinalInfo() { final_info_ = snapshot(); }

    /// A chase-camera frame of the agent's car, render_width × render_height RGB.
    void renderFrame(std::vector<std::uint8_t>& rgb);

    const World& world() const { return *world_; }
    const std::shared_ptr<const LevelDef>& level() const { return level_; }
    const VehicleDef& vehicle() const { return *vehicle_; }
    std::optional<std::uint64_t> trackSeed() const { return track_seed_; }
    VehicleId agent() const { return agent_; }
    int steps() const { return steps_; }
    int maxSteps() const { return max_steps_; }
    double progressM() const { return progress_m_; }
    double episodeReward() const { return episode_reward_; }
    const std::vector<double>& lapTimes() const { return lap_times_; }
    int wallHits() const { return wall_hits_; }
    bool stuck() const { return stuck_; }
    bool reversing() const { return reversing_; }
    double pace() const { return pace_s_; }

    ThreadGuard guard;  ///< one thread at a time (the bindings hold it)

private:
    void useLevel(std::shared_ptr<const LevelDef> level);
    void observe(void* obs);
    void observeState(float* out);
    void observePixels(std::uint8_t* out);
    void drawHud(std::uint8_t* out);
    double trackProgress(Vec2 p);
    DriverInput inputFor(const float* action);

    EnvConfig config_;
    std::shared_ptr<const LevelDef> level_;        ///< this episode's
    std::shared_ptr<const LevelDef> drawn_level_;  ///< the renderer's (colours randomised)
    bool random_ = false;
    std::optional<std::uint64_t> track_seed_;
    std::shared_ptr<const VehicleDef> vehicle_;  ///< this episode's (randomised)
    std::unique_ptr<World> world_;
    VehicleId agent_ = 0;
    std::vector<VehicleId> rivals_;
    std::vector<RaceDriver> drivers_;
    std::shared_ptr<const RaceCourse> course_;  ///< level_'s, for the opponents and the expert
    std::unique_ptr<RaceDriver> expert_;
    std::uint64_t expert_tick_ = 0;
    DriverInput expert_input_;
    std::uint64_t rng_ = 0;
    std::vector<float> low_, high_;

    // The lap's path for progress: points about 1 m apart, closed.
    std::vector<Vec2> path_;
    std::vector<double> path_s_;  ///< arc length at each point, m
    double path_length_ = 0.0;
    std::size_t path_index_ = 0;
    double path_last_s_ = 0.0;
    double pace_s_ = 0.0;
    int max_steps_ = 0;

    double progress_m_ = 0.0;
    double episode_reward_ = 0.0;
    int steps_ = 0;
    int wall_hits_ = 0;
    std::vector<double> lap_times_;
    bool reversing_ = false;
    bool stuck_ = false;
    std::vector<double> progress_history_;  ///< progress_m_ at each step, for the stuck check
    double yaw_rate_ = 0.0;

    std::unique_ptr<render::SceneRenderer> renderer_;  ///< pixel observations
    std::unique_ptr<render::SceneRenderer> viewer_;    ///< render() frames
    std::vector<std::uint8_t> frame_;
    InfoSnapshot final_info_;
};

/// A fixed pool of threads running one function over indices 0..n−1, the
/// calling thread taking part.
class ThreadPool {
public:
    explicit ThreadPool(unsigned threads);
    ~ThreadPool();
    /// f(0..n−1), on the workers too unless `serial` (then the caller alone).
    void run(std::size_t n, const std::function<void(std::size_t)>& f, bool serial = false);
    unsigned size() const { return static_cast<unsigned>(workers_.size()) + 1; }

private:
    void work();
    void drain();
    std::vector<std::thread> workers_;
    std::mutex mutex_;
    std::condition_variable wake_, done_;
    const std::function<void(std::size_t)>* job_ = nullptr;
    std::size_t n_ = 0;
    std::atomic<std::size_t> next_{0};
    std::size_t busy_ = 0;
    std::atomic<std::uint64_t> generation_{0};
    bool stop_ = false;
    std::atomic<bool> stop_flag_{false};  ///< stop_, for the spinning threads
    std::exception_ptr error_;  ///< the first a job threw, rethrown by run
};

/// The most threads a VectorRaceEnv takes (more than cores only queue).
constexpr unsigned kMaxEnvThreads = 64;
/// The most environments a VectorRaceEnv holds.
constexpr int kMaxEnvs = 100000;
/// The threads a VectorRaceEnv's pool has by default: one per core (at most
/// kMaxEnvThreads). With threads = 0 the env also picks, as it runs, whether
/// stepping on them beats the calling thread alone (VectorEnvCore: a pool
/// thread preempted in the middle of its share holds up the whole batch, so
/// on a loaded machine one thread can be faster).
unsigned defaultEnvThreads();
/// Bytes an environment of this configuration holds, about (its World,
/// its observations, its renderer): what VectorRaceEnv checks against
/// the memory there is before it makes any.
std::size_t envMemoryEstimate(const EnvConfig& config);

/// How a finished environment starts its next episode.
enum class Autoreset {
    NextStep,  ///< Gymnasium ≥ 1.0's default: the next step resets it (its action ignored)
    SameStep,  ///< Gymnasium 0.29's: reset in the step that finished it, the last obs in final_obs
};

/// N environments stepped together on a pool.
class VectorEnvCore {
public:
    /// threads 0: defaultEnvThreads(), used or not as measured (adaptive).
    VectorEnvCore(const std::vector<EnvConfig>& configs, unsigned threads, Autoreset mode);
    int numEnvs() const { return static_cast<int>(envs_.size()); }
    /// Environment i; std::out_of_range for a bad index.
    RaceEnvCore& env(long long i);
    /// Seeds seed + i for env i (none: each goes on with its generator).
    void reset(const ResetRequest& request, std::uint8_t* obs);
    /// actions: num_envs × actionSize floats; obs: num_envs × obsSize of the
    /// element type; final_obs the same, written for envs that finished
    /// (same-step mode); done[i] says which finished this step, reset_now[i]
    /// which were reset at its start (next-step mode: their reward 0).
    void step(const float* actions, std::uint8_t* obs, double* rewards, bool* terminated, bool* truncated,
              std::uint8_t* final_obs, bool* reset_now);
    std::size_t obsBytes() const { return obs_bytes_; }
    unsigned threads() const { return pool_.size(); }
    /// Threads the last step ran on (1 when the adaptive pool found one alone faster).
    unsigned activeThreads() const { return parallel_ ? pool_.size() : 1; }
    bool adaptive() const { return adaptive_; }
    Autoreset mode() const { return mode_; }

    ThreadGuard guard;

private:
    std::vector<std::unique_ptr<RaceEnvCore>> envs_;
    std::vector<char> pending_;  ///< finished last step, to reset at this one's start (next-step mode)
    ThreadPool pool_;
    Autoreset mode_;
    // The adaptive pool: every kProbeEvery steps a probe of kProbe steps,
    // the pool and the caller alone in turn; the way whose steps took less
    // time on average runs until the next probe. Timing decides only where
    // the work runs, never what it computes.
    bool adaptive_ = false;
    bool parallel_ = true;
    int probe_left_ = 0, since_probe_ = 0;
    double probe_us_[2] = {0.0, 0.0};  ///< this probe's time, caller alone [0] and pool [1], µs
    std::size_t obs_bytes_ = 0;
};

}  // namespace traction::python
