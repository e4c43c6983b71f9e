#include "desync.hpp"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "rollback.hpp"

namespace netplay {

void DesyncCheck::addRemote(std::uint32_t frame, std::uint64_t hash) {
    if (frame >= remote_.size()) {
        remote_.resize(frame + 1, 0);
        have_.resize(frame + 1, false);
    }
    if (have_[frame]) return;
    remote_[frame] = hash;
    have_[frame] = true;
    while (remote_known_ < have_.size() && have_[remote_known_]) ++remote_known_;
}

std::vector<Mismatch> DesyncCheck::check(const RollbackSession& session) {
    std::vector<Mismatch> out;
    const std::uint32_t until = std::min(session.finalFrames(), remote_known_);
    for (; checked_ < until; ++checked_) {
        const std::uint64_t mine = session.hash(checked_), theirs = remote_[checked_];
        if (mine != theirs) {
            ++desyncs_;
            out.push_back({checked_, mine, theirs});
        }
    }
    return out;
}

std::string dumpState(const std::string& dir, std::uint32_t tick, int player, const std::vector<std::uint8_t>& bytes) {
    const std::string path = dir + "/desync-tick" + std::to_string(tick) + "-peer" + std::to_string(player) + ".state";
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    if (!out) throw std::runtime_error("cannot write " + path);
    return path;
}

std::vector<std::uint8_t> readFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace netplay
