// SPDX-License-Identifier: MIT
// Referee message splitting (referee.cpp / stadium.cpp sendRefereeAudio names); the play-mode
// names themselves are sim/physics/play_mode.cpp's.
#include <charconv>
#include <string>

#include "net/protocol/messages.h"
#include "net/protocol/parser.h"

namespace rc2d::net {
namespace {

std::optional<Side> sideChar(char c) {
    if (c == 'l') return Side::Left;
    if (c == 'r') return Side::Right;
    return std::nullopt;
}

bool allDigits(std::string_view s) {
    if (s.empty()) return false;
    for (char c : s)
        if (c < '0' || c > '9') return false;
    return true;
}

int toInt(std::string_view s) {
    int v = 0;
    std::from_chars(s.data(), s.data() + s.size(), v);
    return v;
}

}  // namespace

RefereeMessage parseRefereeMessage(std::string_view text) {
    using Kind = RefereeMessage::Kind;
    RefereeMessage r;
    r.text = std::string(text);
    auto withSide = [&](std::string_view prefix) -> bool {
        // "<prefix>l" or "<prefix>r" exactly.
        if (text.size() == prefix.size() + 1 && text.substr(0, prefix.size()) == prefix) {
            r.side = sideChar(text.back());
            return r.side.has_value();
        }
        return false;
    };
    if (text == "half_time") { r.kind = Kind::HalfTime; return r; }
    if (text == "time_up") { r.kind = Kind::TimeUp; return r; }
    if (text == "time_up_without_a_team") { r.kind = Kind::TimeUpWithoutATeam; return r; }
    if (text == "time_extended") { r.kind = Kind::TimeExtended; return r; }
    if (text == "penalty_draw") { r.kind = Kind::PenaltyDraw; return r; }
    if (withSide("penalty_winner_")) { r.kind = Kind::PenaltyWinner; return r; }
    if (withSide("foul_")) { r.kind = Kind::Foul; return r; }
    if (withSide("goalie_catch_ball_")) {
        // Announced when the goalie catches; the mode itself becomes free_kick_l/r.
        r.kind = Kind::GoalieCatch;
        r.play_mode =
            r.side == Side::Left ? PlayMode::GoalieCatchBallL : PlayMode::GoalieCatchBallR;
        return r;
    }
    // goal_l_N / goal_r_N: the after-goal mode, announced with the scorer's new score.
    if (text.size() > 7 && text.substr(0, 5) == "goal_" && text[6] == '_' &&
        sideChar(text[5]) && allDigits(text.substr(7))) {
        r.kind = Kind::Goal;
        r.side = sideChar(text[5]);
        r.score = toInt(text.substr(7));
        r.play_mode = r.side == Side::Left ? PlayMode::AfterGoalL : PlayMode::AfterGoalR;
        return r;
    }
    for (const auto& [prefix, card] : {std::pair{std::string_view("yellow_card_"), Card::Yellow},
                                       std::pair{std::string_view("red_card_"), Card::Red}}) {
        if (text.size() > prefix.size() + 2 && text.substr(0, prefix.size()) == prefix &&
            sideChar(text[prefix.size()]) && text[prefix.size() + 1] == '_' &&
            allDigits(text.substr(prefix.size() + 2))) {
            r.kind = Kind::Card;
            r.card = card;
            r.side = sideChar(text[prefix.size()]);
            r.unum = toInt(text.substr(prefix.size() + 2));
            return r;
        }
    }
    const PlayMode pm = playModeFromString(text);
    if (pm != PlayMode::Unknown) {
        r.kind = Kind::PlayMode;
        r.play_mode = pm;
        const char last = text.back();
        if (text.size() > 2 && text[text.size() - 2] == '_') r.side = sideChar(last);
        return r;
    }
    r.kind = Kind::Other;
    return r;
}

}  // namespace rc2d::net
