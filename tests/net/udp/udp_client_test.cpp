// SPDX-License-Identifier: MIT
// Loopback tests of the UDP transport against a fake server made of plain Asio sockets.
#include "net/udp/udp_client.h"

#include <gtest/gtest.h>

#include <array>
#include <csignal>
#include <thread>

#include <utility>  // boost 1.74 asio/awaitable.hpp uses std::exchange without including it

#include <boost/asio.hpp>

namespace {

namespace asio = boost::asio;
using asio::ip::udp;
using namespace std::chrono_literals;
using rc2d::net::RecvStatus;
using rc2d::net::UdpClient;

/// One socket of the fake server, bound to an address on loopback.
struct FakeSocket {
    asio::io_context io;
    udp::socket sock{io};
    explicit FakeSocket(const char* addr = "127.0.0.1") {
        sock.open(udp::v4());
        sock.bind(udp::endpoint(asio::ip::make_address(addr), 0));
    }
    std::uint16_t port() const { return sock.local_endpoint().port(); }
    /// Blocking receive with a generous deadline, so a broken client fails the test instead
    /// of hanging it.
    std::string recv(udp::endpoint& from) {
        std::array<char, 4096> buf{};
        std::size_t n = 0;
        bool done = false;
        sock.async_receive_from(asio::buffer(buf), from, [&](auto ec, std::size_t len) {
            done = !ec;
            n = len;
        });
        io.restart();
        io.run_for(2s);
        if (!done) {
            sock.cancel();
            io.restart();
            io.run();
            return "<nothing>";
        }
        return std::string(buf.data(), n);
    }
    void sendTo(const udp::endpoint& to, const std::string& s) { sock.send_to(asio::buffer(s), to); }
};

TEST(UdpClient, LocksToThePortTheServerAnswersFrom) {
    FakeSocket init_port;
    FakeSocket player_port;
    UdpClient client("127.0.0.1", init_port.port());
    ASSERT_TRUE(client.send("(init T (version 19))"));

    udp::endpoint client_ep;
    EXPECT_EQ(init_port.recv(client_ep), "(init T (version 19))");
    EXPECT_EQ(client_ep.port(), client.localPort());
    EXPECT_FALSE(client.peerLocked());

    // The reply comes from the per-player port, as rcssserver does.
    player_port.sendTo(client_ep, "(init l 1 before_kick_off)");
    auto r = client.receive(1s);
    ASSERT_EQ(r.status, RecvStatus::Ok);
    EXPECT_EQ(r.data, "(init l 1 before_kick_off)");
    EXPECT_TRUE(client.peerLocked());
    EXPECT_EQ(client.peerPort(), player_port.port());

    // Every later send goes to the per-player port only.
    ASSERT_TRUE(client.send("(turn 30)"));
    udp::endpoint from;
    EXPECT_EQ(player_port.recv(from), "(turn 30)");
    EXPECT_EQ(from.port(), client.localPort());
    EXPECT_EQ(client.sent(), 2u);
    EXPECT_EQ(client.received(), 1u);
}

TEST(UdpClient, DropsAndCountsForeignDatagrams) {
    FakeSocket init_port;
    FakeSocket player_port;
    FakeSocket other_port;                 // same address, another port
    FakeSocket other_host("127.0.0.2");    // another address on loopback
    UdpClient client("127.0.0.1", init_port.port());
    ASSERT_TRUE(client.send("(init T (version 19))"));
    udp::endpoint client_ep;
    init_port.recv(client_ep);

    // Before the peer is known, another host is not the server.
    other_host.sendTo(client_ep, "(spoof 1)");
    player_port.sendTo(client_ep, "(init l 1 before_kick_off)");
    auto r = client.receive(1s);
    ASSERT_EQ(r.status, RecvStatus::Ok);
    EXPECT_EQ(r.data, "(init l 1 before_kick_off)");
    EXPECT_EQ(client.droppedForeign(), 1u);

    // After locking, the init port itself and other ports are foreign too.
    init_port.sendTo(client_ep, "(spoof 2)");
    other_port.sendTo(client_ep, "(spoof 3)");
    other_host.sendTo(client_ep, "(spoof 4)");
    player_port.sendTo(client_ep, "(sense_body 0)");
    r = client.receive(1s);
    ASSERT_EQ(r.status, RecvStatus::Ok);
    EXPECT_EQ(r.data, "(sense_body 0)");
    EXPECT_EQ(client.droppedForeign(), 4u);
    EXPECT_EQ(client.received(), 2u);

    // Foreign traffic alone never ends a wait with data.
    other_port.sendTo(client_ep, "(spoof 5)");
    r = client.receive(150ms);
    EXPECT_EQ(r.status, RecvStatus::Timeout);
    EXPECT_EQ(client.droppedForeign(), 5u);
}

TEST(UdpClient, ReceiveTimesOutAfterTheGivenTime) {
    FakeSocket init_port;
    UdpClient client("127.0.0.1", init_port.port());
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = client.receive(120ms);
    const auto waited = std::chrono::steady_clock::now() - t0;
    EXPECT_EQ(r.status, RecvStatus::Timeout);
    EXPECT_GE(waited, 110ms);
    EXPECT_LT(waited, 2s);  // loose: the machine is shared
}

TEST(UdpClient, BinaryPayloadIsDeliveredVerbatim) {
    FakeSocket init_port;
    UdpClient client("127.0.0.1", init_port.port());
    ASSERT_TRUE(client.send(std::string("(bye)\0", 6)));
    udp::endpoint client_ep;
    EXPECT_EQ(init_port.recv(client_ep), std::string("(bye)\0", 6));
    init_port.sendTo(client_ep, std::string("(think)\0", 8));
    const auto r = client.receive(1s);
    ASSERT_EQ(r.status, RecvStatus::Ok);
    EXPECT_EQ(r.data, std::string("(think)\0", 8));
}

TEST(UdpClient, RequestStopInterruptsAWaitFromAnotherThread) {
    FakeSocket init_port;
    UdpClient client("127.0.0.1", init_port.port());
    std::thread stopper([&] {
        std::this_thread::sleep_for(50ms);
        client.requestStop();
    });
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = client.receive(5s);
    stopper.join();
    EXPECT_EQ(r.status, RecvStatus::Interrupted);
    EXPECT_LT(std::chrono::steady_clock::now() - t0, 4s);
    EXPECT_TRUE(client.stopRequested());
    // Once stopped, it stays stopped.
    EXPECT_EQ(client.receive(1s).status, RecvStatus::Interrupted);
}

TEST(UdpClient, SigtermInterruptsAndIsReported) {
    FakeSocket init_port;
    UdpClient client("127.0.0.1", init_port.port());
    client.enableSignalStop();
    std::raise(SIGTERM);  // queued by the signal set, seen by the next receive
    const auto r = client.receive(3s);
    EXPECT_EQ(r.status, RecvStatus::Interrupted);
    EXPECT_EQ(client.stopSignal(), SIGTERM);
    // The socket still works for the farewell datagram.
    EXPECT_TRUE(client.send("(bye)"));
    udp::endpoint ep;
    EXPECT_EQ(init_port.recv(ep), "(bye)");
}

}  // namespace
