#pragma once
// The example's three roles, one executable: the parent (spawns and checks),
// a peer (a player: its own car, prediction and rollback, hash exchange; the
// host, player 0, also serves a late joiner) and the late joiner (a
// spectator that starts from the host's state bytes). The parent starts the
// others as child processes of this same program with --role.
#include <cstdint>
#include <string>

namespace netplay {

struct Options {
    std::string role;               ///< "" (the parent), "peer" or "joiner"
    int index = 0;                  ///< peer: its player, 0 (the host) or 1
    int fd = -1;                    ///< peer, joiner: its UDP socket, bound by the parent
    std::uint16_t remote_port = 0;  ///< peer: the other peer's; joiner: the host's
    int notify_fd = -1;             ///< host: a pipe to the parent, written when the joiner may come
    std::uint32_t ticks = 3600;     ///< frames of game time to play (60 s at 60 Hz)
    std::uint32_t join_at = 600;    ///< the frame the late joiner is started at (0: none)
    std::int64_t inject_desync_at = -1;  ///< player 1 perturbs its World before this frame
    /// GGPO's frame delay: the local input chosen at frame f is played at
    /// f + input_delay (0..kMaxPrediction / 2), so it reaches the other peer
    /// that much sooner and fewer frames are predicted; the player feels the
    /// delay (the AI drives on a state that many frames old).
    std::uint32_t input_delay = 0;
    std::uint64_t seed = 21;        ///< the simulated link's
    std::string out;                ///< where hashes, figures and dumps go
    int timeout_s = 100;            ///< the parent kills its children after this (and each child alarms)
};

/// Throws std::invalid_argument for an option it does not know.
Options parseOptions(int argc, char** argv);

/// Exit codes of the children.
inline constexpr int kExitOk = 0, kExitError = 1, kExitDesync = 2;

/// GGPO's prediction barrier for this link: 100 ms + 20 ms jitter is at
/// most 8 frames, a lost packet one more (the next carries its inputs).
inline constexpr std::uint32_t kMaxPrediction = 12;

int runParent(const Options& o, const char* self);
int runPeer(const Options& o);
int runJoiner(const Options& o);

/// The files a child writes in o.out.
std::string hashesPath(const std::string& out, const std::string& name);
std::string figuresPath(const std::string& out, const std::string& name);
/// Dies with the parent, and after timeout_s at the latest (no orphans).
void guardChild(int timeout_s);

}  // namespace netplay
