// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "replay/game_log.h"
#include "sim/physics/model.h"
#include "sim/physics/state.h"

namespace rc2d::replay {

/// A player named by side and uniform number.
struct PlayerId {
    physics::Side side = physics::Side::Left;
    int unum = 0;
    bool operator==(const PlayerId&) const = default;
};

/// How a loose-ball phase ended.
enum class PhaseEnd {
    Reached,     ///< some player had the ball in its kickable area
    ModeChange,  ///< the play mode left play_on with nobody kickable (ball out, goal, ...)
    LogEnd,      ///< the log stops during the phase
};

/// One loose-ball phase of a recorded match: in play_on, no player can kick the ball, and the
/// ball moves. Starts at the first such frame after a frame in which someone could kick it (or
/// the mode was not play_on), ends at the first frame in which a player can kick it or the
/// mode changes.
struct LooseBallSituation {
    int id = 0;                  ///< 0-based index in extraction order
    std::size_t start_frame = 0; ///< index into GameLog::frames
    std::size_t end_frame = 0;   ///< the first frame after the phase (or the last frame)
    int start_time = 0;
    int end_time = 0;
    Frame start;                 ///< ball and every player at the start (a copy)
    PhaseEnd end = PhaseEnd::LogEnd;
    PlayMode end_mode = PlayMode::PlayOn;
    /// The player who reached it first (closest among those kickable in end_frame).
    std::optional<PlayerId> first;
    std::vector<PlayerId> reachers;  ///< everyone kickable in end_frame
    /// Cycles from start to the first reach: end_time - start_time (the benchmark's k).
    int cycles = 0;
    /// Who last had the ball kickable before the phase (the passer), if anyone.
    std::optional<PlayerId> last_kicker;
};

/// Thresholds of the extraction.
struct ExtractionOptions {
    double min_ball_speed = 0.1;  ///< m/cycle at the start frame ("the ball moves")
};

/// kickable area of a player of the given type in the log's model: player_size +
/// kickable_margin + ball_size (Player::isKickable, in metres).
double kickableArea(const GameLog& log, int type);

/// Every loose-ball phase of the log, in time order.
std::vector<LooseBallSituation> extractSituations(const GameLog& log,
                                                  const ExtractionOptions& opts = {});

/// The physics model of the match: its server_param and its player types (type 0 only if the
/// log has no player_type lines).
physics::Model modelFromLog(const GameLog& log);

/// The physics state of a recorded player: committed angles, accel 0, pending = committed.
physics::PlayerState toPlayerState(const PlayerFrame& p);

/// The physics state of a recorded ball.
physics::BallState toBallState(const BallFrame& b);

}  // namespace rc2d::replay
