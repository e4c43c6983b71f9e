// The racing environment's C++ side for traction/env.py: the configuration,
// one environment, and N on a thread pool. Buffers are numpy arrays the
// Python side allocates once; the C++ writes into them with the GIL released.
#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>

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

// The writable, C-contiguous buffer of an array of at least `bytes` bytes.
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

py::dict envInfo(const RaceEnvCore& e) {
    py::dict d;
    const World& w = e.world();
    const VehicleState& s = w.state(e.agent());
    d["state_hash"] = hashToHex(w.stateHash());
    d["lap_times"] = e.lapTimes();
    py::list surfaces;
    for (const TyreState& t : s.tyres) surfaces.append(t.surface ? t.surface->name : std::string());
    d["surfaces"] = surfaces;
    d["progress_m"] = e.progressM();
    d["laps"] = w.progress(e.agent()).laps;
    d["next_checkpoint"] = w.progress(e.agent()).next_checkpoint;
    d["steps"] = e.steps();
    d["wall_hits"] = e.wallHits();
    d["episode_reward"] = e.episodeReward();
    d["speed_mps"] = s.speed_mps;
    return d;
}

}  // namespace

void bindEnv(py::module_& m) {
    py::class_<EnvConfig>(m, "EnvConfig", "RaceEnv's settings (see traction.RaceEnv for each).")
        .def(py::init([](const Level& level, const Vehicle& vehicle) {
                 EnvConfig c;
                 c.level = level.def;
                 c.vehicle = vehicle.def;
                 return c;
             }),
             py::arg("level"), py::arg("vehicle"))
        .def_readwrite("pixels", &EnvConfig::pixels)
        .def_readwrite("handbrake", &EnvConfig::handbrake)
        .def_readwrite("laps", &EnvConfig::laps)
        .def_readwrite("max_steps", &EnvConfig::max_steps)
        .def_readwrite("opponents", &EnvConfig::opponents)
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
        .def_readwrite("pixel_size", &EnvConfig::pixel_size)
        .def_readwrite("pixel_view_m", &EnvConfig::pixel_view_m)
        .def("obs_names", [](const EnvConfig& c) { return obsNames(c); },
             "The state vector's entries by name, in order.");

    py::class_<RaceEnvCore>(m, "RaceEnvCore", "One racing environment (use traction.RaceEnv).")
        .def(py::init<EnvConfig>(), py::arg("config"))
        .def_property_readonly("obs_size", &RaceEnvCore::obsSize)
        .def_property_readonly("action_size", &RaceEnvCore::actionSize)
        .def("reset",
             [](RaceEnvCore& e, std::optional<std::uint64_t> seed, py::array obs) {
                 void* out = obsBuffer(obs, e, 1);
                 py::gil_scoped_release release;
                 e.reset(seed, out);
             },
             py::arg("seed"), py::arg("obs"))
        .def("step",
             [](RaceEnvCore& e, const Actions& action, py::array obs) {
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
        .def("info", &envInfo)
        .def("state", [](const RaceEnvCore& e) { return e.world().state(e.agent()); })
        .def("state_hash", [](const RaceEnvCore& e) { return hashToHex(e.world().stateHash()); })
        .def_property_readonly("steps", &RaceEnvCore::steps)
        .def_property_readonly("progress_m", &RaceEnvCore::progressM);

    py::class_<VectorEnvCore>(m, "VectorEnvCore", "N racing environments on a thread pool (use traction.VectorRaceEnv).")
        .def(py::init([](int n, const EnvConfig& c, unsigned threads) {
                 if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
                 return new VectorEnvCore(n, c, threads);
             }),
             py::arg("num_envs"), py::arg("config"), py::arg("threads") = 0)
        .def_property_readonly("num_envs", &VectorEnvCore::numEnvs)
        .def_property_readonly("threads", &VectorEnvCore::threads)
        .def("reset",
             [](VectorEnvCore& v, std::optional<std::uint64_t> seed, py::array obs) {
                 auto* out = static_cast<std::uint8_t*>(obsBuffer(obs, v.env(0), static_cast<std::size_t>(v.numEnvs())));
                 py::gil_scoped_release release;
                 v.reset(seed, out);
             },
             py::arg("seed"), py::arg("obs"))
        .def("step",
             [](VectorEnvCore& v, const Actions& actions, py::array obs, py::array rewards, py::array terminated,
                py::array truncated, py::array final_obs) {
                 const std::size_t n = static_cast<std::size_t>(v.numEnvs());
                 if (static_cast<std::size_t>(actions.size()) != n * static_cast<std::size_t>(v.env(0).actionSize()))
                     throw std::invalid_argument("actions: (num_envs, " + std::to_string(v.env(0).actionSize()) + ")");
                 auto* o = static_cast<std::uint8_t*>(obsBuffer(obs, v.env(0), n));
                 auto* fo = static_cast<std::uint8_t*>(obsBuffer(final_obs, v.env(0), n));
                 double* r = buffer<double>(rewards, n, "rewards");
                 bool* te = buffer<bool>(terminated, n, "terminated");
                 bool* tr = buffer<bool>(truncated, n, "truncated");
                 py::gil_scoped_release release;
                 v.step(actions.data(), o, r, te, tr, fo);
             },
             py::arg("actions"), py::arg("obs"), py::arg("rewards"), py::arg("terminated"), py::arg("truncated"),
             py::arg("final_obs"))
        .def("info", [](VectorEnvCore& v, int i) { return envInfo(v.env(i)); }, py::arg("index"))
        .def("state_hash", [](VectorEnvCore& v, int i) { return hashToHex(v.env(i).world().stateHash()); },
             py::arg("index"));
}

}  // namespace traction::python
