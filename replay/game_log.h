// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "replay/line_source.h"
#include "sim/geom/vec2.h"
#include "sim/params/player_params.h"
#include "sim/params/player_type.h"
#include "sim/params/server_params.h"
#include "sim/physics/play_mode.h"
#include "sim/physics/state.h"

namespace rc2d::replay {

using geom::Vec2;
using physics::PlayMode;

/// Player state bits of a show frame (rcssserver types.h PlayerState).
namespace state_bits {
inline constexpr std::uint32_t kStand = 0x1;
inline constexpr std::uint32_t kKick = 0x2;
inline constexpr std::uint32_t kKickFault = 0x4;
inline constexpr std::uint32_t kGoalie = 0x8;
inline constexpr std::uint32_t kCatch = 0x10;
inline constexpr std::uint32_t kCatchFault = 0x20;
inline constexpr std::uint32_t kBallCollide = 0x400;
inline constexpr std::uint32_t kPlayerCollide = 0x800;
inline constexpr std::uint32_t kTackle = 0x1000;
inline constexpr std::uint32_t kTackleFault = 0x2000;
inline constexpr std::uint32_t kPostCollide = 0x10000;
inline constexpr std::uint32_t kFoulCharged = 0x20000;
inline constexpr std::uint32_t kRedCard = 0x80000;
}  // namespace state_bits

/// One player in one show frame, as the game log records it (positions/velocities quantised
/// to 1e-4, angles to 1e-3 degrees; velocity is post-decay, as in fullstate).
struct PlayerFrame {
    physics::Side side = physics::Side::Left;
    int unum = 0;
    int type = 0;                 ///< heterogeneous type id
    std::uint32_t state = 0;      ///< state_bits; 0 = disabled
    Vec2 pos;                     ///< m
    Vec2 vel;                     ///< m/cycle
    double body_deg = 0.0;        ///< absolute body direction
    double neck_deg = 0.0;        ///< neck relative to the body
    std::optional<Vec2> point_to; ///< arm target, when pointing
    bool high_quality = true;     ///< view quality h/l
    double view_width_deg = 90.0;
    double focus_dist = 0.0;      ///< v6 (fp dist dir); 0 before v6
    double focus_dir_deg = 0.0;
    double stamina = 0.0;
    double effort = 0.0;
    double recovery = 0.0;
    std::optional<double> capacity;  ///< stamina capacity, v5+
    std::optional<physics::Side> attention_side;  ///< (f side unum): attentionto target
    int attention_unum = 0;
    std::array<int, 12> counts{};  ///< kick dash turn catch move turn_neck change_view say
                                   ///< tackle pointto attentionto [change_focus, v6]
    int n_counts = 0;

    bool enabled() const { return state != 0; }
    bool goalie() const { return (state & state_bits::kGoalie) != 0; }
};

/// The ball in one show frame.
struct BallFrame {
    Vec2 pos;  ///< m
    Vec2 vel;  ///< m/cycle, post-decay
};

/// One (show ...) line together with the play mode and score in force when it was written.
struct Frame {
    int time = 0;
    int stoppage = 0;  ///< index among the shows of the same time (0 = the step that reached it)
    PlayMode mode = PlayMode::Unknown;
    int score_l = 0;
    int score_r = 0;
    BallFrame ball;
    std::vector<PlayerFrame> players;  ///< in log order (l1..l11, r1..r11)
    std::size_t line = 0;              ///< line number in the log, for messages

    /// The player (side, unum), or nullptr if it is not in this frame.
    const PlayerFrame* find(physics::Side side, int unum) const;
};

/// A (msg T board "text") line.
struct LogMessage {
    int time = 0;
    int board = 0;
    std::string text;
};

/// A whole game log: the header lines and every frame.
struct GameLog {
    int version = 0;  ///< 4, 5 or 6 (from ULGn)
    params::ServerParams server = params::ServerParams::v19Defaults();
    params::PlayerParams player_params;
    std::vector<params::PlayerType> types;  ///< index = id (the 18 player_type lines)
    bool has_server_param = false;
    std::string team_l;
    std::string team_r;
    std::vector<Frame> frames;
    std::vector<LogMessage> messages;
};

/// Reads a game log (ULG4, ULG5 or ULG6; gzip or plain) from path. On a malformed or truncated
/// line it stops there and returns the frames before it plus an error naming the line.
/// `out` holds everything read up to the first problem; the Status names the file and line.
Status readGameLog(const std::string& path, GameLog& out);

/// Parses one (show ...) line of a game log of the given version into frame (time, ball,
/// players; mode/score/stoppage are left to the caller). Returns an error message with the
/// column on failure.
Status parseShowLine(std::string_view line, int version, Frame& frame);

}  // namespace rc2d::replay
