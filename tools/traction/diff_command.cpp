// `traction diff A B` (issue 21): where two runs part. Each of A and B is a
// replay (REPLAY.json, played with neutral saves as traction run's state
// options play it) or a hash file (`traction run --hashes`, a line a tick:
// "TICK HASH"). Two replays are played side by side, so at the first tick
// whose hashes differ the car and the field that differ are named. Two
// state files (World::saveStateBytes: `run --save-state`, a netplay desync
// dump) are compared field by field: every field that differs, by car and
// name (issue 31).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "cli_args.hpp"
#include "commands.hpp"
#include "state_difference.hpp"
#include "traction/data_paths.hpp"
#include "traction/read_file.hpp"
#include "traction/replay.hpp"
#include "traction/replay_runner.hpp"

namespace traction::cli {

const char* const kDiffUsage =
    "usage: traction diff A B\n"
    "  where two runs part: A and B are replays (files or bundled names, played with neutral saves) or\n"
    "  hash files (traction run --hashes); prints the first tick whose state hash\n"
    "  differs and, for two replays, the car and the field; A and B may also be\n"
    "  two state files (run --save-state, a desync dump): every field that\n"
    "  differs, by car and name; exit 0 when they agree, 1 when they differ, 2 on\n"
    "  bad input\n";

namespace {

// A replay: a .json file, or a bundled replay's name ("city_lap") that is no file here.
bool isReplay(const std::string& path) {
    if (path.size() > 5 && path.compare(path.size() - 5, 5, ".json") == 0) return true;
    std::error_code ec;
    if (std::filesystem::exists(path, ec) || isPathReference(path)) return false;
    const std::vector<std::string> names = bundledNames("replays");
    return std::find(names.begin(), names.end(), path) != names.end();
}

/// A hash file's hashes by tick (ticks 1, 2, … in order).
std::vector<std::uint64_t> readHashes(const std::string& path) {
    std::istringstream in;
    try {
        in.str(readFileBounded(path));  // a folder, a device, a huge file: refused by name
    } catch (const LoadError& e) {
        throw std::runtime_error(e.what());
    }
    std::vector<std::uint64_t> out;
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty()) continue;
        std::istringstream l(line);
        unsigned long long tick = 0;
        std::string hex;
        if (!(l >> tick >> hex) || tick != out.size() + 1 || hex.size() != 16 ||
            hex.find_first_not_of("0123456789abcdef") != std::string::npos)
            throw std::runtime_error(path + ": line " + std::to_string(out.size() + 1) +
                                     " is not \"TICK HASH\" for the next tick");
        out.push_back(std::stoull(hex, nullptr, 16));
    }
    return out;
}

/// Whether the file holds state bytes (their magic first).
bool isState(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    char magic[8] = {};
    return in.read(magic, 8) && std::string(magic, 8) == "TRACSTAT";
}

std::vector<World::StateBytesField> stateFields(const std::string& path) {
    std::string bytes;
    try {
        bytes = readFileBounded(path);
    } catch (const LoadError& e) {
        throw std::runtime_error(e.what());
    }
    try {
        return World::stateBytesFields(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    } catch (const std::invalid_argument& e) {
        throw std::runtime_error(path + ": " + e.what());
    }
}

/// "car 2.state.position.x" as "car 2: state.position.x": the car (or the
/// list item) first, as a desync hunter reads it.
std::string byCar(const std::string& name) {
    const std::size_t dot = name.find('.');
    if (dot == std::string::npos || name.find(' ') > dot) return name;
    return name.substr(0, dot) + ": " + name.substr(dot + 1);
}

/// Every field of two state files that differs, by car and name.
int diffStates(const std::string& a_path, const std::string& b_path) {
    const std::vector<World::StateBytesField> a = stateFields(a_path), b = stateFields(b_path);
    constexpr std::size_t kMostLines = 200;  // a car gone astray differs in most of its ~200 fields
    std::vector<std::string> lines;
    std::size_t differ = 0;
    std::size_t i = 0;
    for (; i < a.size() && i < b.size(); ++i) {
        if (a[i].name != b[i].name) break;  // their lists part: the rest is not field against field
        if (a[i].value == b[i].value) continue;
        ++differ;
        if (lines.size() < kMostLines) lines.push_back("  " + byCar(a[i].name) + ": " + a[i].value + " against " + b[i].value);
    }
    const bool parted = i < a.size() || i < b.size();
    if (!parted && differ == 0) {
        std::printf("agree in all %zu fields\n", a.size());
        return 0;
    }
    std::printf("%zu fields differ\n", differ);
    for (const std::string& l : lines) std::printf("%s\n", l.c_str());
    if (differ > lines.size()) std::printf("  ... and %zu more\n", differ - lines.size());
    if (parted) {
        // The lists differ in their shape (another number of cars, of events):
        // name where, and the rest by name alone.
        const std::string at_a = i < a.size() ? byCar(a[i].name) + " " + a[i].value : "(the end)";
        const std::string at_b = i < b.size() ? byCar(b[i].name) + " " + b[i].value : "(the end)";
        std::printf("the fields part at field %zu: %s against %s\n", i + 1, at_a.c_str(), at_b.c_str());
    }
    return 1;
}

std::vector<std::uint64_t> replayHashes(const ReplayDef& r) {
    WorldConfig c;
    c.neutral_saves = true;
    ReplayPlayback p(r, c);
    std::vector<std::uint64_t> out;
    while (!p.done()) {
        p.step();
        out.push_back(p.world().stateHash());
    }
    return out;
}

}  // namespace

int diffCommand(const Args& args) {
    std::vector<std::string> files;
    ArgCursor arg(args);
    while (arg.next()) {
        if (arg.isOption()) throw UsageError("unknown option \"" + arg.current() + "\"");
        files.push_back(arg.current());
    }
    if (files.size() != 2) throw UsageError("diff needs two files, A and B");
    try {
        if (isState(files[0]) || isState(files[1])) {
            if (!isState(files[0]) || !isState(files[1]))
                throw std::runtime_error("a state file is compared with another state file, not with " +
                                         (isState(files[0]) ? files[1] : files[0]));
            return diffStates(files[0], files[1]);
        }
        if (isReplay(files[0]) && isReplay(files[1])) {
            const ReplayDef ra = loadReplay(files[0]), rb = loadReplay(files[1]);
            WorldConfig c;
            c.neutral_saves = true;
            ReplayPlayback a(ra, c), b(rb, c);
            while (!a.done() && !b.done()) {
                a.step();
                b.step();
                if (a.world().stateHash() == b.world().stateHash()) continue;
                std::printf("tick %llu differs: %s against %s\n", static_cast<unsigned long long>(a.tick()),
                            hashToHex(a.world().stateHash()).c_str(), hashToHex(b.world().stateHash()).c_str());
                const std::size_t cars = std::min(a.vehicles().size(), b.vehicles().size());
                if (a.vehicles().size() != b.vehicles().size())
                    std::printf("  %zu cars against %zu\n", a.vehicles().size(), b.vehicles().size());
                for (std::size_t i = 0; i < cars; ++i)
                    if (a.vehicles()[i] == 0 || b.vehicles()[i] == 0) {
                        if (a.vehicles()[i] != b.vehicles()[i]) {
                            std::printf("  car %zu: in the race in one run only\n", i + 1);
                            break;
                        }
                    } else if (auto d = stateDifference(a.world().state(a.vehicles()[i]), b.world().state(b.vehicles()[i]))) {
                        std::printf("  car %zu: %s\n", i + 1, d->c_str());
                        break;
                    }
                return 1;
            }
            if (a.done() != b.done()) {
                std::printf("agree for %llu ticks, then one ends (%llu against %llu ticks)\n",
                            static_cast<unsigned long long>(std::min(a.tick(), b.tick())),
                            static_cast<unsigned long long>(ra.ticks), static_cast<unsigned long long>(rb.ticks));
                return 1;
            }
            std::printf("agree for all %llu ticks\n", static_cast<unsigned long long>(a.tick()));
            return 0;
        }
        const auto ha = isReplay(files[0]) ? replayHashes(loadReplay(files[0])) : readHashes(files[0]);
        const auto hb = isReplay(files[1]) ? replayHashes(loadReplay(files[1])) : readHashes(files[1]);
        for (std::size_t i = 0; i < std::min(ha.size(), hb.size()); ++i)
            if (ha[i] != hb[i]) {
                std::printf("tick %zu differs: %s against %s\n", i + 1, hashToHex(ha[i]).c_str(), hashToHex(hb[i]).c_str());
                return 1;
            }
        if (ha.size() != hb.size()) {
            std::printf("agree for %zu ticks, then one ends (%zu against %zu ticks)\n", std::min(ha.size(), hb.size()),
                        ha.size(), hb.size());
            return 1;
        }
        std::printf("agree for all %zu ticks\n", ha.size());
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "traction diff: %s\n", e.what());
        return 2;
    }
}

}  // namespace traction::cli
