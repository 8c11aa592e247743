// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <istream>
#include <optional>
#include <string>
#include <vector>

#include "net/protocol/messages.h"

namespace rc2d::wm {

/// The belief's error against the server's fullstate in one cycle (own frame).
struct AccuracySample {
    int time = 0;
    net::ViewWidth view = net::ViewWidth::Normal;
    bool saw_this_cycle = false;    ///< a see arrived in this cycle
    double self_pos_err = 0.0;      ///< m
    double self_vel_err = 0.0;      ///< m/cycle
    double body_err_deg = 0.0;      ///< |belief - truth|, degrees
    bool ball_known = false;
    double ball_dist = 0.0;         ///< true distance self-ball (m)
    int ball_seen_ago = 0;          ///< cycles since the ball was seen
    double ball_pos_err = 0.0;      ///< m
    double ball_vel_err = 0.0;      ///< m/cycle
};

/// One intercept episode of a trainer session (the shared intercept_bench rig or
/// `rc2d server-bench`): it starts at the first play_on cycle after a before_kick_off (the
/// trainer placed ball and player) and ends when play_on ends or a new placement begins.
struct EpisodeLook {
    int start_time = 0;            ///< first play_on cycle (the player's first decision)
    double ball_dir_deg = 0.0;     ///< true ball direction relative to the body at the start
    double ball_dist = 0.0;        ///< true distance at the start (m)
    /// Cycles from the start to the first see showing the ball; none if no see showed it.
    std::optional<int> first_seen;
    /// Ball velocity error (m/cycle) at the decision after the k-th see showing the ball
    /// (index k-1, k = 1..5); none where the episode ended before.
    std::array<std::optional<double>, 5> vel_err_after_sees{};
    int cycles = 0;                ///< decisions in the episode
};

/// Replays a recording written by `rc2d play --record` (lines "R <datagram>" received and
/// "S <datagram>" sent) through a WorldModel exactly as the player fed it, and compares the
/// belief at each decision point with the (fullstate ...) of the same cycle. Cycles before
/// kick-off and after a goal (when a move has just been applied) are skipped. Lines that do
/// not parse (or are neither R nor S lines) are counted in `bad_lines`.
struct AccuracyReplay {
    std::vector<AccuracySample> samples;
    int lines = 0;  ///< lines read
    int bad_lines = 0;
    std::string first_bad;  ///< the first line that did not parse, with the parser's message
    int fullstates = 0;
    std::vector<EpisodeLook> episodes;  ///< trainer episodes (empty for a match recording)
};
AccuracyReplay replayAccuracy(std::istream& recording);

/// Splits a datagram of concatenated commands "(dash 50)(turn_neck 5)" into single commands
/// (top-level parentheses; quoted text may hold parentheses).
std::vector<std::string> splitCommands(std::string_view datagram);

}  // namespace rc2d::wm
