// SPDX-License-Identifier: MIT
#pragma once

// Plain value structs of every message an rcssserver 19 player or goalie receives
// (docs: rcssserver-model.md sections 9-10). Parsing lives in parser.h; nothing here allocates
// beyond std::string/std::vector members. Angles are in degrees exactly as the server printed
// them (relative directions, not converted), distances in metres.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "sim/params/player_params.h"
#include "sim/params/player_type.h"
#include "sim/params/server_params.h"
#include "sim/physics/play_mode.h"
#include "sim/physics/state.h"
#include "sim/result/result.h"

namespace rc2d::net {

// ---------------------------------------------------------------------------------------------
// Results (no exceptions in the cycle loop): parsers return the project's Result (sim/result),
// whose rc2d::Error names the byte offset into the message text (0-based) and what was
// expected there. (net::Error is the server's (error ...) message.)

using rc2d::Result;
using rc2d::Status;

// ---------------------------------------------------------------------------------------------
// Common enums

/// The simulator's Side and PlayMode (sim/physics): one enum each for every layer.
using physics::Side;
using physics::PlayMode;
using physics::playModeFromString;
using physics::playModeName;

enum class ViewWidth : std::uint8_t { Narrow, Normal, Wide };
enum class ViewQuality : std::uint8_t { High, Low };
enum class Card : std::uint8_t { None, Yellow, Red };

// ---------------------------------------------------------------------------------------------
// Connection

/// (init l|r UNUM PLAYMODE), (reconnect l|r PLAYMODE); also the coach forms (init l ok) and
/// (init ok), which set `ok_form` and leave unum 0.
struct InitReply {
    std::optional<Side> side;  ///< absent only for the trainer's (init ok)
    int unum = 0;              ///< 0 for reconnect and the coach forms
    PlayMode play_mode = PlayMode::Unknown;
    std::string play_mode_name;  ///< verbatim
    bool reconnect = false;
    bool ok_form = false;
};

/// (server_param ...): every known key stored in `params`; keys not in the name table are
/// listed (not fatal) with their raw value text.
struct ServerParamMsg {
    params::ServerParams params;
    std::vector<std::pair<std::string, std::string>> unknown;
    std::size_t key_count = 0;  ///< number of (key value) groups seen
};
struct PlayerParamMsg {
    params::PlayerParams params;
    std::vector<std::pair<std::string, std::string>> unknown;
    std::size_t key_count = 0;
};
/// (player_type ...): keys absent from the message keep their PlayerType defaults.
struct PlayerTypeMsg {
    params::PlayerType type;
    std::vector<std::pair<std::string, std::string>> unknown;
    std::size_t key_count = 0;
};

// ---------------------------------------------------------------------------------------------
// sense_body (bodysender.cpp; every field of v19, older versions leave later groups absent)

/// sense_body (arm ...): the pointing arm.
struct SenseArm {
    int movable = 0;  ///< cycles until pointto is accepted again
    int expires = 0;  ///< cycles of pointing left
    double target_dist = 0.0;
    double target_dir_deg = 0.0;
    int count = 0;
};
/// sense_body (focus ...): the attentionto target.
struct SenseFocus {
    std::optional<Side> side;  ///< absent = (target none)
    int unum = 0;
    int count = 0;
};
struct SenseTackle {
    int expires = 0;
    int count = 0;
};
struct SenseCollision {
    bool ball = false, player = false, post = false;
};
struct SenseFoul {
    int charged = 0;
    Card card = Card::None;
};
struct SenseFocusPoint {
    double dist = 0.0;
    double dir_deg = 0.0;
};

struct SenseBody {
    // Nested names kept for readability (SenseBody::Arm); the types live at namespace scope
    // because clang cannot default-construct nested structs of an incomplete class.
    using Arm = SenseArm;
    using Focus = SenseFocus;
    using Tackle = SenseTackle;
    using Collision = SenseCollision;
    using Foul = SenseFoul;
    using FocusPoint = SenseFocusPoint;

    int time = 0;
    ViewQuality view_quality = ViewQuality::High;
    ViewWidth view_width = ViewWidth::Normal;
    double stamina = 0.0;
    double effort = 0.0;
    std::optional<double> capacity;  ///< v13+
    double speed = 0.0;              ///< Q(|v|, 0.01) m/cycle
    double speed_dir_deg = 0.0;      ///< truncated, relative to the head
    double head_angle_deg = 0.0;     ///< truncated neck angle relative to the body
    int kick_count = 0, dash_count = 0, turn_count = 0, say_count = 0, turn_neck_count = 0;
    int catch_count = 0, move_count = 0, change_view_count = 0;
    std::optional<int> change_focus_count;  ///< v18+
    Arm arm;
    Focus focus;
    Tackle tackle;
    std::optional<Collision> collision;  ///< v15+ (present with all false for "none")
    std::optional<Foul> foul;            ///< v16+
    std::optional<FocusPoint> focus_point;  ///< v18+
};

// ---------------------------------------------------------------------------------------------
// see (visualsenderplayer.cpp, serializerplayerstd*.cpp)

/// Numbers shared by every seen object. `dist` is absent in low quality (direction only).
struct SeenCommon {
    std::optional<double> dist;
    double dir_deg = 0.0;
    std::optional<double> dist_change;  ///< m/cycle (DCHG)
    std::optional<double> dir_change;   ///< deg/cycle (DIRCHG)
};

/// A flag or goal. `name` is the short form with single spaces ("f c t", "g r", "f p l b");
/// long names ((flag c t), (goal r)) are normalised to it. Close forms (F)/(G) have `close`
/// set and name "F"/"G" (identity unknown).
struct SeenLandmark {
    std::string name;
    bool is_goal = false;
    bool close = false;
    SeenCommon obs;
};

struct SeenBall {
    bool close = false;  ///< ((B) D DIR): within visible_distance outside the cone
    SeenCommon obs;
};

struct SeenPlayer {
    std::optional<std::string> team;  ///< without quotes; absent for (p) and (P)
    std::optional<int> unum;
    bool goalie = false;
    bool close = false;  ///< (P)
    SeenCommon obs;
    std::optional<double> body_deg;      ///< relative to the observer's head
    std::optional<double> head_deg;      ///< relative to the observer's head
    std::optional<double> pointing_deg;  ///< relative to the observer's head
    bool tackling = false;               ///< 't'
    bool kicking = false;                ///< 'k'
    bool fouled = false;                 ///< 'f' (fullstate-like marker, accepted if present)
    Card card = Card::None;              ///< 'y'/'r' markers, if a server sends them
};

struct SeenLine {
    char which = 'l';  ///< 'l', 'r', 't', 'b'
    SeenCommon obs;
};

struct See {
    int time = 0;
    std::vector<SeenLandmark> landmarks;  ///< flags and goals in message order
    std::optional<SeenBall> ball;
    std::vector<SeenPlayer> players;
    std::vector<SeenLine> lines;
};

// ---------------------------------------------------------------------------------------------
// hear (audio.cpp)

enum class HearSender : std::uint8_t {
    Referee, Self, Teammate, Opponent, OnlineCoachLeft, OnlineCoachRight, Coach,
    Player,  ///< pre-v8 (hear T DIR "MSG"): a player of either team
};

/// A referee message split into its parts (referee.cpp / stadium.cpp names).
struct RefereeMessage {
    enum class Kind : std::uint8_t {
        PlayMode,      ///< a play-mode change; play_mode is set
        Goal,          ///< goal_l_N / goal_r_N: side and score
        Card,          ///< yellow_card_l_5 / red_card_r_3: side, unum, card
        Foul,          ///< foul_l / foul_r
        GoalieCatch,   ///< goalie_catch_ball_l|r
        HalfTime, TimeUp, TimeUpWithoutATeam, TimeExtended,
        PenaltyWinner, PenaltyDraw,
        Other,         ///< anything else, kept verbatim in text
    };
    Kind kind = Kind::Other;
    std::string text;  ///< verbatim
    PlayMode play_mode = PlayMode::Unknown;
    std::optional<Side> side;
    int unum = 0;
    int score = 0;
    Card card = Card::None;
};

struct Hear {
    int time = 0;
    HearSender sender = HearSender::Referee;
    std::optional<double> dir_deg;  ///< for teammates/opponents: truncated, relative to the body
    std::optional<int> unum;        ///< teammate's unum
    std::string message;            ///< without the quotes; raw text for referee and clang
    bool partial = false;           ///< (hear T our UNUM) / (hear T opp): capacity exhausted
    std::optional<RefereeMessage> referee;
};

// ---------------------------------------------------------------------------------------------
// Other replies

struct Think {};
/// (ok WHAT ARGS...): `what` is the first word, `args` the raw rest (trimmed).
struct Ok {
    std::string what;
    std::string args;
};
struct Error {
    std::string what;  ///< e.g. "illegal_command_form", "no_more_team"
};
struct Warning {
    std::string what;  ///< e.g. "message_not_null_terminated"
};
/// (change_player_type UNUM TYPE) teammate, (change_player_type UNUM) opponent,
/// (change_player_type l|r UNUM goalie) new goalie (v16+).
struct ChangePlayerType {
    int unum = 0;
    std::optional<int> type;
    std::optional<Side> side;
    bool goalie = false;
};
struct Score {
    int time = 0;
    int our = 0;
    int opp = 0;
};

// ---------------------------------------------------------------------------------------------
// fullstate (fullstatesender.cpp, v18+ player form; for ground-truth recordings)

struct FullstatePlayer {
    Side side = Side::Left;
    int unum = 0;
    bool goalie = false;
    int type = 0;
    double x = 0, y = 0, vx = 0, vy = 0;
    double body_deg = 0, neck_deg = 0;  ///< absolute body; neck relative to the body
    std::optional<double> point_dist, point_dir_deg;
    double focus_dist = 0, focus_dir_deg = 0;
    double stamina = 0, effort = 0, recovery = 0;
    std::optional<double> capacity;
    bool tackling = false, kicking = false, fouled = false;
    Card card = Card::None;
};

struct Fullstate {
    int time = 0;
    PlayMode play_mode = PlayMode::Unknown;
    std::string play_mode_name;
    ViewQuality view_quality = ViewQuality::High;
    ViewWidth view_width = ViewWidth::Normal;
    /// kick dash turn catch move turn_neck change_view say [change_focus]
    std::vector<int> counts;
    SenseBody::Arm arm;
    int score_left = 0, score_right = 0;
    double ball_x = 0, ball_y = 0, ball_vx = 0, ball_vy = 0;
    std::vector<FullstatePlayer> players;
};

/// Any message a player or goalie can receive.
using ServerMessage = std::variant<InitReply, ServerParamMsg, PlayerParamMsg, PlayerTypeMsg,
                                   SenseBody, See, Hear, Think, Ok, Error, Warning,
                                   ChangePlayerType, Score, Fullstate>;

}  // namespace rc2d::net
