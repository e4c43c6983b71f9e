#include "traction/netplay/link_sim.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <map>
#include <stdexcept>
#include <vector>

namespace traction::netplay {

namespace {

// Clients one relay serves (a host's: a match's seats and spectators), and
// datagrams it holds at once; beyond either a datagram is dropped and counted.
constexpr std::size_t kMaxClients = 32;
constexpr std::size_t kMaxHeld = 8192;

std::uint64_t splitmix(std::uint64_t& s) {
    std::uint64_t z = (s += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

sockaddr_in resolve(const std::string& host, std::uint16_t port) {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(port);
    if (host.empty() || host == "0.0.0.0") {
        a.sin_addr.s_addr = htonl(INADDR_ANY);
        return a;
    }
    if (inet_pton(AF_INET, host.c_str(), &a.sin_addr) == 1) return a;
    addrinfo hints{}, *res = nullptr;
    hints.ai_family = AF_INET;
    hints.ai_socktype = SOCK_DGRAM;
    if (getaddrinfo(host.c_str(), nullptr, &hints, &res) != 0 || !res)
        throw std::runtime_error("link simulator: cannot resolve " + host);
    a.sin_addr = reinterpret_cast<sockaddr_in*>(res->ai_addr)->sin_addr;
    freeaddrinfo(res);
    return a;
}

int udpSocket(const sockaddr_in& bind_to, const std::string& what) {
    const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
    if (fd < 0) throw std::runtime_error("link simulator: socket: " + std::string(std::strerror(errno)));
    int big = 1 << 20;
    ::setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &big, sizeof big);
    ::setsockopt(fd, SOL_SOCKET, SO_SNDBUF, &big, sizeof big);
    if (::bind(fd, reinterpret_cast<const sockaddr*>(&bind_to), sizeof bind_to) != 0) {
        const std::string why = std::strerror(errno);
        ::close(fd);
        throw std::runtime_error("link simulator: cannot listen on " + what + ": " + why);
    }
    return fd;
}

bool sameAddress(const sockaddr_in& a, const sockaddr_in& b) {
    return a.sin_addr.s_addr == b.sin_addr.s_addr && a.sin_port == b.sin_port;
}

}  // namespace

void checkLinkConfig(const LinkConfig& c) {
    auto bad = [](const std::string& what) { throw std::invalid_argument(what); };
    if (!(c.delay_ms >= 0.0 && c.delay_ms <= 2000.0)) bad("link delay: 0 to 2000 ms");
    if (!(c.jitter_ms >= 0.0 && c.jitter_ms <= c.delay_ms)) bad("link jitter: 0 to the delay");
    if (!(c.loss >= 0.0 && c.loss <= 0.5)) bad("link loss: 0 to 0.5");
    if (!(c.duplicate >= 0.0 && c.duplicate <= 0.5)) bad("link duplication: 0 to 0.5");
}

LinkFates::LinkFates(const LinkConfig& config, std::uint64_t stream) : config_(config), state_(config.seed * 0x2545F4914F6CDD1Dull + stream) {
    checkLinkConfig(config);
}

double LinkFates::uniform() { return static_cast<double>(splitmix(state_) >> 11) * 0x1.0p-53; }

LinkFates::Fate LinkFates::next() {
    Fate f;
    // Every draw is made for every datagram, so a fate's numbers never depend
    // on an earlier fate's outcome.
    const double lost = uniform(), jitter = uniform(), dup = uniform(), copy_jitter = uniform();
    f.lost = lost < config_.loss;
    f.delay_ms = config_.delay_ms + (2.0 * jitter - 1.0) * config_.jitter_ms;
    f.duplicated = !f.lost && dup < config_.duplicate;
    f.copy_delay_ms = f.delay_ms + copy_jitter * config_.jitter_ms;
    return f;
}

struct LinkRelay::Impl {
    LinkConfig config;
    const FrameClock& clock;
    int listen_fd = -1;
    sockaddr_in target{};
    struct Client {
        sockaddr_in outside{};
        int fd = -1;         ///< talks to the target for this client
        LinkFates to_target, to_client;
    };
    std::vector<Client> clients;
    struct Held {
        int fd;
        sockaddr_in to;
        std::vector<std::uint8_t> data;
    };
    std::multimap<std::chrono::steady_clock::time_point, Held> held;
    LinkStats stats;
    std::vector<std::uint8_t> buffer = std::vector<std::uint8_t>(65536);

    Impl(const LinkConfig& c, const FrameClock& k) : config(c), clock(k) {}

    void schedule(LinkFates& fates, int fd, const sockaddr_in& to, const std::uint8_t* data, std::size_t n) {
        const LinkFates::Fate f = fates.next();
        if (f.lost) {
            ++stats.lost;
            return;
        }
        auto at = [&](double game_ms) {
            return std::chrono::steady_clock::now() +
                   std::chrono::microseconds(static_cast<std::int64_t>(clock.wallMs(game_ms) * 1000.0));
        };
        auto hold = [&](double game_ms) {
            if (held.size() >= kMaxHeld) {
                ++stats.overflowed;
                return;
            }
            held.emplace(at(game_ms), Held{fd, to, std::vector<std::uint8_t>(data, data + n)});
        };
        hold(f.delay_ms);
        if (f.duplicated) {
            ++stats.duplicated;
            hold(f.copy_delay_ms);
        }
    }

    Client* clientFor(const sockaddr_in& from) {
        for (Client& c : clients)
            if (sameAddress(c.outside, from)) return &c;
        if (clients.size() >= kMaxClients) return nullptr;
        sockaddr_in any = resolve(target.sin_addr.s_addr == htonl(INADDR_LOOPBACK) ? "127.0.0.1" : "0.0.0.0", 0);
        const std::uint64_t k = clients.size();
        clients.push_back(Client{from, udpSocket(any, "a relay socket"), LinkFates(config, 2 * k), LinkFates(config, 2 * k + 1)});
        return &clients.back();
    }
};

LinkRelay::LinkRelay(const LinkConfig& config, const FrameClock& clock, const std::string& listen_host, std::uint16_t listen_port,
                     const std::string& target_host, std::uint16_t target_port)
    : impl_(std::make_unique<Impl>(config, clock)) {
    checkLinkConfig(config);
    impl_->target = resolve(target_host, target_port);
    impl_->listen_fd = udpSocket(resolve(listen_host, listen_port), listen_host + ":" + std::to_string(listen_port));
}

LinkRelay::~LinkRelay() {
    for (const Impl::Client& c : impl_->clients) ::close(c.fd);
    if (impl_->listen_fd >= 0) ::close(impl_->listen_fd);
}

std::uint16_t LinkRelay::port() const {
    sockaddr_in a{};
    socklen_t n = sizeof a;
    ::getsockname(impl_->listen_fd, reinterpret_cast<sockaddr*>(&a), &n);
    return ntohs(a.sin_port);
}

void LinkRelay::pump() {
    Impl& m = *impl_;
    // In from the outside: towards the target, from the client's own socket.
    for (int budget = 0; budget < 4096; ++budget) {
        sockaddr_in from{};
        socklen_t fl = sizeof from;
        const ssize_t n = ::recvfrom(m.listen_fd, m.buffer.data(), m.buffer.size(), 0, reinterpret_cast<sockaddr*>(&from), &fl);
        if (n < 0) break;
        Impl::Client* c = m.clientFor(from);
        if (!c) {
            ++m.stats.overflowed;
            continue;
        }
        m.schedule(c->to_target, c->fd, m.target, m.buffer.data(), static_cast<std::size_t>(n));
    }
    // Back from the target: to the client, from the listening socket.
    for (Impl::Client& c : m.clients) {
        for (int budget = 0; budget < 4096; ++budget) {
            sockaddr_in from{};
            socklen_t fl = sizeof from;
            const ssize_t n = ::recvfrom(c.fd, m.buffer.data(), m.buffer.size(), 0, reinterpret_cast<sockaddr*>(&from), &fl);
            if (n < 0) break;
            if (!sameAddress(from, m.target)) continue;  // only the target speaks to these sockets
            m.schedule(c.to_client, m.listen_fd, c.outside, m.buffer.data(), static_cast<std::size_t>(n));
        }
    }
    const auto now = std::chrono::steady_clock::now();
    while (!m.held.empty() && m.held.begin()->first <= now) {
        const Impl::Held& h = m.held.begin()->second;
        ::sendto(h.fd, h.data.data(), h.data.size(), 0, reinterpret_cast<const sockaddr*>(&h.to), sizeof h.to);
        ++m.stats.relayed;
        m.held.erase(m.held.begin());
    }
}

double LinkRelay::msUntilDue() const {
    if (impl_->held.empty()) return 1e9;
    const double ms = std::chrono::duration<double, std::milli>(impl_->held.begin()->first - std::chrono::steady_clock::now()).count();
    return ms < 0.0 ? 0.0 : ms;
}

const LinkStats& LinkRelay::stats() const { return impl_->stats; }

}  // namespace traction::netplay
