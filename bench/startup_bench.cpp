// Start-up as whole processes (issue 38): the process CPU (user + system, from
// wait4's rusage) of `traction --help` and of `traction run` on a one-tick
// replay, beside a bare Box2D program (bare_box2d.cpp). Each iteration spawns
// the program and waits for it; the counters are per process, ms. Figures in
// docs/performance.md, "Start-up".
//   build/bench/startup_bench [--benchmark_repetitions=5]
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

extern char** environ;

namespace {

// Runs argv to its end with stdout and stderr on /dev/null; its CPU, ms.
double processCpuMs(const std::vector<std::string>& argv) {
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
    pid_t pid = 0;
    if (posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ) != 0) {
        std::fprintf(stderr, "cannot run %s\n", args[0]);
        std::exit(2);
    }
    posix_spawn_file_actions_destroy(&actions);
    int status = 0;
    rusage usage{};
    wait4(pid, &status, 0, &usage);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        std::fprintf(stderr, "%s failed (status %d)\n", args[0], status);
        std::exit(2);
    }
    auto ms = [](const timeval& t) { return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_usec) * 1e-3; };
    return ms(usage.ru_utime) + ms(usage.ru_stime);
}

void runProcess(benchmark::State& state, const std::vector<std::string>& argv) {
    double cpu = 0;
    for (auto _ : state) cpu += processCpuMs(argv);
    state.counters["cpu_ms"] = benchmark::Counter(cpu / static_cast<double>(state.iterations()));
}

// A replay of one tick on city: what loading a level, a vehicle and a World costs.
std::string oneTickReplay() {
    const std::string path = "/tmp/traction_startup_one_tick.json";
    std::ofstream(path) << "{\"format\": \"traction-replay\", \"version\": 1, \"level\": \"" TRACTION_SOURCE_LEVELS_DIR
                           "/city.json\", \"tick_hz\": 60.0, \"ticks\": 1, \"cars\": [{\"vehicle\": \"buggy\", "
                           "\"spawn\": 0, \"inputs\": [{\"tick\": 0, \"throttle\": 1.0}]}]}\n";
    return path;
}

void BM_ProcessBareBox2D(benchmark::State& state) { runProcess(state, {TRACTION_BARE_BOX2D}); }
void BM_ProcessTractionHelp(benchmark::State& state) { runProcess(state, {TRACTION_CLI, "--help"}); }
void BM_ProcessTractionRunOneTick(benchmark::State& state) {
    runProcess(state, {TRACTION_CLI, "run", oneTickReplay(), "--quiet"});
}

}  // namespace

BENCHMARK(BM_ProcessBareBox2D)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_ProcessTractionHelp)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_ProcessTractionRunOneTick)->Unit(benchmark::kMillisecond)->MinTime(1.0);

BENCHMARK_MAIN();
