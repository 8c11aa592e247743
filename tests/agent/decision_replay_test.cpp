// SPDX-License-Identifier: MIT
// The same decision as the simulator (issue 11): real-server cycles of a lone `rc2d play`
// (unum 2, type 0, noise off, synch, server::fullstate_l) recorded with --record during an
// intercept-benchmark session (tests/data/agent/README.md) are replayed
//  1. through the player's own decision path (WorldModel fed every datagram as agent/player.cpp
//     feeds it, then TeamPlay::decide): its body command must be the one the player sent, and
//  2. through `rc2d eval`'s path: each play_on cycle's fullstate made into an episode state by
//     learn::playerStateOf/ballStateOf under the evaluation's noise-free model
//     (learn::environmentModel), asked through skills::decideIntercept like learn::runEpisode.
// Both must give the same command in every intercept cycle. Fullstate prints 6 significant
// digits, so numbers are compared to 1e-3 (degrees, power).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>
#include <variant>

#include "agent/team_play_adapter.h"
#include "learning/evaluation.h"
#include "learning/situations.h"
#include "net/protocol/commands.h"
#include "net/protocol/parser.h"
#include "skills/intercept/intercept_factory.h"
#include "worldmodel/accuracy_replay.h"

namespace {

namespace net = rc2d::net;
namespace physics = rc2d::physics;
namespace learn = rc2d::learn;
namespace skills = rc2d::skills;

/// "(dash 100)" -> Dash{100, 0}; nullopt for anything that is not a body command.
std::optional<physics::BodyCommand> bodyOf(const std::string& datagram) {
    for (const auto& c : rc2d::wm::splitCommands(datagram)) {
        auto cmd = net::parseCommand(c);
        if (!cmd) continue;
        std::optional<physics::BodyCommand> out;
        std::visit(
            [&](const auto& v) {
                using T = std::decay_t<decltype(v)>;
                if constexpr (std::is_same_v<T, physics::Dash> || std::is_same_v<T, physics::Turn> ||
                              std::is_same_v<T, physics::Kick> || std::is_same_v<T, physics::Move> ||
                              std::is_same_v<T, physics::BipedalDash> ||
                              std::is_same_v<T, physics::Tackle> || std::is_same_v<T, physics::Catch>)
                    out = v;
            },
            *cmd);
        if (out) return out;
    }
    return std::nullopt;
}

/// Turn 0 and no command are the same action (the player always sends one body command).
physics::BodyCommand canonical(const physics::BodyCommand& c) {
    if (const auto* t = std::get_if<physics::Turn>(&c); t && t->moment_deg == 0.0)
        return physics::NoCommand{};
    return c;
}

std::string show(const physics::BodyCommand& c);

bool same(const physics::BodyCommand& a0, const physics::BodyCommand& b0, double tol) {
    const auto a = canonical(a0), b = canonical(b0);
    if (a.index() != b.index()) return false;
    if (const auto* x = std::get_if<physics::Dash>(&a)) {
        const auto& y = std::get<physics::Dash>(b);
        return std::abs(x->power - y.power) <= tol && std::abs(x->dir_deg - y.dir_deg) <= tol;
    }
    if (const auto* x = std::get_if<physics::Turn>(&a))
        return std::abs(x->moment_deg - std::get<physics::Turn>(b).moment_deg) <= tol;
    return show(a) == show(b);  // kick, move, ...: the text the server gets
}

std::string show(const physics::BodyCommand& c) {
    physics::PlayerCommands pc;
    pc.body = canonical(c);
    const std::string s = net::serializeCommands(pc);
    return s.empty() ? "(none)" : s;
}

struct Totals {
    int decisions = 0;        ///< play_on decisions replayed
    int matched_sent = 0;     ///< replayed decision == the command in the recording
    int intercept_cycles = 0; ///< play_on cycles with the ball not kickable
    int equal_to_eval = 0;
    int episodes = 0;
};

Totals replay(const std::string& path, const std::string& policy_spec) {
    std::ifstream in(path);
    EXPECT_TRUE(in) << path;
    Totals t;
    rc2d::wm::WorldModel wm;
    rc2d::agent::TeamPlayConfig cfg;
    cfg.intercept = policy_spec;
    rc2d::agent::TeamPlay team(cfg);
    // The evaluation's side: the noise-free default model of rc2d eval and a fresh policy.
    const learn::EvalSettings settings;
    const physics::Model env = learn::environmentModel(settings);
    const physics::Model plan = env.noiseFree();
    auto policy = skills::makeInterceptPolicy(skills::parsePolicySpec(policy_spec));
    std::optional<net::Fullstate> truth;
    bool pending = false;  // a sense_body came and the player has not acted yet
    net::PlayMode last_mode = net::PlayMode::Unknown;
    std::string team_name = "RC2D";
    std::string line;
    while (std::getline(in, line)) {
        if (line.size() < 2 || line[1] != ' ') continue;
        const std::string text = line.substr(2);
        if (line[0] == 'S') {
            if (text.rfind("(init ", 0) == 0) {
                team_name = text.substr(6, text.find_first_of(" ()", 6) - 6);
                continue;
            }
            const auto sent = bodyOf(text);
            if (!pending || !sent) continue;
            pending = false;
            const auto d = team.decide(wm, 0);
            // Outside play_on (the trainer placing ball and player) the recording's positioning
            // moves came from the brain of its day, and the replay never sees the consequences
            // of its own commands: only play_on decisions are compared with what was sent.
            if (wm.playMode() == net::PlayMode::PlayOn) {
                ++t.decisions;
                EXPECT_TRUE(same(d.commands.body, *sent, 1e-9))
                    << "cycle " << wm.time() << " [" << d.intent << "]: replayed "
                    << show(d.commands.body) << ", sent " << show(*sent);
                if (same(d.commands.body, *sent, 1e-9)) ++t.matched_sent;
            }
            wm.onCommandsSent(d.commands);
            const bool episode_start = last_mode != net::PlayMode::PlayOn;
            last_mode = wm.playMode();
            if (!truth || truth->time != wm.time() || wm.playMode() != net::PlayMode::PlayOn)
                continue;
            const net::FullstatePlayer* me = nullptr;
            for (const auto& p : truth->players)
                if (p.side == wm.side() && p.unum == wm.unum()) me = &p;
            if (!me) continue;
            learn::Situation s;
            s.ball_x = truth->ball_x;
            s.ball_y = truth->ball_y;
            s.ball_vx = truth->ball_vx;
            s.ball_vy = truth->ball_vy;
            s.player_x = me->x;
            s.player_y = me->y;
            s.player_vx = me->vx;
            s.player_vy = me->vy;
            s.player_body_dir = me->body_deg;
            s.player_type = me->type;
            s.stamina = me->stamina;
            s.effort = me->effort;
            s.recovery = me->recovery;
            const auto self = learn::playerStateOf(s, env);
            const auto ball = learn::ballStateOf(s);
            if ((ball.pos - self.pos).norm() <= env.derived.at(0).kickable_area) continue;
            if (episode_start) {
                policy->reset();  // a new episode, as runEpisode does
                ++t.episodes;
            }
            ++t.intercept_cycles;
            const auto e = skills::decideIntercept(*policy, plan, self, ball, settings.action_set);
            const bool eq = same(d.commands.body, e.command, 1e-3);
            EXPECT_TRUE(eq) << "cycle " << wm.time() << ": player " << show(d.commands.body)
                            << ", eval " << show(e.command);
            t.equal_to_eval += eq ? 1 : 0;
            continue;
        }
        auto msg = net::parseServerMessage(text);
        if (!msg) continue;
        std::visit(
            [&](auto& m) {
                using T = std::decay_t<decltype(m)>;
                if constexpr (std::is_same_v<T, net::InitReply>) {
                    wm.onInit(m, team_name, false);
                } else if constexpr (std::is_same_v<T, net::ServerParamMsg>) {
                    wm.onServerParam(m.params);
                } else if constexpr (std::is_same_v<T, net::PlayerTypeMsg>) {
                    wm.onPlayerType(m.type);
                } else if constexpr (std::is_same_v<T, net::ChangePlayerType>) {
                    wm.onChangePlayerType(m);
                } else if constexpr (std::is_same_v<T, net::SenseBody>) {
                    wm.onSenseBody(m);
                    pending = true;
                } else if constexpr (std::is_same_v<T, net::See>) {
                    wm.onSee(m);
                } else if constexpr (std::is_same_v<T, net::Hear>) {
                    wm.onHear(m);
                } else if constexpr (std::is_same_v<T, net::Fullstate>) {
                    truth = m;
                    wm.onFullstate(m);
                }
            },
            *msg);
    }
    return t;
}

class DecisionReplay : public ::testing::TestWithParam<const char*> {};

TEST_P(DecisionReplay, PlayerSendsWhatEvalWouldFromTheSameState) {
    const Totals t = replay(std::string(RC2D_TEST_DATA_DIR) + "/agent/" + GetParam(), "auto");
    std::printf("%s: %d decisions (%d as sent), %d episodes, %d intercept cycles, %d equal to eval\n",
                GetParam(), t.decisions, t.matched_sent, t.episodes, t.intercept_cycles,
                t.equal_to_eval);
    EXPECT_GT(t.episodes, 3);
    EXPECT_GT(t.intercept_cycles, 50);
    EXPECT_EQ(t.matched_sent, t.decisions);
    EXPECT_EQ(t.equal_to_eval, t.intercept_cycles);
}

INSTANTIATE_TEST_SUITE_P(Recorded, DecisionReplay, ::testing::Values("fullstate_session.rec"));

}  // namespace
