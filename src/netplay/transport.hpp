#pragma once
// ENet under netplay (private to the layer: no ENet type leaves it). A host
// or a client, connections numbered by the transport (never reused, so a
// message is never taken for an earlier connection's), channel 0 reliable
// and ordered (handshake, lobby, events, state, Fin), channel 1 unreliable
// and sequenced (inputs). Every datagram is first seen by a filter on ENet's
// intercept hook: one from an address that is no connected peer's, or not
// a connection request, or larger than a datagram ENet sends, is dropped
// there and counted (ENet would drop most silently; counted, a flood shows).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace traction::netplay {

struct TransportStats {
    std::uint64_t datagrams = 0;        ///< seen by the filter
    std::uint64_t unknown_source = 0;   ///< dropped: no peer at that address, and no connection request
    std::uint64_t oversized = 0;        ///< dropped: larger than ENet's MTU
};

class Transport {
public:
    enum class Channel : std::uint8_t { Reliable = 0, Unreliable = 1 };
    struct Event {
        enum class Type { None, Connect, Disconnect, Receive } type = Type::None;
        std::uint32_t connection = 0;
        Channel channel = Channel::Reliable;
        std::vector<std::uint8_t> data;
    };

    /// A host listening on host:port (port 0: any free one), for `max_peers` connections.
    static std::unique_ptr<Transport> listen(const std::string& host, std::uint16_t port, std::size_t max_peers);
    /// A client connecting to host:port. Throws std::runtime_error naming the address.
    static std::unique_ptr<Transport> connect(const std::string& host, std::uint16_t port);
    ~Transport();

    std::uint16_t port() const;
    /// The next event (non-blocking), false when there is none.
    bool poll(Event& e);
    bool send(std::uint32_t connection, Channel channel, const std::vector<std::uint8_t>& data);
    /// Sends what is queued now.
    void flush();
    /// A graceful disconnect (after what is queued), or one at once.
    void disconnect(std::uint32_t connection);
    void drop(std::uint32_t connection);
    bool connected(std::uint32_t connection) const;
    /// ENet's mean round trip to the peer, ms of the wall clock.
    std::uint32_t rttMs(std::uint32_t connection) const;
    /// "127.0.0.1:5000".
    std::string address(std::uint32_t connection) const;
    const TransportStats& stats() const;

    struct Impl;

private:
    explicit Transport(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

}  // namespace traction::netplay
