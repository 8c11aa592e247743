// SPDX-License-Identifier: MIT
#pragma once

// Plain value structs of the messages an offline coach (trainer) receives from rcssserver 19
// (serializercoachstdv1/v7.cpp, coach.cpp). Parsing lives in trainer_parser.h. Coordinates are
// global, in the server's frame, whatever the side of a team; angles in degrees.

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "net/protocol/messages.h"

namespace rc2d::net {

/// One player of a see_global: ((p "TEAM" UNUM [goalie]) X Y VX VY BODY NECK [POINT] [flags]).
struct GlobalPlayer {
    std::string team;  ///< without quotes
    int unum = 0;
    bool goalie = false;
    double x = 0, y = 0;    ///< m
    double vx = 0, vy = 0;  ///< m/cycle
    double body_deg = 0;    ///< absolute, whole degrees as printed
    double neck_deg = 0;    ///< relative to the body, whole degrees
    std::optional<double> pointing_deg;
    bool tackling = false;  ///< 't'
    bool kicking = false;   ///< 'k'
    bool fouled = false;    ///< 'f' (foul charged: frozen)
    Card card = Card::None;
};

/// (see_global T ...) with the trainer's eye on, or the body of (ok look T ...).
struct SeeGlobal {
    int time = 0;
    bool has_ball = false;
    double ball_x = 0, ball_y = 0, ball_vx = 0, ball_vy = 0;  ///< m, m/cycle
    std::vector<GlobalPlayer> players;
    /// The player of `team` with uniform number `unum`, or nullptr.
    const GlobalPlayer* find(std::string_view team, int unum) const;
};

/// (hear referee T MSG) (v1 format, also in v19), or (hear T SENDER "MSG") of a player or coach
/// (v7+; sender kept verbatim, e.g. (p "TEAM" 2) or online_coach_left).
struct TrainerHear {
    int time = 0;
    bool referee = false;
    std::string sender;   ///< "referee" or the raw sender text
    std::string message;  ///< without quotes
    std::optional<RefereeMessage> referee_message;  ///< for referee == true
};

/// Any message an offline coach receives. (ok look T ...) stays an Ok (args raw); use
/// parseSeeGlobalObjects on it if needed.
using TrainerMessage = std::variant<InitReply, ServerParamMsg, PlayerParamMsg, PlayerTypeMsg,
                                    SeeGlobal, TrainerHear, Think, Ok, Error, Warning>;

}  // namespace rc2d::net
