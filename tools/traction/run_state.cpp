// `traction run`'s options for test writers (issue 21): --synctest N,
// --save-state TICK FILE, --resume FILE, --hashes FILE. They play one replay
// in WorldConfig::neutral_saves (a save must not change what they check)
// and print the summary a plain `traction run --neutral` prints.
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "commands.hpp"
#include "traction/atomic_file.hpp"
#include "traction/replay.hpp"
#include "traction/replay_runner.hpp"

namespace traction::cli {

namespace {

void stepWith(ReplayPlayback& p, const std::vector<DriverInput>& in) {
    for (std::size_t i = 0; i < in.size(); ++i) p.world().setInput(p.vehicles()[i], in[i]);
    p.world().step();
}

}  // namespace

int runStateOptions(const std::string& path, const ReplayDef& r, const StateOptions& o, std::uint64_t& final_hash,
                    std::string& error) {
    WorldConfig config;
    config.neutral_saves = true;
    const auto inputs = inputsByTick(r);
    ReplayPlayback p(r, config);
    World& w = p.world();
    if (!o.resume.empty()) {
        std::ifstream in(o.resume, std::ios::binary);
        const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        if (!in.good() && !in.eof()) {
            error = o.resume + ": cannot read";
            return 2;
        }
        try {
            w.restoreStateBytes(bytes.data(), bytes.size());
        } catch (const std::exception& e) {
            error = o.resume + ": " + e.what();
            return 2;
        }
        if (w.tick() > r.ticks) {
            error = o.resume + ": saved at tick " + std::to_string(w.tick()) + ", past the replay's " +
                    std::to_string(r.ticks) + " ticks";
            return 2;
        }
    }
    std::vector<std::uint64_t> hashes;  // after each tick, from the first played
    std::vector<WorldSnapshot> ring(o.synctest > 0 ? static_cast<std::size_t>(o.synctest) + 1 : 0);
    auto saveAt = [&](std::uint64_t tick) {
        if (!o.save_state_file.empty() && tick == o.save_state_tick) {
            const std::vector<std::uint8_t> bytes = w.saveStateBytes();
            if (!writeFileAtomically(o.save_state_file, std::string(bytes.begin(), bytes.end()), error)) return false;
        }
        return true;
    };
    const std::uint64_t first = w.tick();
    for (std::uint64_t t = first; t < r.ticks; ++t) {
        if (!saveAt(t)) return 2;
        if (o.synctest > 0) ring[t % ring.size()] = w.saveState();
        stepWith(p, inputs[t]);
        hashes.push_back(w.stateHash());
        // GGPO's sync test: back N ticks, the same inputs again, the same hashes.
        const std::uint64_t n = static_cast<std::uint64_t>(o.synctest);
        if (n > 0 && t + 1 >= first + n) {
            const std::uint64_t back = t + 1 - n;
            w.restoreState(ring[back % ring.size()]);
            for (std::uint64_t k = back; k <= t; ++k) {
                if (k != back) ring[k % ring.size()] = w.saveState();
                stepWith(p, inputs[k]);
                const std::uint64_t want = hashes[k - first];
                if (w.stateHash() != want) {
                    std::fprintf(stderr,
                                 "traction run: %s: --synctest %d: tick %llu diverged (hash %s, then %s after rolling "
                                 "back from tick %llu to %llu)\n",
                                 path.c_str(), o.synctest, static_cast<unsigned long long>(k + 1),
                                 hashToHex(want).c_str(), hashToHex(w.stateHash()).c_str(),
                                 static_cast<unsigned long long>(t + 1), static_cast<unsigned long long>(back));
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
    return 0;
}

}  // namespace traction::cli
