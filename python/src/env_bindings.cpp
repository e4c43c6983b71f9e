// The racing environment's C++ side for traction/env.py: the configuration,
// one environment, and N on a thread pool. Buffers are numpy arrays the
// Python side allocates once; the C++ writes into them with the GIL released.
// Each call holds the environment's ThreadGuard: a second Python thread in
// the same environment gets RuntimeError instead of racing the first.
#include <cstdio>
#include <cstring>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>

#include <sys/resource.h>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "race_env.hpp"
#include "traction/replay.hpp"
#include "vec2_caster.hpp"

namespace py = pybind11;

namespace traction::python {

namespace {

// The writable, C-contiguous buffer of an array of `count` elements.
template <typename T>
T* buffer(py::array& a, std::size_t count, const char* what) {
    if (!py::isinstance<py::array_t<T>>(a) || !(a.flags() & py::array::c_style) || !a.writeable())
        throw std::invalid_argument(std::string(what) + ": a writable C-contiguous array of the right dtype");
    if (static_cast<std::size_t>(a.size()) != count)
        throw std::invalid_argument(std::string(what) + ": " + std::to_string(count) + " elements, got " +
                                    std::to_string(a.size()));
    return static_cast<T*>(a.mutable_data());
}

void* obsBuffer(py::array& a, const RaceEnvCore& env, std::size_t n_envs) {
    const std::size_t n = static_cast<std::size_t>(env.obsSize()) * n_envs;
    if (env.config().pixels) return buffer<std::uint8_t>(a, n, "obs");
    return buffer<float>(a, n, "obs");
}

using Actions = py::array_t<float, py::array::c_style | py::array::forcecast>;

py::dict infoDict(const InfoSnapshot& i) {
    py::dict d;
    if (!i.valid) return d;
    d["state_hash"] = hashToHex(i.state_hash);
    d["lap_times"] = i.lap_times;
    py::list surfaces;
    for (const std::string& name : i.surfaces) surfaces.append(name);
    d["surfaces"] = surfaces;
    d["progress_m"] = i.progress_m;
    d["laps"] = i.laps;
    d["next_checkpoint"] = i.next_checkpoint;
    d["steps"] = i.steps;
    d["max_steps"] = i.max_steps;
    d["wall_hits"] = i.wall_hits;
    d["episode_reward"] = i.episode_reward;
    d["speed_mps"] = i.speed_mps;
    d["stuck"] = i.stuck;
    d["reversing"] = i.reversing;
    d["level"] = i.level;
    if (i.track_seed) d["track_seed"] = *i.track_seed;
    return d;
}

py::dict envInfo(const RaceEnvCore& e) { return infoDict(e.snapshot()); }

ResetRequest request(std::optional<std::uint64_t> seed, const py::object& level, bool random,
                     std::optional<std::uint64_t> track_seed) {
    ResetRequest r;
    r.seed = seed;
    if (!level.is_none()) r.level = level.cast<Level>().def;
    r.random = random;
    r.track_seed = track_seed;
    return r;
}

// Bytes the process may still take: the system's available memory, and the
// address-space limit (ulimit -v) less what the process maps now.
std::size_t availableMemory() {
    std::size_t available = SIZE_MAX;
    std::ifstream meminfo("/proc/meminfo");
    std::string key;
    std::size_t kb = 0;
    std::string unit;
    while (meminfo >> key >> kb >> unit)
        if (key == "MemAvailable:") available = kb * 1024;
    rlimit limit{};
    if (getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY) {
        std::ifstream status("/proc/self/status");
        std::string line;
        std::size_t vm = 0;
        while (std::getline(status, line))
            if (line.rfind("VmSize:", 0) == 0) vm = std::stoull(line.substr(7)) * 1024;
        const std::size_t cap = static_cast<std::size_t>(limit.rlim_cur);
        available = std::min(available, cap > vm ? cap - vm : 0);
    }
    return available;
}

py::array_t<std::uint8_t> frameArray(RaceEnvCore& e) {
    std::vector<std::uint8_t> rgb;
    {
        py::gil_scoped_release release;
        e.renderFrame(rgb);
    }
    py::array_t<std::uint8_t> out({e.config().render_height, e.config().render_width, 3});
    std::memcpy(out.mutable_data(), rgb.data(), rgb.size());
    return out;
}

}  // namespace

void bindEnv(py::module_& m) {
    py::class_<EnvConfig>(m, "EnvConfig", "RaceEnv's settings (see traction.RaceEnv for each).")
        .def(py::init([](const py::object& level, const Vehicle& vehicle) {
                 EnvConfig c;
                 if (level.is_none()) c.random_level = true;
                 else c.level = level.cast<Level>().def;
                 c.vehicle = vehicle.def;
                 return c;
             }),
             py::arg("level"), py::arg("vehicle"), "level None: a generated track each episode.")
        .def_readwrite("random_level", &EnvConfig::random_level)
        .def_property("style", [](const EnvConfig& c) { return std::string(trackStyleName(c.style)); },
                      [](EnvConfig& c, const std::string& s) {
                          const auto style = trackStyleFromName(s);
                          if (!style) throw py::value_error("style must be 'circuit', 'rally' or 'city', got '" + s + "'");
                          c.style = *style;
                      })
        .def_readwrite("track_length_m", &EnvConfig::track_length_m)
        .def_readwrite("pixels", &EnvConfig::pixels)
        .def_readwrite("handbrake", &EnvConfig::handbrake)
        .def_readwrite("discrete", &EnvConfig::discrete)
        .def_readwrite("discrete_reverse", &EnvConfig::discrete_reverse)
        .def_readwrite("laps", &EnvConfig::laps)
        .def_readwrite("max_steps", &EnvConfig::max_steps)
        .def_readwrite("max_seconds", &EnvConfig::max_seconds)
        .def_readwrite("stuck_seconds", &EnvConfig::stuck_seconds)
        .def_readwrite("opponents", &EnvConfig::opponents)
        .def_readwrite("opponent_skill_lo", &EnvConfig::opponent_skill_lo)
        .def_readwrite("opponent_skill_hi", &EnvConfig::opponent_skill_hi)
        .def_readwrite("ticks_per_step", &EnvConfig::ticks_per_step)
        .def_readwrite("tick_hz", &EnvConfig::tick_hz)
        .def_readwrite("num_rays", &EnvConfig::num_rays)
        .def_readwrite("ray_fov_deg", &EnvConfig::ray_fov_deg)
        .def_readwrite("ray_length_m", &EnvConfig::ray_length_m)
        .def_readwrite("randomize_start", &EnvConfig::randomize_start)
        .def_readwrite("start_jitter_m", &EnvConfig::start_jitter_m)
        .def_readwrite("start_jitter_rad", &EnvConfig::start_jitter_rad)
        .def_readwrite("progress_weight", &EnvConfig::progress_weight)
        .def_readwrite("time_cost", &EnvConfig::time_cost)
        .def_readwrite("wall_penalty", &EnvConfig::wall_penalty)
        .def_readwrite("randomize_grip", &EnvConfig::randomize_grip)
        .def_readwrite("randomize_mass", &EnvConfig::randomize_mass)
        .def_readwrite("randomize_power", &EnvConfig::randomize_power)
        .def_readwrite("randomize_tyre_peak", &EnvConfig::randomize_tyre_peak)
        .def_readwrite("randomize_colors", &EnvConfig::randomize_colors)
        .def_readwrite("pixel_size", &EnvConfig::pixel_size)
        .def_readwrite("pixel_view_m", &EnvConfig::pixel_view_m)
        .def_readwrite("pixel_car_y", &EnvConfig::pixel_car_y)
        .def_readwrite("pixel_hud", &EnvConfig::pixel_hud)
        .def_readwrite("render_width", &EnvConfig::render_width)
        .def_readwrite("render_height", &EnvConfig::render_height)
        .def("check", &checkConfig, "Raises ValueError naming the first option out of range.")
        .def("obs_names", [](const EnvConfig& c) { return obsNames(c); },
             "The state vector's entries by name, in order.")
        .def("obs_bounds",
             [](const EnvConfig& c) {
                 std::vector<float> lo, hi;
                 obsBounds(c, lo, hi);
                 return py::make_tuple(lo, hi);
             },
             "The state vector's (low, high) bounds, each entry's; observations are clipped to them.")
        .def("memory_estimate", &envMemoryEstimate, "Bytes one environment of this configuration holds, about.");

    m.def("generate_level",
          [](std::uint64_t seed, const std::string& style, double length_m) {
              const auto s = trackStyleFromName(style);
              if (!s) throw py::value_error("style must be 'circuit', 'rally' or 'city', got '" + style + "'");
              GenerateOptions o;
              o.seed = seed;
              o.style = *s;
              o.length_m = length_m;
              std::shared_ptr<const LevelDef> def;
              {
                  py::gil_scoped_release release;
                  def = std::make_shared<const LevelDef>(generateLevel(o));
              }
              return Level{def, "generated:" + style + ":" + std::to_string(seed)};
          },
          py::arg("seed"), py::arg("style") = "circuit", py::arg("length_m") = 0.0,
          "A generated level, as `traction generate` writes it: the same seed, the same level on every machine.");
    m.def("ai_lap",
          [](const Level& level, const Vehicle& vehicle, double max_seconds, double skill) -> py::object {
              if (!(max_seconds > 0.0 && max_seconds <= 36000.0)) throw py::value_error("max_seconds within (0, 36000]");
              if (!(skill >= 0.0 && skill <= 1.0)) throw py::value_error("skill within 0..1");
              double lap = -1.0;
              {
                  py::gil_scoped_release release;
                  World world(level.def, WorldConfig{});
                  const VehicleId id = world.addVehicle(vehicle.def, world.spawnPose(0));
                  RaceDriverConfig dc;
                  dc.skill = skill;
                  RaceDriver driver(computeCourse(*level.def, *vehicle.def), dc);
                  const auto ticks = static_cast<std::uint64_t>(max_seconds / world.dt());
                  for (std::uint64_t t = 0; t < ticks && world.progress(id).laps < 1; ++t) {
                      world.setInput(id, driver.drive(world, id));
                      world.step();
                  }
                  if (world.progress(id).laps >= 1) lap = static_cast<double>(world.tick()) * world.dt();
              }
              return lap < 0.0 ? py::none() : py::cast(lap);
          },
          py::arg("level"), py::arg("vehicle"), py::arg("max_seconds") = 300.0, py::arg("skill") = 1.0,
          "One AI car (RaceDriver) from spawn 0: the time of its first lap, s, or None within max_seconds (the GIL released).");
    m.def("default_env_threads", &defaultEnvThreads,
          "The threads VectorRaceEnv(threads=0)'s pool has: one per core (it then measures whether they beat one alone).");

    py::class_<RaceEnvCore>(m, "RaceEnvCore", "One racing environment (use traction.RaceEnv).")
        .def(py::init<EnvConfig>(), py::arg("config"))
        .def_property_readonly("obs_size", &RaceEnvCore::obsSize)
        .def_property_readonly("action_size", &RaceEnvCore::actionSize)
        .def_property_readonly("discrete_actions", &RaceEnvCore::discreteActions)
        .def_property_readonly("max_steps", &RaceEnvCore::maxSteps)
        .def_property_readonly("pace_s", &RaceEnvCore::pace)
        .def_property_readonly("track_seed", &RaceEnvCore::trackSeed)
        .def_property_readonly("started", &RaceEnvCore::started)
        .def_property_readonly("level",
             [](const RaceEnvCore& e) -> py::object {
                 if (!e.level()) return py::none();
                 return py::cast(Level{e.level(), e.trackSeed() ? "generated:" + std::string(trackStyleName(e.config().style)) +
                                                                       ":" + std::to_string(*e.trackSeed())
                                                                 : e.level()->name});
             })
        .def("reset",
             [](RaceEnvCore& e, std::optional<std::uint64_t> seed, py::array obs, const py::object& level, bool random,
                std::optional<std::uint64_t> track_seed) {
                 ThreadGuard::Hold hold(e.guard, "RaceEnv");
                 void* out = obsBuffer(obs, e, 1);
                 const ResetRequest r = request(seed, level, random, track_seed);
                 py::gil_scoped_release release;
                 e.reset(r, out);
             },
             py::arg("seed"), py::arg("obs"), py::arg("level") = py::none(), py::arg("random") = false,
             py::arg("track_seed") = py::none())
        .def("step",
             [](RaceEnvCore& e, const Actions& action, py::array obs) {
                 ThreadGuard::Hold hold(e.guard, "RaceEnv");
                 if (static_cast<int>(action.size()) != e.actionSize())
                     throw std::invalid_argument("action: " + std::to_string(e.actionSize()) + " values, got " +
                                                 std::to_string(action.size()));
                 void* out = obsBuffer(obs, e, 1);
                 StepResult r;
                 {
                     py::gil_scoped_release release;
                     r = e.step(action.data(), out);
                 }
                 return py::make_tuple(r.reward, r.terminated, r.truncated);
             },
             py::arg("action"), py::arg("obs"))
        .def("expert_action",
             [](RaceEnvCore& e) {
                 ThreadGuard::Hold hold(e.guard, "RaceEnv");
                 py::array_t<float> out(e.actionSize());
                 float* p = out.mutable_data();
                 {
                     py::gil_scoped_release release;
                     e.expertAction(p);
                 }
                 return out;
             })
        .def("render",
             [](RaceEnvCore& e) {
                 ThreadGuard::Hold hold(e.guard, "RaceEnv");
                 return frameArray(e);
             })
        .def("info",
             [](RaceEnvCore& e) {
                 ThreadGuard::Hold hold(e.guard, "RaceEnv");
                 return envInfo(e);
             })
        .def("state",
             [](RaceEnvCore& e) {
                 ThreadGuard::Hold hold(e.guard, "RaceEnv");
                 if (!e.started()) throw std::logic_error("RaceEnv: state before reset");
                 return ownedState(e.world().state(e.agent()));
             })
        .def("state_hash",
             [](RaceEnvCore& e) {
                 ThreadGuard::Hold hold(e.guard, "RaceEnv");
                 if (!e.started()) throw std::logic_error("RaceEnv: state_hash before reset");
                 return hashToHex(e.world().stateHash());
             })
        .def_property_readonly("steps", &RaceEnvCore::steps)
        .def_property_readonly("progress_m", &RaceEnvCore::progressM);

    py::class_<VectorEnvCore>(m, "VectorEnvCore", "N racing environments on a thread pool (use traction.VectorRaceEnv).")
        .def(py::init([](const std::vector<EnvConfig>& configs, unsigned threads, const std::string& mode) {
                 if (threads > kMaxEnvThreads)
                     throw py::value_error("threads within 0..64 (0: " + std::to_string(defaultEnvThreads()) +
                                           " here), got " + std::to_string(threads));
                 if (mode != "next_step" && mode != "same_step")
                     throw py::value_error("autoreset_mode 'next_step' or 'same_step', got '" + mode + "'");
                 if (configs.empty() || configs.size() > static_cast<std::size_t>(kMaxEnvs))
                     throw py::value_error("num_envs within 1..100000, got " + std::to_string(configs.size()));
                 std::size_t need = 0;
                 for (const EnvConfig& c : configs) need += envMemoryEstimate(c);
                 const std::size_t have = availableMemory();
                 if (need > have) {
                     const std::string msg = "VectorRaceEnv: " + std::to_string(configs.size()) + " envs need about " +
                                             std::to_string(need >> 20) + " MB, but only " + std::to_string(have >> 20) +
                                             " MB are available";
                     PyErr_SetString(PyExc_MemoryError, msg.c_str());
                     throw py::error_already_set();
                 }
                 py::gil_scoped_release release;
                 return new VectorEnvCore(configs, threads, mode == "next_step" ? Autoreset::NextStep : Autoreset::SameStep);
             }),
             py::arg("configs"), py::arg("threads") = 0, py::arg("autoreset_mode") = "next_step")
        .def_property_readonly("num_envs", &VectorEnvCore::numEnvs)
        .def_property_readonly("threads", &VectorEnvCore::threads)
        .def_property_readonly("active_threads", &VectorEnvCore::activeThreads)
        .def_property_readonly("adaptive", &VectorEnvCore::adaptive)
        .def("reset",
             [](VectorEnvCore& v, std::optional<std::uint64_t> seed, py::array obs, const py::object& level, bool random,
                std::optional<std::uint64_t> track_seed) {
                 ThreadGuard::Hold hold(v.guard, "VectorRaceEnv");
                 auto* out = static_cast<std::uint8_t*>(obsBuffer(obs, v.env(0), static_cast<std::size_t>(v.numEnvs())));
                 const ResetRequest r = request(seed, level, random, track_seed);
                 py::gil_scoped_release release;
                 v.reset(r, out);
             },
             py::arg("seed"), py::arg("obs"), py::arg("level") = py::none(), py::arg("random") = false,
             py::arg("track_seed") = py::none())
        .def("step",
             [](VectorEnvCore& v, const Actions& actions, py::array obs, py::array rewards, py::array terminated,
                py::array truncated, py::array final_obs, py::array reset_now) {
                 ThreadGuard::Hold hold(v.guard, "VectorRaceEnv");
                 const std::size_t n = static_cast<std::size_t>(v.numEnvs());
                 if (static_cast<std::size_t>(actions.size()) != n * static_cast<std::size_t>(v.env(0).actionSize()))
                     throw std::invalid_argument("actions: (num_envs, " + std::to_string(v.env(0).actionSize()) + ")");
                 auto* o = static_cast<std::uint8_t*>(obsBuffer(obs, v.env(0), n));
                 auto* fo = static_cast<std::uint8_t*>(obsBuffer(final_obs, v.env(0), n));
                 double* r = buffer<double>(rewards, n, "rewards");
                 bool* te = buffer<bool>(terminated, n, "terminated");
                 bool* tr = buffer<bool>(truncated, n, "truncated");
                 bool* rn = buffer<bool>(reset_now, n, "reset_now");
                 py::gil_scoped_release release;
                 v.step(actions.data(), o, r, te, tr, fo, rn);
             },
             py::arg("actions"), py::arg("obs"), py::arg("rewards"), py::arg("terminated"), py::arg("truncated"),
             py::arg("final_obs"), py::arg("reset_now"))
        .def("info",
             [](VectorEnvCore& v, long long i) {
                 ThreadGuard::Hold hold(v.guard, "VectorRaceEnv");
                 return envInfo(v.env(i));
             },
             py::arg("index"))
        .def("final_info",
             [](VectorEnvCore& v, long long i) {
                 ThreadGuard::Hold hold(v.guard, "VectorRaceEnv");
                 return infoDict(v.env(i).finalInfo());
             },
             py::arg("index"), "The info at the end of env i's last finished episode (same-step mode).")
        .def("expert_actions",
             [](VectorEnvCore& v) {
                 ThreadGuard::Hold hold(v.guard, "VectorRaceEnv");
                 const int n = v.numEnvs(), a = v.env(0).actionSize();
                 py::array_t<float> out({n, a});
                 float* p = out.mutable_data();
                 py::gil_scoped_release release;
                 for (int i = 0; i < n; ++i) v.env(i).expertAction(p + static_cast<std::size_t>(i) * a);
                 return out;
             })
        .def("level",
             [](VectorEnvCore& v, long long i) -> py::object {
                 ThreadGuard::Hold hold(v.guard, "VectorRaceEnv");
                 RaceEnvCore& e = v.env(i);
                 if (!e.level()) return py::none();
                 return py::cast(Level{e.level(), e.level()->name});
             },
             py::arg("index"))
        .def("state_hash",
             [](VectorEnvCore& v, long long i) {
                 ThreadGuard::Hold hold(v.guard, "VectorRaceEnv");
                 RaceEnvCore& e = v.env(i);
                 if (!e.started()) throw std::logic_error("VectorRaceEnv: state_hash before reset");
                 return hashToHex(e.world().stateHash());
             },
             py::arg("index"));
}

}  // namespace traction::python
