// SPDX-License-Identifier: MIT
#pragma once

// A scripted stand-in for rcssserver on loopback, as far as the benchmark sees it: a coach
// port that answers (init (version 19)) with the real v19 trainer handshake from a second
// (per-client) port, replies (ok ...) to trainer commands, and runs synch-mode cycles
// (see_global, referee hears, (think), wait for (done)) over a minimal world: ball and players
// drift with their decays, before_kick_off freezes the clock and zeroes velocities, a ball
// beyond the touch or goal lines makes the referee announce kick_in/goal_kick. A player port
// puts a player on the field for each (init ...) and takes it off on (bye).

#include <atomic>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace rc2d::rig::testing {

struct FakeBody {
    std::string team;
    int unum = 0;
    double x = 0, y = 0, vx = 0, vy = 0, body = 0;
};

class FakeCoachServer {
public:
    /// `initial_players`: on the field from the start (for runs without player commands).
    explicit FakeCoachServer(std::vector<FakeBody> initial_players = {});
    ~FakeCoachServer();

    std::uint16_t coachPort() const { return coach_port_; }
    std::uint16_t playerPort() const { return player_port_; }

    /// Called at each launch, i.e. (change_mode play_on), with its count (0-based) and the ball
    /// state the trainer just set; may change it (to fake a misplaced start or noise).
    using LaunchHook = std::function<void(int launch, double& bx, double& by, double& bvx,
                                          double& bvy)>;
    void setLaunchHook(LaunchHook hook) { hook_ = std::move(hook); }

    /// Every trainer datagram received, in order (thread-safe copy).
    std::vector<std::string> received() const;
    int cycles() const { return cycles_.load(); }
    /// (bye) datagrams from players.
    int byes() const { return byes_.load(); }

    void stop();

private:
    void run();
    struct Impl;
    Impl* impl_ = nullptr;
    std::uint16_t coach_port_ = 0, player_port_ = 0;
    LaunchHook hook_;
    std::atomic<bool> stop_{false};
    std::atomic<int> cycles_{0};
    std::atomic<int> byes_{0};
    mutable std::mutex mu_;
    std::vector<std::string> received_;
    std::thread thread_;
};

}  // namespace rc2d::rig::testing
