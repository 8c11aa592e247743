// SPDX-License-Identifier: MIT
#pragma once

// `rc2d coach`: the online coach. It learns the server's parameters and the heterogeneous
// types from the handshake, substitutes types for the formation's roles before the first
// kick-off (team/type_assignment.h) and then stays connected for the match: it answers (think)
// with (done) in synch mode, logs every reply and ends at time over, on SIGINT/SIGTERM or when
// the server falls silent.

#include <array>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <spdlog/logger.h>

#include "net/protocol/messages.h"
#include "sim/params/player_params.h"
#include "sim/params/player_type.h"
#include "sim/params/server_params.h"
#include "team/formation.h"
#include "team/type_assignment.h"

namespace rc2d::agent {

/// How `rc2d coach` was asked to run.
struct CoachOptions {
    std::string host = "127.0.0.1";
    std::uint16_t port = 6002;  ///< the server's online coach port (server::olcoach_port)
    std::string team = "rc2d";
    double timeout_s = 10.0;    ///< a server silent this long ends the coach
    bool assign = true;         ///< false: only watch (no substitutions)
};

/// What the coach saw (logged at exit).
struct CoachStats {
    std::uint64_t messages = 0;
    std::uint64_t parse_failures = 0;
    std::uint64_t errors = 0;       ///< (error ...) replies
    std::uint64_t warnings = 0;     ///< (warning ...) replies
    std::uint64_t substitutions_sent = 0;
    std::uint64_t substitutions_ok = 0;
    int last_time = 0;
};

/// The coach's protocol logic without a socket: feed it every datagram, send what it returns.
class CoachSession {
public:
    CoachSession(std::string team, std::array<team::RoleKind, 11> roles, bool assign,
                 std::shared_ptr<spdlog::logger> log);

    /// The first datagram: (init TEAM (version 19)).
    std::string initCommand() const;
    /// Handles one datagram from the server; returns the commands to send now, in order.
    std::vector<std::string> handle(std::string_view datagram);

    /// true after time_over (the coach then says bye and ends).
    bool finished() const { return finished_; }
    /// true when the server answered the init with an error.
    bool initRefused() const { return init_refused_; }
    /// true once the substitutions have been sent (or were given up).
    bool assignmentDone() const { return assignment_done_; }
    /// The type of each unum (index unum-1) as the server confirmed it, -1 when not known.
    const std::array<int, 11>& types() const { return types_; }
    const CoachStats& stats() const { return stats_; }
    /// One line about what happened, for the log at exit.
    std::string summary() const;

private:
    std::vector<std::string> maybeAssign();
    void onReply(bool ok, const std::string& what);

    std::string team_;
    std::array<team::RoleKind, 11> roles_;
    bool assign_ = true;
    std::shared_ptr<spdlog::logger> log_;
    CoachStats stats_;
    params::ServerParams sp_ = params::ServerParams::v19Defaults();
    params::PlayerParams pp_ = params::PlayerParams::v19Defaults();
    std::vector<std::optional<params::PlayerType>> received_types_;
    bool have_server_param_ = false, have_player_param_ = false;
    bool initialised_ = false;
    std::optional<net::Side> side_;
    net::PlayMode mode_ = net::PlayMode::BeforeKickOff;  ///< a coach of a fresh match starts here
    bool kicked_off_ = false;       ///< a kick-off or any cycle > 0 seen: substitutions would count
    bool assignment_done_ = false;
    bool eye_sent_ = false;
    bool finished_ = false;
    bool init_refused_ = false;
    std::deque<team::Substitution> outstanding_;  ///< sent, reply pending (the server answers in order)
    std::vector<team::Substitution> retry_;       ///< "no_such_player": the player was not there yet
    int retry_rounds_ = 0;
    int see_since_retry_ = 0;
    std::array<int, 11> types_{};
};

/// Exit statuses of runCoach.
enum class CoachExit : int {
    Ok = 0,            ///< time over, or stopped by SIGINT/SIGTERM
    ServerSilent = 2,  ///< no message for timeout_s
    InitRefused = 3,   ///< the server answered the init with an error
    SocketError = 4,
};

/// Connects, runs the session until it ends; returns a CoachExit status.
int runCoach(const CoachOptions& options, const team::Formation& formation,
             std::shared_ptr<spdlog::logger> log);

}  // namespace rc2d::agent
