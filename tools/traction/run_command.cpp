// `traction run REPLAY.json… [--summary OUT.json] [--telemetry OUT.csv] [--jobs N]
// [--max-cars N] [--max-seconds S] [--neutral] [--synctest N] [--save-state TICK FILE]
// [--resume FILE] [--hashes FILE]`: plays replays headless and prints their
// summaries (the last five: one replay, in WorldConfig::neutral_saves; run_state.cpp); a car or prop the World had to hold (its state went non-finite)
// fails the run (exit 1) with the tick and the car, also on stderr. The two
// limits raise ReplayLimits (docs/limits.md). With several replays the
// work is spread over the cores; --summary then writes a JSON array and
// --telemetry names a folder that gets one CSV per replay.
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <new>
#include <optional>
#include <sstream>
#include <mutex>
#include <thread>

#include "cli_args.hpp"
#include "progress_line.hpp"
#include "commands.hpp"
#include "traction/atomic_file.hpp"
#include "traction/replay.hpp"
#include "traction/replay_runner.hpp"

namespace fs = std::filesystem;

namespace traction::cli {

namespace {

struct Job {
    std::string path;
    std::string error;  ///< bad input: the message (exit 2)
    RunSummary summary;
    bool ran = false;
    int exit_code = 2;          ///< when it did not run: 2 bad input, 1 the sync test diverged
    std::string resumed;        ///< --resume: what is printed instead of a summary
    std::string synctest;       ///< --synctest: its pass line
    std::optional<std::uint64_t> state_hash;  ///< the state options' run's end
};

// Atomically: a failure leaves the old file whole (issue 24).
bool writeFile(const std::string& path, const std::string& text, std::string& error) {
    return writeFileAtomically(path, text, error);
}

}  // namespace

const char* const kRunUsage =
    "usage: traction run REPLAY... [options]\n"
    "  (a REPLAY is a replay file or a bundled replay's name: traction list replays)\n"
    "  plays replays headless and prints each car's summary and the expect checks;\n"
    "  exit 1 when an expectation fails or the world went non-finite, 2 on bad input;\n"
    "  a bundled replay is named without a path (traction run city_lap)\n"
    "  --summary OUT.json   the summary as JSON (an array with several replays)\n"
    "  --telemetry OUT.csv  a row a tick a car (a folder, one CSV a replay, with several)\n"
    "  --jobs N             replays played at once (default: one a core)\n"
    "  --quiet              no summaries, only failures\n"
    "  --max-cars N         allow replays of up to N cars (default 256)\n"
    "  --max-seconds S      allow replays of up to S simulated seconds (default 3600)\n"
    "  --neutral            play with neutral saves (WorldConfig::neutral_saves), as\n"
    "                       the options below always do: other hashes than without\n"
    "  --synctest N         one replay: save every tick, roll back N ticks after each\n"
    "                       and play them again; prints \"synctest N: passed, T ticks\",\n"
    "                       or exits 1 naming the first tick whose hash differs and\n"
    "                       the car and field\n"
    "  --save-state TICK FILE  one replay: write the state bytes after TICK ticks\n"
    "  --resume FILE        one replay: start from state bytes of its run (refused\n"
    "                       when of another), play the rest as a plain run does\n"
    "  --hashes FILE        one replay: the state hash after every tick, a line each\n";

int runCommand(const Args& args) {
    std::vector<std::string> replays;
    std::string summary_path, telemetry_path;
    unsigned jobs = std::max(1u, std::thread::hardware_concurrency());
    bool quiet = false;
    bool neutral = false;
    StateOptions state;
    ReplayLimits limits;
    ArgCursor arg(args);
    while (arg.next()) {
        const std::string& a = arg.current();
        if (a == "--summary") summary_path = arg.value();
        else if (a == "--telemetry") telemetry_path = arg.value();
        else if (a == "--jobs") jobs = static_cast<unsigned>(parseInteger(a, arg.value(), 1, 256));
        else if (a == "--quiet") quiet = true;
        else if (a == "--max-cars") limits.max_cars = static_cast<std::size_t>(parseInteger(a, arg.value(), 1, 100000));
        else if (a == "--max-seconds") limits.max_seconds = parseNumber(a, arg.value(), 1.0, 1e7);
        else if (a == "--neutral") neutral = true;
        else if (a == "--synctest") state.synctest = static_cast<int>(parseInteger(a, arg.value(), 1, 600));
        else if (a == "--save-state") {
            state.save_state_tick = static_cast<std::uint64_t>(parseInteger(a, arg.value(), 0, 1LL << 40));
            state.save_state_file = arg.value();
        } else if (a == "--resume") state.resume = arg.value();
        else if (a == "--hashes") state.hashes_file = arg.value();
        else if (arg.isOption()) throw UsageError("unknown option \"" + a + "\"");
        else replays.push_back(a);
    }
    if (replays.empty()) throw UsageError("run needs at least one REPLAY.json");
    const bool many = replays.size() > 1;
    if (state.any() && many)
        throw UsageError("--synctest, --save-state, --resume and --hashes play one replay, not " +
                         std::to_string(replays.size()));
    if (state.any()) neutral = true;
    WorldConfig config;
    config.neutral_saves = neutral;
    if (many && !telemetry_path.empty()) {
        // One CSV per replay, named by its file name: two with the same name
        // would write one file from two threads.
        for (std::size_t i = 0; i < replays.size(); ++i)
            for (std::size_t j = 0; j < i; ++j)
                if (fs::path(replays[i]).stem() == fs::path(replays[j]).stem())
                    throw UsageError("--telemetry with several replays names each CSV after its replay, but " +
                                     replays[j] + " and " + replays[i] + " would both write " +
                                     fs::path(replays[i]).stem().string() + ".csv");
        std::error_code ec;
        fs::create_directories(telemetry_path, ec);
        if (ec) {
            std::fprintf(stderr, "traction run: %s: cannot create folder: %s\n",
                         telemetry_path.c_str(), ec.message().c_str());
            return 2;
        }
    }

    std::vector<Job> work(replays.size());
    for (std::size_t i = 0; i < replays.size(); ++i) work[i].path = replays[i];
    std::atomic<std::size_t> next{0}, finished{0};
    ProgressLine progress("run");
    std::mutex progress_mutex;
    auto worker = [&] {
        for (std::size_t i; (i = next++) < work.size(); ++finished) {
            if (many) {
                const std::lock_guard<std::mutex> lock(progress_mutex);
                progress.text(std::to_string(finished.load()) + " of " + std::to_string(work.size()) + " replays");
            }
            Job& j = work[i];
            try {
                const ReplayDef r = loadReplay(j.path, limits);  // a bundled name too
                if (state.any()) {
                    std::uint64_t final_hash = 0, played = 0;
                    const int rc = runStateOptions(j.path, r, state, final_hash, j.error, &played);
                    if (rc != 0) {
                        j.exit_code = rc;
                        if (j.error.empty()) j.error = j.path + ": --synctest diverged";
                        continue;
                    }
                    if (state.synctest > 0)
                        j.synctest = "synctest " + std::to_string(state.synctest) + ": passed, " + std::to_string(played) +
                                     " ticks\n";
                    if (!state.resume.empty())
                        // The resumed run's end, then its summary as a plain run's.
                        j.resumed = j.path + ": resumed from " + state.resume + ", " + std::to_string(r.ticks) +
                                    " ticks, state hash " + hashToHex(final_hash) + "\n";
                    j.state_hash = final_hash;
                }
                // The plain run's summary, telemetry, expect and finite checks
                // and exit codes, also for the state options: with --resume
                // the resumed run (above) must end at this run's hash, or
                // the run fails (exit 1, below).
                const auto play = [&](TelemetryWriter* tw) { return runReplay(r, tw, config); };
                if (telemetry_path.empty()) {
                    j.summary = play(nullptr);
                } else {
                    const std::string csv =
                        many ? (fs::path(telemetry_path) / (fs::path(j.path).stem().string() + ".csv")).string()
                             : telemetry_path;
                    // Through the atomic writer (issue 24): the old CSV stays
                    // whole until the new one is complete on disk.
                    AtomicFile file;
                    if (std::string error; !file.open(csv, error)) {
                        j.error = error;
                        continue;
                    }
                    std::ofstream out(file.writePath(), std::ios::binary);
                    if (!out) {
                        j.error = csv + ": cannot write telemetry (the old file is unchanged)";
                        continue;
                    }
                    TelemetryWriter tw(out);
                    j.summary = play(&tw);
                    out.close();
                    if (std::string error; !file.commit(error, !out.fail(), "error writing telemetry"))
                        j.error = error;
                }
                j.ran = j.error.empty();
            } catch (const std::bad_alloc&) {
                // The input asked for more memory than there is: its name, not "std::bad_alloc".
                j.error = j.path + ": out of memory playing it (a smaller replay, or more memory)";
            } catch (const std::exception& e) {
                j.error = e.what();
            }
        }
    };
    std::vector<std::thread> threads;
    const unsigned n_threads = std::min<unsigned>(jobs, static_cast<unsigned>(work.size()));
    for (unsigned t = 1; t < n_threads; ++t) threads.emplace_back(worker);
    worker();
    for (auto& t : threads) t.join();
    progress.done();

    int code = 0;
    std::string json = many ? "[\n" : "";
    bool first = true;
    for (const Job& j : work) {
        if (!j.ran) {
            if (j.exit_code == 2) std::fprintf(stderr, "traction run: %s\n", j.error.c_str());
            code = std::max(code, j.exit_code);
            continue;
        }
        std::fputs(j.synctest.c_str(), stdout);  // the check's result: said even --quiet
        std::fputs(j.resumed.c_str(), stdout);
        // The state options' own run and the plain one must end alike.
        if (j.state_hash && *j.state_hash != j.summary.state_hash) {
            std::fprintf(stderr, "traction run: %s: the run with saves ended at %s, a plain run at %s\n",
                         j.path.c_str(), hashToHex(*j.state_hash).c_str(), hashToHex(j.summary.state_hash).c_str());
            if (code == 0) code = 1;
        }
        if (!quiet) std::fputs(summaryText(j.summary).c_str(), stdout);
        // A world that went non-finite is said on stderr too, even --quiet.
        for (const ExpectResult& e : j.summary.expects)
            if (!e.passed && e.name.size() > 7 && e.name.compare(e.name.size() - 7, 7, "/finite") == 0)
                std::fprintf(stderr, "traction run: %s: %s\n", j.path.c_str(), e.detail.c_str());
        if (!j.summary.passed() && code == 0) code = 1;
        if (!first) json += ",\n";
        json += summaryJson(j.summary);
        first = false;
    }
    if (many) json += "]\n";
    if (!summary_path.empty()) {
        std::string error;
        if (!writeFile(summary_path, json, error)) {
            std::fprintf(stderr, "traction run: %s\n", error.c_str());
            return 2;
        }
    }
    return code;
}

}  // namespace traction::cli
