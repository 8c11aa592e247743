// SPDX-License-Identifier: MIT
#include "replay/skill_replay.h"

#include <algorithm>
#include <atomic>
#include <memory>
#include <thread>

#include "learning/episode_runner.h"
#include "skills/intercept/intercept_factory.h"

namespace rc2d::replay {

namespace {

learn::Situation toLearnSituation(const LooseBallSituation& s, const PlayerFrame& p, int id) {
    learn::Situation out;
    out.id = id;
    out.ball_x = s.start.ball.pos.x;
    out.ball_y = s.start.ball.pos.y;
    out.ball_vx = s.start.ball.vel.x;
    out.ball_vy = s.start.ball.vel.y;
    out.player_x = p.pos.x;
    out.player_y = p.pos.y;
    out.player_vx = p.vel.x;
    out.player_vy = p.vel.y;
    out.player_body_dir = p.body_deg;
    out.player_type = p.type;
    out.stamina = p.stamina;
    out.effort = p.effort;
    out.recovery = p.recovery;
    return out;
}

// A lower bound on the cycles any policy needs: the first k at which the ball (noise-free
// path, widened by the worst-case accumulated ball noise) is within the player's kickable area
// plus the farthest the player can run in k cycles (speed_max, plus the movement noise, which
// MPObject::_inc adds after the speed clamp).
int reachLowerBound(const LooseBallSituation& s, const PlayerFrame& p, const physics::Model& env,
                    int max_cycles) {
    const auto& sp = env.server;
    const auto& t = env.types[static_cast<std::size_t>(p.type)];
    const double kickable = t.player_size + t.kickable_margin + sp.ball_size;
    const double run = t.player_speed_max * (1.0 + sp.player_rand);
    Vec2 bp = s.start.ball.pos;
    Vec2 bv = s.start.ball.vel;
    double slack_pos = 0.0, slack_vel = 0.0;
    for (int k = 0; k < max_cycles; ++k) {
        if ((bp - p.pos).norm() <= kickable + run * k + slack_pos) return k;
        const double noise = sp.ball_rand * (bv.norm() + slack_vel);
        slack_pos += slack_vel + noise;
        slack_vel = sp.ball_decay * (slack_vel + noise);
        bp += bv;
        bv *= sp.ball_decay;
    }
    return max_cycles;
}

SituationResult replayOne(const LooseBallSituation& s, skills::InterceptPolicy& policy,
                          const physics::Model& env, const physics::Model& plan,
                          const SkillReplayOptions& opts) {
    SituationResult r;
    r.situation = s.id;
    learn::EpisodeOptions eo;
    eo.action_set = opts.action_set;
    eo.max_cycles = opts.max_cycles;
    auto run = [&](std::size_t index, int limit) {
        const PlayerFrame& p = s.start.players[index];
        eo.max_cycles = limit;
        if (opts.prune && reachLowerBound(s, p, env, opts.max_cycles) >= opts.max_cycles) {
            // Provably out of reach within the limit: a failure without simulating it.
            PlayerAttempt a{{p.side, p.unum}, p.type, opts.max_cycles, false, false};
            r.attempts.push_back(a);
            auto& best = r.best[p.side == physics::Side::Left ? 0 : 1];
            if (!best) best = a;
            return a;
        }
        physics::Rng rng(physics::Rng::seedFor(
            opts.seed, 32u * static_cast<std::uint64_t>(s.id) + static_cast<std::uint64_t>(index)));
        const auto trace =
            learn::runEpisode(policy, toLearnSituation(s, p, s.id), env, plan, rng, eo);
        PlayerAttempt a{{p.side, p.unum}, p.type, trace.result.cycles, trace.result.success,
                        !trace.result.success && limit < opts.max_cycles};
        r.attempts.push_back(a);
        auto& best = r.best[p.side == physics::Side::Left ? 0 : 1];
        if (!best || a.cycles < best->cycles) best = a;
        return a;
    };
    // Per team, players in order of their lower bound; once the bound reaches the team's best
    // so far, nobody left can beat it (branch and bound: the best stays exact).
    for (const physics::Side side : {physics::Side::Left, physics::Side::Right}) {
        if (opts.team && side != *opts.team) continue;
        std::vector<std::pair<int, std::size_t>> order;
        for (std::size_t i = 0; i < s.start.players.size(); ++i) {
            const PlayerFrame& p = s.start.players[i];
            if (!p.enabled() || p.side != side) continue;
            if (s.first && *s.first == PlayerId{p.side, p.unum}) {
                // Always, to the full limit: the comparison with the match needs it.
                r.reacher = run(i, opts.max_cycles);
                continue;
            }
            order.push_back({reachLowerBound(s, p, env, opts.max_cycles), i});
        }
        std::sort(order.begin(), order.end());
        const auto& best = r.best[side == physics::Side::Left ? 0 : 1];
        for (const auto& [bound, index] : order) {
            if (!opts.prune) {
                run(index, opts.max_cycles);
                continue;
            }
            if (best && bound >= best->cycles) {
                r.skipped += 1;
                continue;
            }
            // Only a reach before the team's best matters, so the episode may stop there.
            run(index, best ? best->cycles : opts.max_cycles);
        }
    }
    return r;
}

}  // namespace

std::vector<SituationResult> replaySkill(const GameLog& log,
                                         const std::vector<LooseBallSituation>& situations,
                                         const physics::Model& match_model,
                                         const SkillReplayOptions& opts) {
    (void)log;
    const physics::Model env = opts.noise_free ? match_model.noiseFree() : match_model;
    const physics::Model plan = match_model.noiseFree();
    const auto spec = skills::parsePolicySpec(opts.policy);
    std::vector<SituationResult> results(situations.size());
    const int threads = std::max(1, opts.threads);
    // One policy instance per worker: policies may keep per-episode state.
    std::vector<std::unique_ptr<skills::InterceptPolicy>> policies;
    for (int t = 0; t < threads; ++t) policies.push_back(skills::makeInterceptPolicy(spec));
    std::atomic<std::size_t> next{0};
    auto work = [&](int t) {
        for (std::size_t i = next++; i < situations.size(); i = next++) {
            results[i] = replayOne(situations[i], *policies[static_cast<std::size_t>(t)], env,
                                   plan, opts);
        }
    };
    if (threads == 1) {
        work(0);
    } else {
        std::vector<std::thread> pool;
        for (int t = 0; t < threads; ++t) pool.emplace_back(work, t);
        for (auto& th : pool) th.join();
    }
    return results;
}

}  // namespace rc2d::replay
