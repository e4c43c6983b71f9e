// `traction run`'s options for test writers (issue 21): --synctest N,
// --save-state TICK FILE, --resume FILE, --hashes FILE. They play one replay
// in WorldConfig::neutral_saves (a save must not change what they check)
// and print the summary a plain `traction run --neutral` prints.
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "state_difference.hpp"
#include "traction/atomic_file.hpp"
#include "traction/read_file.hpp"
#include "traction/replay.hpp"
#include "traction/replay_runner.hpp"

namespace traction::cli {

int runStateOptions(const std::string& path, const ReplayDef& r, const StateOptions& o, std::uint64_t& final_hash,
                    std::string& error, std::uint64_t* played) {
    WorldConfig config;
    config.neutral_saves = true;
    // Through the playback: the replay's events (cars joining, impulses,
    // rain) come at their ticks here as in a plain run.
    ReplayPlayback p(r, config);
    p.setKeyframeInterval(0);
    if (!o.resume.empty()) {
        std::string bytes;
        try {
            bytes = readFileBounded(o.resume);  // a folder, a device, a huge file: refused by name
        } catch (const LoadError& e) {
            error = e.what();
            return 2;
        }
        try {
            p.resumeFromBytes(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
        } catch (const std::exception& e) {
            error = o.resume + ": " + e.what();
            return 2;
        }
    }
    World& w = p.world();
    std::vector<std::uint64_t> hashes;  // after each tick, from the first played
    const std::size_t window = o.synctest > 0 ? static_cast<std::size_t>(o.synctest) + 1 : 0;
    std::vector<ReplayPlayback::Mark> ring(window);
    // The straight run's cars after each tick of the window: what names the
    // field when a re-simulated tick differs.
    std::vector<std::vector<std::optional<VehicleState>>> straight(window);
    auto carsNow = [&] {
        std::vector<std::optional<VehicleState>> out;
        for (VehicleId id : p.vehicles()) out.push_back(id != 0 ? std::optional<VehicleState>(w.state(id)) : std::nullopt);
        return out;
    };
    auto saveAt = [&](std::uint64_t tick) {
        if (!o.save_state_file.empty() && tick == o.save_state_tick) {
            const std::vector<std::uint8_t> bytes = w.saveStateBytes();
            if (!writeFileAtomically(o.save_state_file, std::string(bytes.begin(), bytes.end()), error)) return false;
        }
        return true;
    };
    const std::uint64_t first = p.tick();
    for (std::uint64_t t = first; t < r.ticks; ++t) {
        if (!saveAt(t)) return 2;
        if (window > 0) ring[t % window] = p.mark();
        p.step();
        hashes.push_back(w.stateHash());
        if (window > 0) straight[t % window] = carsNow();
        // GGPO's sync test: back N ticks, the same inputs again, the same hashes.
        const std::uint64_t n = static_cast<std::uint64_t>(o.synctest);
        if (n > 0 && t + 1 >= first + n) {
            const std::uint64_t back = t + 1 - n;
            p.rewind(ring[back % window]);
            for (std::uint64_t k = back; k <= t; ++k) {
                if (k != back) ring[k % window] = p.mark();
                p.step();
                const std::uint64_t want = hashes[k - first];
                if (w.stateHash() != want) {
                    std::string what = "no car's state differs (a prop, a contact or the race progress does)";
                    const auto now = carsNow();
                    const auto& then = straight[k % window];
                    for (std::size_t i = 0; i < now.size() && i < then.size(); ++i) {
                        if (now[i].has_value() != then[i].has_value()) {
                            what = "car " + std::to_string(i + 1) + " is in the race in one run only";
                            break;
                        }
                        if (!now[i]) continue;
                        if (auto d = stateDifference(*now[i], *then[i])) {
                            what = "car " + std::to_string(i + 1) + ": " + *d;
                            break;
                        }
                    }
                    std::fprintf(stderr,
                                 "traction run: %s: --synctest %d: tick %llu diverged (hash %s, then %s after rolling "
                                 "back from tick %llu to %llu): %s\n",
                                 path.c_str(), o.synctest, static_cast<unsigned long long>(k + 1),
                                 hashToHex(want).c_str(), hashToHex(w.stateHash()).c_str(),
                                 static_cast<unsigned long long>(t + 1), static_cast<unsigned long long>(back),
                                 what.c_str());
                    return 1;
                }
            }
        }
    }
    if (!saveAt(r.ticks)) return 2;
    if (!o.save_state_file.empty() && o.save_state_tick > r.ticks) {
        error = "--save-state " + std::to_string(o.save_state_tick) + ": the replay has " + std::to_string(r.ticks) +
                " ticks";
        return 2;
    }
    if (!o.hashes_file.empty()) {
        std::string text;
        for (std::size_t i = 0; i < hashes.size(); ++i)
            text += std::to_string(first + i + 1) + ' ' + hashToHex(hashes[i]) + '\n';
        if (!writeFileAtomically(o.hashes_file, text, error)) return 2;
    }
    final_hash = w.stateHash();
    if (played) *played = r.ticks > first ? r.ticks - first : 0;
    return 0;
}

}  // namespace traction::cli
