// SPDX-License-Identifier: MIT
#pragma once

// One intercept trial on a real server as a pure state machine: fed the trainer's view at each
// (think), it says which trainer commands to send before (done) and, at the end, the outcome.
// The protocol (docs/benchmarks.md "Real-server intercept"; cycle-level detail in the shared
// rig's README): PARK in before_kick_off, LAUNCH the pre-step state with play_on, check the
// start one cycle later (retry on mismatch), then count cycles until the ball is kickable.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "learning/episode.h"
#include "net/protocol/trainer_commands.h"
#include "rig/start_check.h"
#include "skills/intercept/intercept_env.h"

namespace rc2d::rig {

enum class TrialStatus : std::uint8_t { Ok, Timeout, Playmode, SetupFailed, PlayerLost };
/// "ok", "timeout", "playmode", "setup_failed", "player_lost".
std::string_view statusName(TrialStatus status);

struct TrialConfig {
    std::string team;  ///< the tested player's team name
    int unum = 2;
    int player_type = 0;           ///< recorded in the result
    std::optional<int> change_type;  ///< send (change_player_type TEAM UNUM T) with the first park
    int horizon = skills::kInterceptHorizon;  ///< cycles; at n >= horizon the trial is a timeout
    int park_cycles = 1;           ///< thinks between PARK and LAUNCH (>= 1)
    int max_retries = 3;           ///< set-up retries before setup_failed
    int max_frozen_waits = 30;     ///< re-parks while the player is tackle/foul-frozen
    bool noisy = false;            ///< accept one step of movement noise at the start
    StartTolerance tolerance;
    LaunchModel launch;            ///< decays and noise of the server and the player's type
    double kickable_area = 1.085;  ///< m, player_size + kickable_margin + ball_size
};

/// The tested player in one see_global.
struct PlayerView {
    double x = 0, y = 0, vx = 0, vy = 0;
    double body_deg = 0;
    bool tackling = false, kicking = false, fouled = false;
};

/// What the trainer knows at a (think).
struct Observation {
    int time = 0;  ///< see_global time of this cycle
    double ball_x = 0, ball_y = 0, ball_vx = 0, ball_vy = 0;
    std::optional<PlayerView> me;  ///< absent: the player is not on the field
    /// The last referee message since the last launch (reset_referee), if any.
    std::optional<std::string> referee;
};

/// One failed start check.
struct RetryRecord {
    int t = 0;         ///< time of the checked see_global
    int t_launch = 0;  ///< time of the launch think
    StartDeviation error;
    std::optional<StartConsistency> consistency;  ///< noisy mode
};

struct TrialResult {
    std::int64_t id = 0;
    TrialStatus status = TrialStatus::PlayerLost;
    std::optional<int> cycles;       ///< only for ok
    std::optional<std::string> playmode;  ///< the referee message that ended a playmode trial
    std::optional<int> t_start;      ///< game time of the first cycle the player acts on
    std::optional<int> t_end;
    double final_dist = 0, min_dist = 0;  ///< m (valid when t_end is set)
    int setup_retries = 0;
    std::optional<StartDeviation> start_error;  ///< set for ok/timeout/playmode
    std::optional<StartDeviation> start_bound;  ///< noisy mode
    std::optional<StartConsistency> start_consistency;  ///< noisy mode
    std::optional<StartState> start_state;      ///< noisy mode: the observed start
    std::vector<RetryRecord> retry_errors;
    std::optional<int> kicked_at;  ///< first n at which see_global flags a kick
    double kickable_area = 0;
    int player_type = 0;

    /// ok, timeout or playmode: the trial ran from a valid start.
    bool measured() const;
};

/// What to do in the current think.
struct TrialStep {
    std::vector<net::trainer::Command> commands;  ///< send (after the command delay), then (done)
    bool reset_referee = false;  ///< forget referee messages seen so far (with the launch)
    bool finished = false;       ///< result() is final; the think is still unanswered
};

class Trial {
public:
    Trial(const learn::Situation& situation, TrialConfig config);

    /// Advances on one (think) with the view of that cycle. Must not be called once finished.
    TrialStep onThink(const Observation& obs);

    bool finished() const { return phase_ == Phase::Finished; }
    const TrialResult& result() const { return result_; }

private:
    enum class Phase : std::uint8_t { Start, Parked, Launched, Running, Finished };

    TrialStep park();
    TrialStep launch(const Observation& obs);
    TrialStep check(const Observation& obs);
    TrialStep run(const Observation& obs);
    TrialStep finish(TrialStatus status);

    learn::Situation s_;
    TrialConfig cfg_;
    Phase phase_ = Phase::Start;
    int parked_thinks_ = 0;
    int frozen_waits_ = 0;
    int t_launch_ = 0;
    bool type_sent_ = false;
    TrialResult result_;
};

}  // namespace rc2d::rig
