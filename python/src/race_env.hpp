#pragma once
// The racing environment's C++ side (traction.RaceEnv, traction.VectorRaceEnv;
// docs/python.md, "RaceEnv"): a World of one level with the agent's car (and
// AI opponents), CarRacing-style actions in, a float32 state vector or a
// 96×96×3 heading-up picture out, the reward worked out per step. No Python
// here: the bindings hand it numpy buffers, and VectorEnv steps many on a
// thread pool.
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
#include "traction/race_driver.hpp"
#include "traction/render/scene_renderer.hpp"
#include "traction/vehicle_def.hpp"
#include "traction/world.hpp"

namespace traction::python {

struct EnvConfig {
    std::shared_ptr<const LevelDef> level;
    std::shared_ptr<const VehicleDef> vehicle;
    bool pixels = false;          ///< observations: false the state vector, true 96×96×3 pixels
    bool handbrake = false;       ///< a fourth action, handbrake 0..1
    int laps = 1;                 ///< terminated after this many laps
    int max_steps = 3000;         ///< truncated after this many steps
    int opponents = 0;            ///< AI cars (RaceDriver) at spawns 1..n
    int ticks_per_step = 1;       ///< World ticks per env step (the action held)
    double tick_hz = 60.0;
    int num_rays = 9;             ///< range finders
    double ray_fov_deg = 180.0;   ///< spread evenly over this, centred ahead
    double ray_length_m = 50.0;
    bool randomize_start = true;  ///< the spawn moved and turned a little, by the seed
    double start_jitter_m = 1.0;  ///< at most this far sideways and along, m
    double start_jitter_rad = 0.1;
    // Reward per step: progress_weight × metres along the lap (backwards
    // counts negative) − time_cost − wall_penalty × impacts with walls and
    // obstacles that began in the step.
    double progress_weight = 1.0;
    double time_cost = 0.05;
    double wall_penalty = 5.0;
    // Pixels.
    int pixel_size = 96;
    double pixel_view_m = 48.0;   ///< world shown across the picture, m
};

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

/// What a step gives besides the observation.
struct StepResult {
    double reward = 0.0;
    bool terminated = false;
    bool truncated = false;
};

class RaceEnvCore {
public:
    explicit RaceEnvCore(EnvConfig config);
    ~RaceEnvCore();

    int obsSize() const;  ///< floats (state) or bytes (pixels)
    int actionSize() const { return config_.handbrake ? 4 : 3; }
    const EnvConfig& config() const { return config_; }

    /// A new episode: a fresh World; seed reseeds the generator (else it goes on).
    void reset(std::optional<std::uint64_t> seed, void* obs);
    /// One step: action[actionSize()] (steer −1..1, gas 0..1, brake 0..1
    /// [, handbrake 0..1]), the observation written to obs.
    StepResult step(const float* action, void* obs);

    const World& world() const { return *world_; }
    VehicleId agent() const { return agent_; }
    int steps() const { return steps_; }
    double progressM() const { return progress_m_; }
    double episodeReward() const { return episode_reward_; }
    const std::vector<double>& lapTimes() const { return lap_times_; }
    int wallHits() const { return wall_hits_; }

private:
    void observe(void* obs);
    void observeState(float* out);
    void observePixels(std::uint8_t* out);
    double trackProgress(Vec2 p);

    EnvConfig config_;
    std::unique_ptr<World> world_;
    VehicleId agent_ = 0;
    std::vector<VehicleId> rivals_;
    std::vector<RaceDriver> drivers_;
    std::shared_ptr<const RaceCourse> course_;
    std::uint64_t rng_ = 0;

    // The lap's path for progress: points about 1 m apart, closed.
    std::vector<Vec2> path_;
    std::vector<double> path_s_;  ///< arc length at each point, m
    double path_length_ = 0.0;
    std::size_t path_index_ = 0;
    double path_last_s_ = 0.0;

    double progress_m_ = 0.0;
    double episode_reward_ = 0.0;
    int steps_ = 0;
    int wall_hits_ = 0;
    std::vector<double> lap_times_;

    std::unique_ptr<render::SceneRenderer> renderer_;
    std::vector<std::uint8_t> frame_;
};

/// A fixed pool of threads running one function over indices 0..n−1, the
/// calling thread taking part.
class ThreadPool {
public:
    explicit ThreadPool(unsigned threads);
    ~ThreadPool();
    void run(std::size_t n, const std::function<void(std::size_t)>& f);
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

/// N environments stepped together on a pool; a finished one is reset at
/// once (its last observation kept in final_obs), as Gymnasium's vector envs do.
class VectorEnvCore {
public:
    VectorEnvCore(int num_envs, const EnvConfig& config, unsigned threads);
    int numEnvs() const { return static_cast<int>(envs_.size()); }
    RaceEnvCore& env(int i) { return *envs_[static_cast<std::size_t>(i)]; }
    /// Seeds seed + i for env i (none: each goes on with its generator).
    void reset(std::optional<std::uint64_t> seed, std::uint8_t* obs);
    /// actions: num_envs × actionSize floats; obs: num_envs × obsSize of the
    /// element type; final_obs the same, written for envs that finished.
    void step(const float* actions, std::uint8_t* obs, double* rewards, bool* terminated, bool* truncated,
              std::uint8_t* final_obs);
    std::size_t obsBytes() const { return obs_bytes_; }
    unsigned threads() const { return pool_.size(); }

private:
    std::vector<std::unique_ptr<RaceEnvCore>> envs_;
    ThreadPool pool_;
    std::size_t obs_bytes_ = 0;
};

}  // namespace traction::python
