// SPDX-License-Identifier: MIT
#include "worldmodel/accuracy_replay.h"

#include <cmath>
#include <optional>

#include "net/protocol/commands.h"
#include "net/protocol/parser.h"
#include "worldmodel/world_model.h"

namespace rc2d::wm {

std::vector<std::string> splitCommands(std::string_view s) {
    std::vector<std::string> out;
    int depth = 0;
    bool quoted = false;
    std::size_t start = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        const char c = s[i];
        if (c == '"') quoted = !quoted;
        if (quoted) continue;
        if (c == '(') {
            if (depth == 0) start = i;
            ++depth;
        } else if (c == ')' && depth > 0) {
            --depth;
            if (depth == 0) out.emplace_back(s.substr(start, i - start + 1));
        }
    }
    return out;
}

namespace {

bool skippedMode(net::PlayMode m) {
    return m == net::PlayMode::BeforeKickOff || m == net::PlayMode::AfterGoalL ||
           m == net::PlayMode::AfterGoalR || m == net::PlayMode::TimeOver ||
           m == net::PlayMode::Unknown;
}

}  // namespace

AccuracyReplay replayAccuracy(std::istream& in) {
    AccuracyReplay result;
    WorldModel wm;
    std::string team;
    bool goalie = false;
    std::optional<net::Fullstate> truth;
    bool pending_sample = false;
    physics::PlayerCommands cycle_cmds;
    // Trainer episodes: a before_kick_off (placement) followed by play_on.
    bool saw_placement = false;
    bool in_episode = false;
    bool need_start_truth = false;
    int ball_sees = 0;
    bool ball_seen_this_cycle = false;
    EpisodeLook ep;
    auto endEpisode = [&] {
        if (in_episode) result.episodes.push_back(ep);
        in_episode = false;
    };

    auto takeSample = [&] {
        pending_sample = false;
        if (!truth || truth->time != wm.time() || wm.time() == 0) return;
        if (skippedMode(truth->play_mode) || skippedMode(wm.playMode())) return;
        const net::FullstatePlayer* me = nullptr;
        for (const auto& p : truth->players)
            if (p.side == wm.side() && p.unum == wm.unum()) me = &p;
        if (!me || !wm.self().localized) return;
        // fullstate is in the world frame: turn it into the own frame.
        const Vec2 tpos = wm.toWorld({me->x, me->y});
        const Vec2 tvel = wm.toWorld({me->vx, me->vy});
        const double tbody = wm.toWorldRad(geom::degToRad(me->body_deg));
        const Vec2 bpos = wm.toWorld({truth->ball_x, truth->ball_y});
        const Vec2 bvel = wm.toWorld({truth->ball_vx, truth->ball_vy});
        AccuracySample s;
        s.time = wm.time();
        s.view = wm.self().view_width;
        s.saw_this_cycle = wm.seeThisCycle();
        s.self_pos_err = (wm.self().pos - tpos).norm();
        s.self_vel_err = (wm.self().vel - tvel).norm();
        s.body_err_deg =
            std::abs(geom::radToDeg(geom::normalizeRad(wm.self().body_rad - tbody)));
        s.ball_known = wm.ball().known;
        s.ball_dist = (bpos - tpos).norm();
        s.ball_seen_ago = wm.ball().cycles_since_seen;
        if (s.ball_known) {
            s.ball_pos_err = (wm.ball().pos - bpos).norm();
            s.ball_vel_err = (wm.ball().vel - bvel).norm();
        }
        result.samples.push_back(s);
        if (in_episode && truth->time >= ep.start_time) {
            if (need_start_truth) {
                need_start_truth = false;
                const Vec2 rel = bpos - tpos;
                ep.ball_dist = rel.norm();
                ep.ball_dir_deg = geom::radToDeg(geom::normalizeRad(rel.angleRad() - tbody));
            }
            ++ep.cycles;
            if (ball_seen_this_cycle && ball_sees >= 1 && ball_sees <= 5)
                ep.vel_err_after_sees[static_cast<std::size_t>(ball_sees - 1)] = s.ball_vel_err;
        }
    };

    std::string line;
    while (std::getline(in, line)) {
        ++result.lines;
        if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
        if (line.size() < 2 || (line[0] != 'R' && line[0] != 'S') || line[1] != ' ') {
            if (result.bad_lines++ == 0) result.first_bad = line + ": expected 'R DATAGRAM' or 'S DATAGRAM'";
            continue;
        }
        const std::string_view text = std::string_view(line).substr(2);
        if (line[0] == 'S') {
            if (pending_sample) takeSample();
            bool acted = false;
            if (text.rfind("(init ", 0) == 0) {
                // (init TEAM (version V) [(goalie)]): not in the player command grammar.
                const auto end = text.find_first_of(" ()", 6);
                team = std::string(text.substr(6, end == std::string_view::npos ? end : end - 6));
                goalie = text.find("(goalie)") != std::string_view::npos;
                continue;
            }
            for (const auto& c : splitCommands(text)) {
                auto cmd = net::parseCommand(c);
                if (!cmd) {
                    if (result.bad_lines++ == 0) result.first_bad = c + ": " + cmd.error().describe();
                    continue;
                }
                std::visit(
                    [&](const auto& v) {
                        using T = std::decay_t<decltype(v)>;
                        if constexpr (std::is_same_v<T, net::Init>) {
                            team = v.team;
                            goalie = v.goalie;
                        } else if constexpr (std::is_same_v<T, net::ChangeView>) {
                            acted = true;
                        } else if constexpr (std::is_same_v<T, net::TurnNeck>) {
                            acted = true;
                            cycle_cmds.turn_neck_deg = v.moment_deg;
                        } else if constexpr (std::is_same_v<T, physics::Dash> ||
                                             std::is_same_v<T, physics::BipedalDash> ||
                                             std::is_same_v<T, physics::Turn> ||
                                             std::is_same_v<T, physics::Kick> ||
                                             std::is_same_v<T, physics::Tackle> ||
                                             std::is_same_v<T, physics::Catch> ||
                                             std::is_same_v<T, physics::Move>) {
                            acted = true;
                            cycle_cmds.body = v;
                        }
                    },
                    *cmd);
            }
            // The player sends one datagram per decision, so each S line with commands is one
            // cycle's set; (done), (bye) and (init) lines are not decisions.
            if (acted) wm.onCommandsSent(cycle_cmds);
            cycle_cmds = {};
            continue;
        }
        auto msg = net::parseServerMessage(text);
        if (!msg) {
            if (result.bad_lines++ == 0) result.first_bad = line + ": " + msg.error().describe();
            continue;
        }
        std::visit(
            [&](auto& m) {
                using T = std::decay_t<decltype(m)>;
                if constexpr (std::is_same_v<T, net::InitReply>) {
                    wm.onInit(m, team, goalie);
                } else if constexpr (std::is_same_v<T, net::ServerParamMsg>) {
                    wm.onServerParam(m.params);
                } else if constexpr (std::is_same_v<T, net::PlayerTypeMsg>) {
                    wm.onPlayerType(m.type);
                } else if constexpr (std::is_same_v<T, net::ChangePlayerType>) {
                    wm.onChangePlayerType(m);
                } else if constexpr (std::is_same_v<T, net::SenseBody>) {
                    if (pending_sample) takeSample();
                    wm.onSenseBody(m);
                    pending_sample = true;
                    ball_seen_this_cycle = false;
                    const net::PlayMode pm = wm.playMode();
                    if (pm == net::PlayMode::BeforeKickOff) {
                        endEpisode();
                        saw_placement = true;
                    } else if (pm == net::PlayMode::PlayOn && saw_placement) {
                        saw_placement = false;
                        in_episode = true;
                        need_start_truth = true;
                        ball_sees = 0;
                        ep = EpisodeLook{};
                        ep.start_time = m.time;
                    } else if (pm != net::PlayMode::PlayOn) {
                        endEpisode();
                    }
                } else if constexpr (std::is_same_v<T, net::See>) {
                    wm.onSee(m);
                    if (in_episode && m.ball && m.time >= ep.start_time) {
                        ++ball_sees;
                        ball_seen_this_cycle = true;
                        if (!ep.first_seen) ep.first_seen = m.time - ep.start_time;
                    }
                } else if constexpr (std::is_same_v<T, net::Hear>) {
                    wm.onHear(m);
                } else if constexpr (std::is_same_v<T, net::Fullstate>) {
                    ++result.fullstates;
                    truth = m;
                }
            },
            *msg);
    }
    if (pending_sample) takeSample();
    endEpisode();
    return result;
}

}  // namespace rc2d::wm
