// SPDX-License-Identifier: MIT
#include "skills/intercept/oracle_policy.h"

#include <algorithm>
#include <cmath>

#include "sim/physics/control.h"
#include "sim/physics/formulas.h"
#include "skills/intercept/intercept_env.h"

namespace rc2d::skills {

using geom::Vec2;
namespace ph = rc2d::physics;

namespace {

bool sameState(const SimState& a, const InterceptContext& ctx) {
    return a.ball.pos == ctx.ball.pos && a.ball.vel == ctx.ball.vel &&
           a.self.pos == ctx.self.pos && a.self.vel == ctx.self.vel &&
           a.self.body_rad == ctx.self.body_rad && a.self.stamina == ctx.self.stamina;
}

/// Earliest cycle >= k at which the ball could be kickable from state s reached at cycle k
/// (admissible: reachBound never underestimates the player's range). Returns horizon + 1 when
/// even the bound says never.
int lowerBound(const std::vector<Vec2>& traj, const std::vector<double>& reach, Vec2 pos,
               double r_kick, int k, int horizon) {
    for (int j = k; j <= horizon; ++j) {
        const double gap = (traj[static_cast<std::size_t>(j)] - pos).norm() - r_kick;
        if (gap <= reach[static_cast<std::size_t>(j - k)]) return j;
    }
    return horizon + 1;
}

}  // namespace

OraclePolicy::OraclePolicy(OracleGrid grid, std::vector<std::unique_ptr<InterceptPolicy>> seeds)
    : grid_(std::move(grid)), seeds_(std::move(seeds)) {}

OraclePolicy::~OraclePolicy() = default;

void OraclePolicy::reset() {
    have_plan_ = false;
    plan_ = {};
    next_ = 0;
    for (auto& s : seeds_) s->reset();
}

InterceptDecision OraclePolicy::decide(const InterceptContext& ctx) {
    const ph::Model& model = *ctx.model;
    if (simStateOf(ctx).kickable(model)) return {ph::NoCommand{}, 0};
    const bool plan_done = plan_.cycles >= 0 && next_ >= plan_.commands.size();
    if (!have_plan_ || plan_done || !sameState(expected_, ctx)) plan(ctx);
    ph::BodyCommand cmd;
    std::optional<int> predicted;
    if (plan_.cycles >= 0 && next_ < plan_.commands.size()) {
        cmd = plan_.commands[next_];
        predicted = plan_.cycles - static_cast<int>(next_);
        ++next_;
    } else {
        // No sequence in D reaches the ball within the horizon: run at its final position.
        // While the world follows this fallback there is nothing to re-plan (noise-free, the
        // search has shown that nothing in D reaches the ball within the horizon).
        predictBall(model, ctx.ball, kInterceptHorizon, traj_);
        cmd = turnOrDash(model, ctx.self, traj_.back(), TurnTolerance{});
    }
    ph::Rng rng(0);
    expected_ = simStateOf(ctx);
    expected_.advance(model, cmd, rng);
    return {cmd, predicted};
}

void OraclePolicy::plan(const InterceptContext& ctx) {
    Plan best;
    const ph::Model& model = *ctx.model;
    // If even the admissible bound says the ball is out of reach for the whole horizon, no
    // sequence can make it: skip both searches.
    predictBall(model, ctx.ball, kInterceptHorizon, traj_);
    reachBoundTable(model, ctx.self, kInterceptHorizon, reach_);
    if (lowerBound(traj_, reach_, ctx.self.pos, skills::kickableArea(model, ctx.self), 0,
                   kInterceptHorizon) <= kInterceptHorizon) {
        searchSeeds(ctx, best);
        searchFamily(ctx, best);
    }
    plan_ = std::move(best);
    next_ = 0;
    have_plan_ = true;
}

void OraclePolicy::searchSeeds(const InterceptContext& ctx, Plan& best) {
    const ph::Model& model = *ctx.model;
    ph::Rng rng(0);
    std::vector<ph::BodyCommand> seq;
    for (auto& seed : seeds_) {
        seed->reset();
        seq.clear();
        // Only strictly better arrivals are worth keeping: the episode ends one cycle before
        // the incumbent.
        InterceptEnv env(model, rng, best.cycles >= 0 ? best.cycles - 1 : kInterceptHorizon);
        env.reset(simStateOf(ctx));
        while (!env.done()) {
            const InterceptContext c{ctx.model, env.state().self, env.state().ball, ctx.action_set};
            seq.push_back(seed->decide(c).command);
            env.step(seq.back());
        }
        if (env.success()) {
            best.cycles = env.cycles();
            best.commands = seq;
        }
    }
}

namespace {

/// The greedy turn prefix towards body direction theta: k largest-possible turns ending
/// exactly on theta. False if theta needs more than k turns or fewer (the fewer-turn version
/// is enumerated with its own k).
bool turnPrefix(const ph::Model& model, SimState& s, double theta, int k,
                std::vector<ph::BodyCommand>& seq, ph::Rng& rng) {
    for (int i = 0; i < k; ++i) {
        if (std::abs(geom::normalizeRad(theta - s.self.body_rad)) < 1e-9) return false;
        seq.push_back(ph::Turn{ph::turnMomentDegFor(model, s.self, theta - s.self.body_rad)});
        s.advance(model, seq.back(), rng);
    }
    return std::abs(geom::normalizeRad(theta - s.self.body_rad)) <= 1e-9;
}

}  // namespace

void OraclePolicy::searchFamily(const InterceptContext& ctx, Plan& best) {
    const ph::Model& model = *ctx.model;
    const int horizon = kInterceptHorizon;
    const double r_kick = skills::kickableArea(model, ctx.self);
    const bool modern = ctx.action_set == ActionSet::Modern;
    const double p_decay =
        model.type(ctx.self.type_index).player_decay;
    ph::Rng rng(0);
    predictBall(model, ctx.ball, horizon, traj_);
    const SimState s0 = simStateOf(ctx);
    auto bestLimit = [&] { return best.cycles >= 0 ? best.cycles : horizon + 1; };
    std::vector<ph::BodyCommand> seq;

    // The dash phase from state d at cycle k: dashes from dashAt(state) until the ball is
    // kickable or the incumbent cannot be beaten; a full dash that just misses is also tried
    // with the weaker final powers. Records a strictly better arrival in best.
    auto dashPhase = [&](SimState d, int k, auto&& dashAt) {
        const std::size_t prefix_len = seq.size();
        for (int t = k; t + 1 < bestLimit(); ++t) {
            const ph::Dash full = dashAt(d);
            SimState next = d;
            next.advance(model, full, rng);
            if (next.kickable(model)) {
                seq.push_back(full);
                best.cycles = t + 1;
                best.commands = seq;
                break;
            }
            if ((next.ball.pos - next.self.pos).norm() <= r_kick + 1.1) {
                bool hit = false;
                for (double p : grid_.final_powers) {
                    SimState w = d;
                    const ph::Dash weak{p, full.dir_deg};
                    w.advance(model, weak, rng);
                    if (w.kickable(model)) {
                        seq.push_back(weak);
                        best.cycles = t + 1;
                        best.commands = seq;
                        hit = true;
                        break;
                    }
                }
                if (hit) break;
            }
            seq.push_back(full);
            d = next;
        }
        seq.resize(prefix_len);
    };
    const double power = model.server.max_dash_power;
    auto fixedDir = [&](double dir) { return [power, dir](const SimState&) { return ph::Dash{power, dir}; }; };
    auto aimAt = [&](Vec2 q) {
        return [power, q](const SimState& st) {
            const double rel = geom::normalizeRad((q - st.self.pos).angleRad() - st.self.body_rad);
            return ph::Dash{power, geom::radToDeg(rel)};
        };
    };

    // Turns change neither position nor velocity (Player::turn), so after k turn cycles the
    // player is where k idle cycles leave it: one bound per k.
    SimState idle = s0;
    for (int k = 0; k <= grid_.max_turn_cycles; ++k) {
        if (k > 0) {
            if (idle.kickable(model)) break;  // covered by the waiting prefix itself
            idle.advance(model, ph::NoCommand{}, rng);
        }
        if (k >= bestLimit()) break;
        if (idle.kickable(model)) {  // k idle cycles already make it kickable
            best.cycles = k;
            best.commands.assign(static_cast<std::size_t>(k), ph::NoCommand{});
            break;
        }
        reachBoundTable(model, idle.self, horizon, reach_);
        const int lb = lowerBound(traj_, reach_, idle.self.pos, r_kick, k, horizon);
        if (lb >= bestLimit()) continue;

        // Grid directions with grid dash directions.
        std::vector<double> thetas;
        std::vector<double> dirs;
        if (k == 0) {
            thetas.push_back(s0.self.body_rad);
            if (modern) {
                for (double d = -180.0; d < 180.0 - 1e-9; d += grid_.modern_k0_dir_step_deg)
                    dirs.push_back(d);
            } else {
                dirs.push_back(0.0);
            }
        } else {
            const double step = modern ? grid_.modern_theta_step_deg : grid_.theta_step_deg;
            for (double a = step; a <= 180.0 + 1e-9; a += step) {
                thetas.push_back(geom::normalizeRad(s0.self.body_rad + geom::degToRad(a)));
                if (a < 180.0 - 1e-9)
                    thetas.push_back(geom::normalizeRad(s0.self.body_rad - geom::degToRad(a)));
            }
            if (modern) dirs = grid_.modern_turned_dirs_deg; else dirs.push_back(0.0);
        }
        for (double theta : thetas) {
            SimState s = s0;
            seq.clear();
            if (!turnPrefix(model, s, theta, k, seq, rng)) continue;
            for (double dir : dirs) dashPhase(s, k, fixedDir(dir));
        }

        // Aimed sequences: for each target time T the body is turned to face the ball's
        // position at T as seen from where the player's own drift takes it (with small
        // offsets), then dashes run at that point (modern: re-aimed every cycle).
        const Vec2 origin = idle.self.pos + idle.self.vel * physics::decayedTravelLimit(p_decay);
        for (int T = std::max(lb, k + 1); T < bestLimit() && T <= horizon; ++T) {
            const Vec2 q = traj_[static_cast<std::size_t>(T)];
            if (k == 0 && modern) {
                SimState s = s0;
                seq.clear();
                dashPhase(s, 0, aimAt(q));
            }
            if (k == 0) continue;
            const double aim = (q - origin).angleRad();
            for (double off_deg : grid_.aim_offsets_deg) {
                const double theta = geom::normalizeRad(aim + geom::degToRad(off_deg));
                SimState s = s0;
                seq.clear();
                if (!turnPrefix(model, s, theta, k, seq, rng)) continue;
                if (modern) dashPhase(s, k, aimAt(q)); else dashPhase(s, k, fixedDir(0.0));
            }
        }
    }
}

}  // namespace rc2d::skills
