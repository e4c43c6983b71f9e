#include "udp.hpp"

#include <arpa/inet.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace netplay {

namespace {
// The sockets API takes a sockaddr*; sockaddr_in is one of its layouts. The
// cast is the one POSIX prescribes, kept in one place.
const sockaddr* asAddr(const sockaddr_in& a) { return reinterpret_cast<const sockaddr*>(&a); }
sockaddr* asAddr(sockaddr_in& a) { return reinterpret_cast<sockaddr*>(&a); }
}  // namespace

sockaddr_in loopback(std::uint16_t port) {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(port);
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);  // 127.0.0.1, never INADDR_ANY
    return a;
}

UdpSocket UdpSocket::bindLoopback() {
    const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
    if (fd < 0) throw std::runtime_error(std::string("socket: ") + std::strerror(errno));
    UdpSocket s(fd);
    const sockaddr_in a = loopback(0);
    if (::bind(fd, asAddr(a), sizeof a) != 0) throw std::runtime_error(std::string("bind 127.0.0.1:0: ") + std::strerror(errno));
    return s;
}

UdpSocket::~UdpSocket() { close(); }

UdpSocket& UdpSocket::operator=(UdpSocket&& o) noexcept {
    if (this != &o) {
        close();
        fd_ = o.fd_;
        o.fd_ = -1;
    }
    return *this;
}

void UdpSocket::close() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
}

std::uint16_t UdpSocket::port() const {
    sockaddr_in a{};
    socklen_t len = sizeof a;
    if (::getsockname(fd_, asAddr(a), &len) != 0) throw std::runtime_error(std::string("getsockname: ") + std::strerror(errno));
    return ntohs(a.sin_port);
}

void UdpSocket::sendTo(std::uint16_t port, const std::vector<std::uint8_t>& bytes) const { sendTo(loopback(port), bytes); }

void UdpSocket::sendTo(const sockaddr_in& to, const std::vector<std::uint8_t>& bytes) const {
    (void)::sendto(fd_, bytes.data(), bytes.size(), 0, asAddr(to), sizeof to);
}

bool UdpSocket::receive(std::vector<std::uint8_t>& bytes, sockaddr_in& from, int timeout_ms) const {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, timeout_ms) <= 0) return false;
    bytes.resize(65536);  // the largest UDP datagram
    socklen_t len = sizeof from;
    const ssize_t n = ::recvfrom(fd_, bytes.data(), bytes.size(), 0, asAddr(from), &len);
    if (n < 0) return false;  // e.g. ECONNREFUSED from an earlier send to an exited peer
    bytes.resize(static_cast<std::size_t>(n));
    return true;
}

}  // namespace netplay
