#pragma once
// The per-tick hash exchange: each peer sends the hash of every confirmed
// frame (World::stateHash after it; rollback.hpp) and compares the other's
// with its own. Equal hashes mean the peers are on the same run to the last
// bit; the first frame that differs is a desync, and each peer writes its
// state after that frame as World::saveStateBytes to a file (restoreStateBytes
// into a World of the same level reads it back: a developer diffs the two).
#include <cstdint>
#include <string>
#include <vector>

namespace netplay {

class RollbackSession;

struct Mismatch {
    std::uint32_t frame = 0;
    std::uint64_t mine = 0, theirs = 0;
};

class DesyncCheck {
public:
    /// The other peer's hash of a frame (duplicates ignored).
    void addRemote(std::uint32_t frame, std::uint64_t hash);
    /// Frames 0..remoteKnown()-1 of the other peer's hashes are here.
    std::uint32_t remoteKnown() const { return remote_known_; }
    /// Compares every frame that is final here and known from there; returns
    /// those that differ.
    std::vector<Mismatch> check(const RollbackSession& session);
    /// Frames 0..checked()-1 have been compared.
    std::uint32_t checked() const { return checked_; }
    std::uint64_t desyncs() const { return desyncs_; }

private:
    std::vector<std::uint64_t> remote_;
    std::vector<bool> have_;
    std::uint32_t remote_known_ = 0, checked_ = 0;
    std::uint64_t desyncs_ = 0;
};

/// Writes `bytes` to dir/desync-tick<tick>-peer<player>.state and returns that path.
std::string dumpState(const std::string& dir, std::uint32_t tick, int player, const std::vector<std::uint8_t>& bytes);
/// Reads a file's bytes (empty when it cannot).
std::vector<std::uint8_t> readFile(const std::string& path);

}  // namespace netplay
