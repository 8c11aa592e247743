// SPDX-License-Identifier: MIT
#pragma once

// The trainer's connection to rcssserver's coach port: UDP (net/udp) plus the trainer
// protocol (net/protocol), keeping what the benchmark needs from the messages: the latest
// see_global, the parameters and player types, the referee's messages and error replies.

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "net/protocol/trainer_commands.h"
#include "net/protocol/trainer_messages.h"
#include "net/udp/udp_client.h"
#include "sim/params/player_type.h"
#include "sim/params/server_params.h"

namespace rc2d::rig {

enum class WaitResult : std::uint8_t {
    Think,        ///< a (think) arrived; answer it with (done)
    Timeout,      ///< none within the timeout
    Interrupted,  ///< SIGINT/SIGTERM (see stopSignal())
    Aborted,      ///< the health check reported a problem (see abortReason())
    Error,        ///< socket error (see abortReason())
};

class TrainerLink {
public:
    /// A socket towards host:port (the coach port). Throws at start-up if it cannot be opened.
    TrainerLink(const std::string& host, std::uint16_t port);

    /// Makes SIGINT/SIGTERM end waits with Interrupted (call once, before starting children).
    void enableSignalStop() { udp_.enableSignalStop(); }
    int stopSignal() const { return udp_.stopSignal(); }

    /// Called while waiting, about every poll interval; a returned text aborts the wait.
    using HealthCheck = std::function<std::optional<std::string>()>;
    void setHealthCheck(HealthCheck check) { health_ = std::move(check); }

    /// Sends (init (version 19)) until (init ok) arrives or `timeout` passes. false on
    /// failure: abortReason() says why, stopSignal() is set if a signal ended it.
    bool connect(std::chrono::milliseconds timeout);

    void send(const net::trainer::Command& command);

    /// Handles messages until a (think).
    WaitResult waitThink(std::chrono::milliseconds timeout);

    /// The latest see_global (nullptr before the first).
    const net::SeeGlobal* see() const { return has_see_ ? &see_ : nullptr; }
    const params::ServerParams& serverParams() const { return server_; }
    bool haveServerParams() const { return have_server_; }
    /// The player type with this id from (player_type ...), if received.
    const params::PlayerType* playerType(int id) const;

    /// The last referee message since resetReferee().
    const std::optional<std::string>& referee() const { return referee_; }
    void resetReferee() { referee_.reset(); }

    /// (error ...) and (warning ...) replies, and messages that did not parse (first 50).
    const std::vector<std::string>& serverErrors() const { return errors_; }
    std::uint64_t thinks() const { return thinks_; }
    const std::string& abortReason() const { return abort_reason_; }

    /// Writes every datagram to this stream (R/S lines) when set.
    void setProtocolLog(std::function<void(char, std::string_view)> log) { log_ = std::move(log); }

private:
    void handle(std::string_view text);
    void noteError(std::string text);

    net::UdpClient udp_;
    HealthCheck health_;
    net::SeeGlobal see_;
    bool has_see_ = false;
    params::ServerParams server_ = params::ServerParams::v19Defaults();
    bool have_server_ = false;
    std::map<int, params::PlayerType> types_;
    std::optional<std::string> referee_;
    std::vector<std::string> errors_;
    std::uint64_t thinks_ = 0;
    std::string abort_reason_;
    std::function<void(char, std::string_view)> log_;
    std::chrono::steady_clock::time_point next_health_{};
};

}  // namespace rc2d::rig
