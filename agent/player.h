// SPDX-License-Identifier: MIT
#pragma once

#include <chrono>
#include <cstdint>
#include <fstream>
#include <memory>
#include <string>

#include <spdlog/logger.h>

#include "agent/team_play_adapter.h"
#include "net/protocol/messages.h"
#include "worldmodel/world_model.h"

namespace rc2d::net {
class UdpClient;
}

namespace rc2d::agent {

/// How `rc2d play` was asked to run.
struct PlayerOptions {
    std::string host = "127.0.0.1";
    std::uint16_t port = 6000;
    std::string team = "rc2d";
    bool goalie = false;
    int slot = 0;                  ///< formation number; 0 = the uniform number the server gives
    bool synch = false;            ///< act on (think) only (also switched on by the server)
    double timeout_s = 5.0;        ///< a server silent this long ends the player
    std::string record_path;       ///< if set: every datagram in and out, for accuracy replays
    double see_wait_ms = 20.0;     ///< real-time mode: how long to wait for see after sense_body
    /// Use (fullstate ...) as the belief when the server sends it (server::fullstate_l/r);
    /// false keeps the vision path (--ignore-fullstate).
    bool use_fullstate = true;
    TeamPlayConfig brain;          ///< brain settings (--intercept, --model, --formation, ...)
};

/// What happened during a run (also written to the log at exit).
struct PlayerStats {
    std::uint64_t cycles = 0;           ///< sense_body messages
    std::uint64_t sees = 0;
    std::uint64_t decisions = 0;
    std::uint64_t server_errors = 0;    ///< (error ...) replies
    std::uint64_t server_warnings = 0;  ///< (warning ...) replies
    std::uint64_t parse_failures = 0;
    std::uint64_t missed_commands = 0;  ///< dash/turn/turn_neck/change_view not in the counters
    std::uint64_t late_decisions = 0;   ///< real-time: sent more than 80 ms after sense_body
    std::uint64_t skipped_cycles = 0;   ///< a new sense_body came before we had acted
    std::uint64_t foreign_datagrams = 0;
    int last_time = 0;
};

/// Exit statuses of Player::run.
enum class PlayerExit : int {
    Ok = 0,           ///< time over, or stopped by SIGINT/SIGTERM
    ServerSilent = 2, ///< no message for timeout_s
    InitRefused = 3,  ///< the server answered the init with an error
    SocketError = 4,
};

/// One rc2d player process: connects, keeps the world model, acts every cycle.
class Player {
public:
    Player(PlayerOptions options, std::shared_ptr<spdlog::logger> log);
    ~Player();
    /// Runs until time over, a stop signal or a silent server; returns the exit status.
    int run();
    const PlayerStats& stats() const { return stats_; }
    const wm::WorldModel& worldModel() const { return wm_; }

private:
    void handle(std::string_view text);
    void act();
    void send(const std::string& text);
    void record(char dir, std::string_view text);
    void checkCounters(const net::SenseBody& sb);
    void logSummary(const char* why) const;

    PlayerOptions opt_;
    std::shared_ptr<spdlog::logger> log_;
    std::unique_ptr<net::UdpClient> udp_;
    wm::WorldModel wm_;
    std::unique_ptr<TeamPlay> team_;
    PlayerStats stats_;
    std::ofstream record_;
    bool initialised_ = false;
    bool init_refused_ = false;
    bool synch_active_ = false;
    bool pending_ = false;       // a cycle started and we have not acted yet
    bool finished_ = false;
    std::chrono::steady_clock::time_point cycle_start_;
    std::optional<net::SenseBody> last_sb_;
    physics::PlayerCommands sent_last_;
    bool sent_view_ = false;
    bool acted_last_cycle_ = false;
};

}  // namespace rc2d::agent
