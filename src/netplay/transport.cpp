#include "transport.hpp"

#include <enet/enet.h>

#include <arpa/inet.h>
#include <sys/socket.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <map>
#include <stdexcept>

#include "traction/netplay/wire.hpp"

namespace traction::netplay {

namespace {

void startEnet() {
    static const bool started = [] {
        if (enet_initialize() != 0) throw std::runtime_error("netplay: ENet does not start");
        std::atexit(enet_deinitialize);
        return true;
    }();
    (void)started;
}

ENetAddress addressOf(const std::string& host, std::uint16_t port) {
    ENetAddress a{};
    a.port = port;
    if (host.empty() || host == "0.0.0.0") {
        a.host = ENET_HOST_ANY;
    } else if (enet_address_set_host_ip(&a, host.c_str()) != 0 && enet_address_set_host(&a, host.c_str()) != 0) {
        throw std::runtime_error("netplay: cannot resolve " + host);
    }
    return a;
}

}  // namespace

struct Transport::Impl {
    ENetHost* host = nullptr;
    bool is_host = false;
    std::uint32_t next_connection = 1;
    std::map<std::uint32_t, ENetPeer*> peers;
    TransportStats stats;

    ~Impl() {
        if (host) {
            registry().erase(host);
            enet_host_destroy(host);
        }
    }
    static std::map<ENetHost*, Impl*>& registry() {
        static std::map<ENetHost*, Impl*> r;
        return r;
    }

    // ENet's intercept hook: every datagram the socket gave, before ENet.
    // 1: consumed (dropped here), 0: ENet handles it.
    static int ENET_CALLBACK filter(ENetHost* host, ENetEvent*) {
        auto it = registry().find(host);
        if (it == registry().end()) return 0;
        TransportStats& s = it->second->stats;
        ++s.datagrams;
        const std::size_t n = host->receivedDataLength;
        const enet_uint8* d = host->receivedData;
        if (n > ENET_PROTOCOL_MAXIMUM_MTU) {
            ++s.oversized;
            return 1;
        }
        if (n < 2) {
            ++s.unknown_source;
            return 1;
        }
        const enet_uint16 word = static_cast<enet_uint16>((d[0] << 8) | d[1]);  // network order
        const enet_uint16 peer_id = word & static_cast<enet_uint16>(~(ENET_PROTOCOL_HEADER_FLAG_MASK | ENET_PROTOCOL_HEADER_SESSION_MASK));
        const std::size_t header = (word & ENET_PROTOCOL_HEADER_FLAG_SENT_TIME) ? 4 : 2;
        if (peer_id == ENET_PROTOCOL_MAXIMUM_PEER_ID) {
            // No peer yet: only a connection request may come so (a client's
            // datagrams before the host answers carry the host's peer id).
            if (n > header && (d[header] & ENET_PROTOCOL_COMMAND_MASK) == ENET_PROTOCOL_COMMAND_CONNECT) return 0;
            ++s.unknown_source;
            return 1;
        }
        if (peer_id >= host->peerCount) {
            ++s.unknown_source;
            return 1;
        }
        const ENetPeer& p = host->peers[peer_id];
        if (p.state == ENET_PEER_STATE_DISCONNECTED || p.state == ENET_PEER_STATE_ZOMBIE ||
            p.address.host != host->receivedAddress.host || p.address.port != host->receivedAddress.port) {
            ++s.unknown_source;
            return 1;
        }
        return 0;
    }

    void configure() {
        host->intercept = &Impl::filter;
        // Room for bursts (a flood, 64 KB datagrams) before the kernel drops
        // datagrams nobody has counted.
        enet_socket_set_option(host->socket, ENET_SOCKOPT_RCVBUF, 4 << 20);
        host->maximumPacketSize = kMaxStateBytes + 1024;
        host->maximumWaitingData = 2 * (kMaxStateBytes + 1024);
        registry()[host] = this;
    }
    ENetPeer* peer(std::uint32_t c) const {
        const auto it = peers.find(c);
        return it == peers.end() ? nullptr : it->second;
    }
};

Transport::Transport(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Transport::~Transport() = default;

std::unique_ptr<Transport> Transport::listen(const std::string& host, std::uint16_t port, std::size_t max_peers) {
    startEnet();
    auto impl = std::make_unique<Impl>();
    const ENetAddress a = addressOf(host, port);
    impl->host = enet_host_create(&a, max_peers, 2, 0, 0);
    if (!impl->host)
        throw std::runtime_error("netplay: cannot listen on " + (host.empty() ? std::string("0.0.0.0") : host) + ":" + std::to_string(port) +
                                 " (is the port in use?)");
    impl->is_host = true;
    impl->host->duplicatePeers = max_peers;  // on loopback every peer has one address
    impl->configure();
    return std::unique_ptr<Transport>(new Transport(std::move(impl)));
}

std::unique_ptr<Transport> Transport::connect(const std::string& host, std::uint16_t port) {
    startEnet();
    auto impl = std::make_unique<Impl>();
    impl->host = enet_host_create(nullptr, 1, 2, 0, 0);
    if (!impl->host) throw std::runtime_error("netplay: cannot open a UDP socket");
    impl->configure();
    const ENetAddress a = addressOf(host, port);
    ENetPeer* p = enet_host_connect(impl->host, &a, 2, 0);
    if (!p) throw std::runtime_error("netplay: cannot connect to " + host + ":" + std::to_string(port));
    const std::uint32_t id = impl->next_connection++;
    p->data = reinterpret_cast<void*>(static_cast<std::uintptr_t>(id));
    impl->peers[id] = p;
    return std::unique_ptr<Transport>(new Transport(std::move(impl)));
}

std::uint16_t Transport::port() const { return impl_->host->address.port; }

bool Transport::poll(Event& e) {
    Impl& m = *impl_;
    ENetEvent ev;
    // A datagram larger than ENet's buffer (a 64 KB one) makes a service call
    // fail (-1) before the filter sees it: counted, and the next one read,
    // so a flood of them cannot hold the queue behind it.
    // At most this many calls (each reads up to 256 datagrams) before the
    // turn goes on: a flood must not keep a peer from its frames and its
    // silence check (what stays in the socket is read in the next turn).
    for (int budget = 0; budget < 32; ++budget) {
        const int got = enet_host_service(m.host, &ev, 0);
        if (got < 0) {
            ++m.stats.oversized;
            continue;
        }
        if (got == 0) {
            // ENet stops reading at an empty datagram (it takes the 0 bytes
            // for "nothing there", and that one is gone uncounted: no hook
            // sees it) and after 256 in one call: while the socket holds
            // more, read on, so that neither holds back those behind them.
            char byte = 0;
            if (::recv(m.host->socket, &byte, 1, MSG_PEEK | MSG_DONTWAIT) < 0) break;
            continue;
        }
        e = Event{};
        switch (ev.type) {
            case ENET_EVENT_TYPE_CONNECT: {
                std::uint32_t id = static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(ev.peer->data));
                if (id == 0 || m.peers.find(id) == m.peers.end()) {
                    id = m.next_connection++;
                    ev.peer->data = reinterpret_cast<void*>(static_cast<std::uintptr_t>(id));
                    m.peers[id] = ev.peer;
                }
                // ENet drops unreliable packets at the sender when the round
                // trip grows (its packet throttle): a jittery link or a state
                // sent to a joiner would starve the inputs. Inputs are a few
                // hundred bytes a frame: never throttle them.
                enet_peer_throttle_configure(ev.peer, ENET_PEER_PACKET_THROTTLE_INTERVAL, ENET_PEER_PACKET_THROTTLE_SCALE, 0);
                ev.peer->packetThrottle = ENET_PEER_PACKET_THROTTLE_SCALE;
                e.type = Event::Type::Connect;
                e.connection = id;
                return true;
            }
            case ENET_EVENT_TYPE_DISCONNECT: {
                const auto id = static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(ev.peer->data));
                ev.peer->data = nullptr;
                if (id == 0 || m.peers.erase(id) == 0) continue;
                e.type = Event::Type::Disconnect;
                e.connection = id;
                return true;
            }
            case ENET_EVENT_TYPE_RECEIVE: {
                const auto id = static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(ev.peer->data));
                if (id == 0 || m.peers.find(id) == m.peers.end()) {
                    enet_packet_destroy(ev.packet);
                    continue;
                }
                e.type = Event::Type::Receive;
                e.connection = id;
                e.channel = ev.channelID == 1 ? Channel::Unreliable : Channel::Reliable;
                e.data.assign(ev.packet->data, ev.packet->data + ev.packet->dataLength);
                enet_packet_destroy(ev.packet);
                return true;
            }
            case ENET_EVENT_TYPE_NONE: break;
        }
    }
    return false;
}

bool Transport::send(std::uint32_t connection, Channel channel, const std::vector<std::uint8_t>& data) {
    ENetPeer* p = impl_->peer(connection);
    if (!p || p->state != ENET_PEER_STATE_CONNECTED) return false;
    // Inputs: unreliable and sequenced (a late one is dropped by ENet); when
    // one is larger than the MTU ENet fragments it, unreliably too.
    const enet_uint32 flags = channel == Channel::Reliable ? ENET_PACKET_FLAG_RELIABLE : 0;
    ENetPacket* packet = enet_packet_create(data.data(), data.size(), flags);
    if (!packet) return false;
    if (enet_peer_send(p, static_cast<enet_uint8>(channel), packet) != 0) {
        enet_packet_destroy(packet);
        return false;
    }
    return true;
}

void Transport::flush() { enet_host_flush(impl_->host); }

void Transport::disconnect(std::uint32_t connection) {
    if (ENetPeer* p = impl_->peer(connection)) enet_peer_disconnect_later(p, 0);
}

void Transport::drop(std::uint32_t connection) {
    if (ENetPeer* p = impl_->peer(connection)) {
        p->data = nullptr;
        enet_peer_reset(p);
        impl_->peers.erase(connection);
    }
}

bool Transport::connected(std::uint32_t connection) const {
    const ENetPeer* p = impl_->peer(connection);
    return p && p->state == ENET_PEER_STATE_CONNECTED;
}

std::uint32_t Transport::rttMs(std::uint32_t connection) const {
    const ENetPeer* p = impl_->peer(connection);
    return p ? p->roundTripTime : 0;
}

std::string Transport::address(std::uint32_t connection) const {
    const ENetPeer* p = impl_->peer(connection);
    if (!p) return "?";
    char ip[64] = "?";
    enet_address_get_host_ip(&p->address, ip, sizeof ip);
    return std::string(ip) + ":" + std::to_string(p->address.port);
}

const TransportStats& Transport::stats() const { return impl_->stats; }

}  // namespace traction::netplay
