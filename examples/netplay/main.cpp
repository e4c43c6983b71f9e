// Example 5: netplay. Two processes race each other on the city over UDP on
// loopback, with GGPO-style prediction and rollback over a simulated link
// of 100 ms ± 20 ms one way and 5 % loss; a third process joins late from
// the host's state as bytes. docs/embedding.md ("Netplay") describes the
// design; the files, one concept each:
//   link.hpp      the simulated link and how time is modelled (frames, not the wall clock)
//   wire.hpp      the datagrams, byte by byte, and an input as 5 bytes
//   udp.hpp       loopback-only UDP sockets
//   match.hpp     the match every process builds alike (level, cars, neutral saves, the AI players)
//   rollback.hpp  prediction and rollback over a World
//   desync.hpp    the per-tick hash exchange and the state dumps
//   peer.cpp      a player's process; joiner.cpp the late joiner's
//   main.cpp      (this) the parent: ports, children, the watchdog, the checks
//
//   example_netplay [--ticks 3600] [--join-at 600] [--seed 21] [--out DIR]
//                   [--inject-desync-at FRAME] [--input-delay FRAMES] [--timeout 100]
// plays 60 s of game time (as fast as the processes can) and exits 0 when
// every process's confirmed hashes agree and there was no desync; with
// --inject-desync-at, when the desync player 1 makes at that frame is found
// by both peers and both dumps restore (restoreStateBytes) to the hashes the
// peers had.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#ifdef __linux__
#include <sys/prctl.h>
#endif

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <dirent.h>
#include <exception>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "desync.hpp"
#include "match.hpp"
#include "results.hpp"
#include "roles.hpp"
#include "traction/replay.hpp"
#include "udp.hpp"

namespace netplay {

std::string hashesPath(const std::string& out, const std::string& name) { return out + "/" + name + ".hashes"; }
std::string figuresPath(const std::string& out, const std::string& name) { return out + "/" + name + ".figures"; }

void guardChild(int timeout_s) {
#ifdef __linux__
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // the parent died: so do we
#endif
    ::alarm(static_cast<unsigned>(timeout_s) + 10);  // and in any case, late enough for the parent's watchdog to act first
}

Options parseOptions(int argc, char** argv) {
    Options o;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
            return argv[++i];
        };
        auto number = [&]() { return std::stoll(value()); };
        if (a == "--role") o.role = value();
        else if (a == "--index") o.index = static_cast<int>(number());
        else if (a == "--fd") o.fd = static_cast<int>(number());
        else if (a == "--remote-port") o.remote_port = static_cast<std::uint16_t>(number());
        else if (a == "--notify-fd") o.notify_fd = static_cast<int>(number());
        else if (a == "--ticks") o.ticks = static_cast<std::uint32_t>(number());
        else if (a == "--join-at") o.join_at = static_cast<std::uint32_t>(number());
        else if (a == "--inject-desync-at") o.inject_desync_at = number();
        else if (a == "--seed") o.seed = static_cast<std::uint64_t>(number());
        else if (a == "--input-delay") o.input_delay = static_cast<std::uint32_t>(number());
        else if (a == "--out") o.out = value();
        else if (a == "--timeout") o.timeout_s = static_cast<int>(number());
        else throw std::invalid_argument("unknown option " + a);
    }
    if (o.ticks == 0 || o.ticks > 1000000) throw std::invalid_argument("--ticks: 1 to 1000000");
    if (o.join_at >= o.ticks) o.join_at = 0;
    if (o.input_delay > kMaxPrediction / 2)
        throw std::invalid_argument("--input-delay: 0 to " + std::to_string(kMaxPrediction / 2) + " frames");
    return o;
}

namespace {

struct Child {
    std::string name;
    pid_t pid = -1;
    int status = -1;  ///< exit code once it has ended; -1 while it runs
};

// Starts this program again as a child with `args`, handing it `keep`
// (descriptors it inherits; the others are closed before exec).
pid_t spawn(const char* self, const std::vector<std::string>& args, const std::vector<int>& keep, const std::vector<int>& close_fds) {
    std::fflush(stdout);
    const pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
    if (pid > 0) return pid;
    for (int fd : close_fds) {
        bool kept = false;
        for (int k : keep) kept = kept || k == fd;
        if (!kept) ::close(fd);
    }
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(self));
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(self, argv.data());
    std::perror("execv");
    ::_exit(127);
}

void clearDumps(const std::string& dir) {
    if (DIR* d = ::opendir(dir.c_str())) {
        while (const dirent* e = ::readdir(d)) {
            const std::string n = e->d_name;
            if (n.rfind("desync-", 0) == 0 || n.find(".hashes") != std::string::npos || n.find(".figures") != std::string::npos)
                ::unlink((dir + "/" + n).c_str());
        }
        ::closedir(d);
    }
}

// The figures of a child, printed.
void report(const std::string& name, const Figures& f) {
    auto get = [&](const char* k) {
        const auto it = f.find(k);
        return it == f.end() ? std::string("?") : it->second;
    };
    if (name == "joiner") {
        std::printf("  %-7s joined at tick %s, played %s frames, %s hashes differ\n", name.c_str(), get("first_tick").c_str(),
                    get("frames").c_str(), get("mismatches").c_str());
        return;
    }
    std::printf("  %-7s cars' checkpoints passed: %s and %s (laps %s and %s)\n", name.c_str(), get("car0_checkpoints").c_str(),
                get("car1_checkpoints").c_str(), get("car0_laps").c_str(), get("car1_laps").c_str());
    std::printf("  %-7s %s frames (%s with the remote input predicted, %s inputs mispredicted), %s rollbacks, max depth %s, "
                "%s ticks re-simulated, %s stalls, rollback mean %.0f us max %.0f us, %s of %s packets lost, %s desynced frames\n",
                name.c_str(), get("frames").c_str(), get("predicted").c_str(), get("mispredicted").c_str(), get("rollbacks").c_str(),
                get("max_depth").c_str(), get("resimulated").c_str(), get("stalls").c_str(), std::atof(get("rollback_us_mean").c_str()),
                std::atof(get("rollback_us_max").c_str()), get("packets_lost").c_str(), get("packets_sent").c_str(),
                get("desyncs").c_str());
}

}  // namespace

int runParent(const Options& o, const char* self) {
    Options opt = o;
    if (opt.out.empty()) {
        char tmpl[] = "/tmp/traction-netplay-XXXXXX";
        if (!::mkdtemp(tmpl)) throw std::runtime_error("mkdtemp failed");
        opt.out = tmpl;
    } else {
        ::mkdir(opt.out.c_str(), 0755);  // may exist
    }
    clearDumps(opt.out);
    std::printf("netplay: %u frames (%.0f s of game time), link 100 ms +- 20 ms one way, 5 %% loss, seed %llu; files in %s\n",
                opt.ticks, opt.ticks / 60.0, static_cast<unsigned long long>(opt.seed), opt.out.c_str());

    // Every socket is bound here, to 127.0.0.1 port 0, before any child
    // runs: the ports are known up front and nothing races for them.
    UdpSocket s0 = UdpSocket::bindLoopback(), s1 = UdpSocket::bindLoopback(), sj = UdpSocket::bindLoopback();
    const std::uint16_t p0 = s0.port(), p1 = s1.port();
    int notify[2];
    if (::pipe(notify) != 0) throw std::runtime_error("pipe failed");
    ::fcntl(notify[0], F_SETFD, FD_CLOEXEC);
    const bool with_joiner = opt.join_at > 0;
    const std::vector<int> all_fds{s0.fd(), s1.fd(), sj.fd(), notify[0], notify[1]};

    auto common = [&](std::vector<std::string> a) {
        for (const std::string& s : {std::string("--ticks"), std::to_string(opt.ticks), std::string("--join-at"),
                                     std::to_string(opt.join_at), std::string("--seed"), std::to_string(opt.seed),
                                     std::string("--input-delay"), std::to_string(opt.input_delay), std::string("--out"),
                                     opt.out, std::string("--timeout"), std::to_string(opt.timeout_s)})
            a.push_back(s);
        if (opt.inject_desync_at >= 0) {
            a.push_back("--inject-desync-at");
            a.push_back(std::to_string(opt.inject_desync_at));
        }
        return a;
    };
    std::vector<Child> children;
    children.push_back({"peer0", spawn(self,
                                       common({"--role", "peer", "--index", "0", "--fd", std::to_string(s0.fd()), "--remote-port",
                                               std::to_string(p1), "--notify-fd", std::to_string(with_joiner ? notify[1] : -1)}),
                                       {s0.fd(), notify[1]}, all_fds)});
    children.push_back({"peer1", spawn(self,
                                       common({"--role", "peer", "--index", "1", "--fd", std::to_string(s1.fd()), "--remote-port",
                                               std::to_string(p0)}),
                                       {s1.fd()}, all_fds)});
    s0.close();
    s1.close();
    ::close(notify[1]);

    // Wait: for the host's word to start the joiner, and for every child to
    // end; past the deadline kill them (by pid) and fail.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(opt.timeout_s);
    bool joiner_started = !with_joiner, timed_out = false;
    auto running = [&]() {
        for (const Child& c : children)
            if (c.status < 0) return true;
        return false;
    };
    while (running() || !joiner_started) {
        if (!joiner_started) {
            pollfd p{notify[0], POLLIN, 0};
            if (::poll(&p, 1, 20) > 0) {
                char byte = 0;
                if (::read(notify[0], &byte, 1) == 1) {
                    children.push_back({"joiner", spawn(self,
                                                        common({"--role", "joiner", "--fd", std::to_string(sj.fd()), "--remote-port",
                                                                std::to_string(p0)}),
                                                        {sj.fd()}, all_fds)});
                    std::printf("netplay: the host reached frame %u; late joiner started\n", opt.join_at);
                }
                joiner_started = true;  // or the host ended without asking
                sj.close();
            }
        } else {
            ::usleep(20000);
        }
        for (Child& c : children) {
            int status = 0;
            if (c.status < 0 && ::waitpid(c.pid, &status, WNOHANG) == c.pid)
                c.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
        }
        if (std::chrono::steady_clock::now() > deadline) {
            timed_out = true;
            for (Child& c : children)
                if (c.status < 0) {
                    ::kill(c.pid, SIGKILL);
                    int status = 0;
                    ::waitpid(c.pid, &status, 0);
                    c.status = 137;
                }
            break;
        }
    }
    ::close(notify[0]);
    if (timed_out) {
        std::printf("netplay: FAILED: the watchdog's %d s ran out; children killed\n", opt.timeout_s);
        return 1;
    }

    std::printf("netplay: figures\n");
    std::map<std::string, Figures> figures;
    for (const Child& c : children) {
        figures[c.name] = readFigures(figuresPath(opt.out, c.name));
        report(c.name, figures[c.name]);
    }
    bool ok = true;
    auto fail = [&](const std::string& why) {
        std::printf("netplay: FAILED: %s\n", why.c_str());
        ok = false;
    };
    const auto h0 = readHashes(hashesPath(opt.out, "peer0")), h1 = readHashes(hashesPath(opt.out, "peer1"));
    if (h0.size() != opt.ticks || h1.size() != opt.ticks) fail("a peer did not write a hash for every frame");

    if (opt.inject_desync_at < 0) {
        for (const Child& c : children)
            if (c.status != kExitOk) fail(c.name + " exited with " + std::to_string(c.status));
        if (h0 != h1) fail("the peers' confirmed hashes differ");
        // The link must really have made the peers predict and roll back
        // (a test that passed in lockstep would prove nothing about rollback).
        for (const char* peer : {"peer0", "peer1"}) {
            const Figures& f = figures[peer];
            const auto get = [&](const char* k) { return f.count(k) ? std::stoull(f.at(k)) : 0ull; };
            // The link's one-way 6 frames and more, less what the input delay hides.
            const unsigned long long depth = opt.input_delay >= 4 ? 1 : 5 - opt.input_delay;
            if (get("rollbacks") == 0 || get("max_depth") < depth || get("packets_lost") == 0)
                fail(std::string(peer) + " did not roll back at the link's depth or lost no packet");
            std::printf("netplay: %s: input delay %u, %llu of %llu frames predicted, %llu rollbacks (max depth %llu), %llu ticks re-simulated\n",
                        peer, opt.input_delay, get("predicted"), get("frames"), get("rollbacks"), get("max_depth"), get("resimulated"));
            if (opt.ticks >= 3600 && (get("car0_checkpoints") < 3 || get("car1_checkpoints") < 3))
                fail(std::string(peer) + ": a car did not race (fewer than 3 checkpoints in 60 s)");
        }
        if (with_joiner) {
            const auto hj = readHashes(hashesPath(opt.out, "joiner"));
            if (hj.empty()) fail("the joiner wrote no hashes");
            for (const auto& [frame, hash] : hj) {
                const auto it = h0.find(frame);
                if (it == h0.end() || it->second != hash) {
                    fail("the joiner's hash of frame " + std::to_string(frame) + " is not the host's");
                    break;
                }
            }
            if (!hj.empty())
                std::printf("netplay: the joiner's %zu confirmed hashes (frames %u..%u) are the peers'\n", hj.size(), hj.begin()->first,
                            hj.rbegin()->first);
        }
        if (ok)
            std::printf("netplay: OK: %zu confirmed hashes identical on both peers, zero desyncs, final hash %s\n", h0.size(),
                        h0.empty() ? "-" : traction::hashToHex(h0.rbegin()->second).c_str());
        return ok ? 0 : 1;
    }

    // The injected desync: both peers must have found it at that frame and
    // dumped their states; each dump must restore into a fresh World of the
    // level, to the hash its peer had after that frame.
    const Match match = loadMatch();
    const auto frame = static_cast<std::uint32_t>(opt.inject_desync_at);
    std::vector<std::uint64_t> restored;
    for (int p = 0; p < kPlayers; ++p) {
        const std::string name = "peer" + std::to_string(p);
        const Figures& f = figures[name];
        if (children[static_cast<std::size_t>(p)].status != kExitDesync) fail(name + " did not report a desync");
        const auto at = f.find("desync_frame"), dump = f.find("dump");
        if (at == f.end() || dump == f.end()) {
            fail(name + " wrote no dump");
            continue;
        }
        if (at->second != std::to_string(frame)) fail(name + " found the desync at frame " + at->second);
        const std::vector<std::uint8_t> bytes = readFile(dump->second);
        auto world = emptyWorld(match);
        try {
            world->restoreStateBytes(bytes.data(), bytes.size());
        } catch (const std::exception& e) {
            fail(name + "'s dump " + dump->second + " does not restore: " + e.what());
            continue;
        }
        const auto& mine = p == 0 ? h0 : h1;
        const auto it = mine.find(frame);
        restored.push_back(world->stateHash());
        std::printf("netplay: %s's dump %s (%zu bytes) restores to tick %llu, hash %s\n", name.c_str(), dump->second.c_str(),
                    bytes.size(), static_cast<unsigned long long>(world->tick()), traction::hashToHex(world->stateHash()).c_str());
        if (it == mine.end() || it->second != world->stateHash() || world->tick() != frame + 1)
            fail(name + "'s dump is not the state it had after frame " + std::to_string(frame));
    }
    if (restored.size() == 2 && restored[0] == restored[1]) fail("the two dumps are the same state");
    if (ok) std::printf("netplay: OK: the desync injected at frame %u was found by both peers and both dumps restore\n", frame);
    return ok ? 0 : 1;
}

}  // namespace netplay

int main(int argc, char** argv) {
    std::setvbuf(stdout, nullptr, _IOLBF, 0);  // the processes' lines interleave whole
    try {
        const netplay::Options o = netplay::parseOptions(argc, argv);
        // The children are this program again: /proc/self/exe where there is
        // one (Linux), else the path it was started by.
        const char* self = ::access("/proc/self/exe", X_OK) == 0 ? "/proc/self/exe" : argv[0];
        if (o.role.empty()) return netplay::runParent(o, self);
        netplay::guardChild(o.timeout_s);
        if (o.role == "peer") return netplay::runPeer(o);
        if (o.role == "joiner") return netplay::runJoiner(o);
        throw std::invalid_argument("unknown role " + o.role);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "example_netplay: %s\n", e.what());
        return netplay::kExitError;
    }
}
