#pragma once
// A UDP socket on the loopback interface only (POSIX sockets). The example
// never binds anything but 127.0.0.1: the parent process binds each child's
// socket to port 0 (the kernel picks a free port), reads the port back and
// hands the descriptor down, so no two test runs fight over a fixed port.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <netinet/in.h>

namespace netplay {

class UdpSocket {
public:
    /// A new socket bound to 127.0.0.1:0 (throws std::runtime_error).
    static UdpSocket bindLoopback();
    /// Takes over a descriptor inherited from the parent.
    explicit UdpSocket(int fd = -1) : fd_(fd) {}
    ~UdpSocket();
    UdpSocket(UdpSocket&& o) noexcept : fd_(o.fd_) { o.fd_ = -1; }
    UdpSocket& operator=(UdpSocket&& o) noexcept;
    UdpSocket(const UdpSocket&) = delete;
    UdpSocket& operator=(const UdpSocket&) = delete;

    int fd() const { return fd_; }
    /// The port the kernel gave it (host order).
    std::uint16_t port() const;
    /// Gives the descriptor up (the parent, after handing it to a child).
    void close();

    /// One datagram to 127.0.0.1:port. A peer that has already exited is no
    /// error (loopback then drops it), so the result is not checked.
    void sendTo(std::uint16_t port, const std::vector<std::uint8_t>& bytes) const;
    void sendTo(const sockaddr_in& to, const std::vector<std::uint8_t>& bytes) const;
    /// Waits up to timeout_ms (0: not at all) for one datagram; false when
    /// none came. `from` gets the sender's address.
    bool receive(std::vector<std::uint8_t>& bytes, sockaddr_in& from, int timeout_ms) const;

private:
    int fd_ = -1;
};

/// 127.0.0.1:port as a socket address.
sockaddr_in loopback(std::uint16_t port);

}  // namespace netplay
