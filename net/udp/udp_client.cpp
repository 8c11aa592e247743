// SPDX-License-Identifier: MIT
#include "net/udp/udp_client.h"

#include <array>
#include <atomic>
#include <csignal>
#include <stdexcept>

#include <utility>  // boost 1.74 asio/awaitable.hpp uses std::exchange without including it

#include <boost/asio.hpp>

namespace rc2d::net {

namespace asio = boost::asio;
using asio::ip::udp;

struct UdpClient::Impl {
    asio::io_context io;
    udp::socket socket{io};
    udp::endpoint initial;  // the configured host:port
    udp::endpoint peer;     // where datagrams go now
    udp::endpoint from;     // sender of the datagram being received
    bool locked = false;
    std::atomic<bool> stop{false};
    std::atomic<int> stop_signal{0};
    std::unique_ptr<asio::signal_set> signals;
    std::array<char, 65536> buffer{};  // larger than any rcssserver datagram (server_param ~6 kB)
    std::uint64_t dropped = 0;
    std::uint64_t accepted = 0;
    std::uint64_t sent = 0;
};

UdpClient::UdpClient(const std::string& host, std::uint16_t port) : impl_(std::make_unique<Impl>()) {
    boost::system::error_code ec;
    udp::resolver resolver(impl_->io);
    const auto results = resolver.resolve(udp::v4(), host, std::to_string(port), ec);
    if (ec || results.empty()) {
        throw std::runtime_error("cannot resolve " + host + ":" + std::to_string(port) + ": " +
                                 ec.message());
    }
    impl_->initial = *results.begin();
    impl_->peer = impl_->initial;
    impl_->socket.open(udp::v4(), ec);
    if (!ec) impl_->socket.bind(udp::endpoint(udp::v4(), 0), ec);
    if (ec) throw std::runtime_error("cannot open a UDP socket: " + ec.message());
}

UdpClient::~UdpClient() = default;

bool UdpClient::send(std::string_view bytes) {
    boost::system::error_code ec;
    impl_->socket.send_to(asio::buffer(bytes.data(), bytes.size()), impl_->peer, 0, ec);
    if (ec) return false;
    ++impl_->sent;
    return true;
}

RecvResult UdpClient::receive(std::chrono::milliseconds timeout) {
    using Clock = std::chrono::steady_clock;
    Impl& m = *impl_;
    const auto deadline = Clock::now() + timeout;
    for (;;) {
        if (m.stop) return {RecvStatus::Interrupted, {}, {}};
        bool done = false;
        boost::system::error_code rec;
        std::size_t n = 0;
        m.socket.async_receive_from(asio::buffer(m.buffer), m.from,
                                    [&](const boost::system::error_code& e, std::size_t len) {
                                        done = true;
                                        rec = e;
                                        n = len;
                                    });
        m.io.restart();
        // run_one_for, not run_for: the signal set keeps the context busy forever, so only
        // single handlers tell us that the receive completed.
        while (!done && !m.stop) {
            const auto now = Clock::now();
            if (now >= deadline) break;
            m.io.run_one_for(deadline - now);
        }
        if (!done) {
            // Cancel and wait for the handler so `rec`/`n` are never touched after we return.
            // A datagram that raced the cancel completes without error and is used below.
            boost::system::error_code ignored;
            m.socket.cancel(ignored);
            while (!done) m.io.run_one();
        }
        if (rec == asio::error::operation_aborted) {
            return {m.stop ? RecvStatus::Interrupted : RecvStatus::Timeout, {}, {}};
        }
        if (rec) {
            // Linux reports an ICMP port-unreachable from an earlier send as a receive error;
            // that is a network condition, not a datagram, and does not end the wait.
            if (rec == asio::error::connection_refused) {
                if (Clock::now() >= deadline) return {RecvStatus::Timeout, {}, {}};
                continue;
            }
            return {RecvStatus::Error, {}, rec.message()};
        }
        bool ours = false;
        if (m.locked) {
            ours = (m.from == m.peer);
        } else if (m.from.address() == m.initial.address()) {
            // The first reply from the server's host fixes the per-client port.
            m.peer = m.from;
            m.locked = true;
            ours = true;
        }
        if (!ours) {
            ++m.dropped;
            if (Clock::now() >= deadline) return {RecvStatus::Timeout, {}, {}};
            continue;
        }
        ++m.accepted;
        return {RecvStatus::Ok, std::string(m.buffer.data(), n), {}};
    }
}

void UdpClient::enableSignalStop() {
    Impl& m = *impl_;
    if (m.signals) return;
    m.signals = std::make_unique<asio::signal_set>(m.io, SIGINT, SIGTERM);
    m.signals->async_wait([&m](const boost::system::error_code& ec, int sig) {
        if (ec) return;
        m.stop_signal = sig;
        m.stop = true;
        boost::system::error_code ignored;
        m.socket.cancel(ignored);
    });
}

void UdpClient::requestStop() {
    impl_->stop = true;
    asio::post(impl_->io, [this] {
        boost::system::error_code ignored;
        impl_->socket.cancel(ignored);
    });
}

bool UdpClient::stopRequested() const { return impl_->stop; }
int UdpClient::stopSignal() const { return impl_->stop_signal; }
bool UdpClient::peerLocked() const { return impl_->locked; }
std::uint16_t UdpClient::peerPort() const { return impl_->peer.port(); }
std::uint16_t UdpClient::localPort() const {
    boost::system::error_code ec;
    const auto ep = impl_->socket.local_endpoint(ec);
    return ec ? 0 : ep.port();
}
std::uint64_t UdpClient::droppedForeign() const { return impl_->dropped; }
std::uint64_t UdpClient::received() const { return impl_->accepted; }
std::uint64_t UdpClient::sent() const { return impl_->sent; }

}  // namespace rc2d::net
