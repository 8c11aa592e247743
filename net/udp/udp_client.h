// SPDX-License-Identifier: MIT
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

namespace rc2d::net {

/// Why a receive returned.
enum class RecvStatus {
    Ok,           ///< a datagram from the peer is in RecvResult::data
    Timeout,      ///< nothing from the peer within the timeout
    Interrupted,  ///< a stop signal (SIGINT/SIGTERM, when enabled) or requestStop()
    Error,        ///< a socket error; RecvResult::error says which
};

/// The text of a server datagram: the server ends every message with a NUL (and some with a
/// newline or a space); those trailing bytes are not part of the s-expression.
inline std::string_view datagramText(std::string_view s) {
    while (!s.empty() && (s.back() == '\0' || s.back() == '\n' || s.back() == ' ')) s.remove_suffix(1);
    return s;
}

struct RecvResult {
    RecvStatus status = RecvStatus::Timeout;
    std::string data;   ///< the datagram bytes, verbatim (no NUL stripping)
    std::string error;  ///< only for RecvStatus::Error
};

/// A UDP client for one peer, e.g. one rcssserver player connection.
///
/// The first datagram goes to the configured host:port. The server answers from a fresh
/// per-client port, so the first datagram that comes back from the host's address (any port)
/// "locks" the peer: from then on sends go to that endpoint only, and datagrams from any other
/// address or port are dropped and counted. Before locking, datagrams from other addresses are
/// dropped too. No exceptions after construction: errors come back as values.
class UdpClient {
public:
    /// Resolves host (IPv4) and opens a socket on an ephemeral local port. Throws
    /// std::runtime_error if the host cannot be resolved or the socket cannot be opened
    /// (start-up only).
    UdpClient(const std::string& host, std::uint16_t port);
    ~UdpClient();
    UdpClient(const UdpClient&) = delete;
    UdpClient& operator=(const UdpClient&) = delete;

    /// Sends the bytes as one datagram to the current peer (the locked endpoint once known,
    /// else the configured host:port). Returns false on a socket error.
    bool send(std::string_view bytes);

    /// Waits at most `timeout` for the next datagram from the peer; foreign datagrams are
    /// dropped (counted) and do not end the wait.
    RecvResult receive(std::chrono::milliseconds timeout);

    /// Makes SIGINT and SIGTERM end any current or later receive with Interrupted (handled
    /// through the client's own io context; call once, at start-up).
    void enableSignalStop();
    /// Ends the current or next receive with Interrupted (thread-safe).
    void requestStop();
    /// true once a stop signal or requestStop() has been seen.
    bool stopRequested() const;
    /// The signal number that stopped the client, 0 if none.
    int stopSignal() const;

    /// true once a reply has fixed the peer endpoint.
    bool peerLocked() const;
    /// The port datagrams go to now (the configured one until locked).
    std::uint16_t peerPort() const;
    /// The local port of the socket.
    std::uint16_t localPort() const;
    /// Datagrams dropped because they came from another address or port.
    std::uint64_t droppedForeign() const;
    /// Datagrams accepted from the peer.
    std::uint64_t received() const;
    /// Datagrams sent.
    std::uint64_t sent() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace rc2d::net
