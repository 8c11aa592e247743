// SPDX-License-Identifier: MIT
#include "skills/intercept/auto_policy.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "valuefn/intercept_state.h"
#include "skills/intercept/intercept_env.h"
#include "skills/intercept/intercept_factory.h"
#include "skills/intercept/learnt_policy.h"
#include "skills/intercept/sim.h"

namespace rc2d::skills {

AutoPolicy::AutoPolicy(std::unique_ptr<InterceptPolicy> base_act,
                       std::unique_ptr<InterceptPolicy> base_roll,
                       std::unique_ptr<InterceptPolicy> learnt_act,
                       std::unique_ptr<InterceptPolicy> learnt_roll, AutoConfig cfg,
                       std::string learnt_status)
    : base_act_(std::move(base_act)),
      base_roll_(std::move(base_roll)),
      learnt_act_(std::move(learnt_act)),
      learnt_roll_(std::move(learnt_roll)),
      cfg_(cfg),
      learnt_status_(std::move(learnt_status)) {
    if (!base_act_ || !base_roll_) throw std::invalid_argument("auto: needs a base policy");
    if (!learnt_act_ || !learnt_roll_) {
        learnt_act_.reset();
        learnt_roll_.reset();
        if (learnt_status_ == "ok") learnt_status_ = "no learnt policy given";
    }
}

void AutoPolicy::reset() {
    base_act_->reset();
    if (learnt_act_) learnt_act_->reset();
    if (ref_act_) ref_act_->reset();
}

bool AutoPolicy::inLearntDomain(const InterceptContext& ctx) const {
    const auto s = valuefn::encodeInterceptState(ctx.ball.pos, ctx.ball.vel, ctx.self.pos,
                                                 ctx.self.vel, ctx.self.body_rad);
    return s.dist <= cfg_.max_dist && std::abs(s.player_vx) <= cfg_.max_player_speed &&
           std::abs(s.player_vy) <= cfg_.max_player_speed &&
           std::abs(s.ball_vx) <= cfg_.max_ball_speed && std::abs(s.ball_vy) <= cfg_.max_ball_speed;
}

std::optional<int> AutoPolicy::rolloutCycles(InterceptPolicy& p, const InterceptContext& ctx) {
    const physics::Model& nf = nf_.of(*ctx.model);
    p.reset();
    InterceptContext c = ctx;
    c.model = &nf;
    physics::Rng rng(0);  // the noise-free model never draws
    auto rule = [&](const SimState& s, int) {
        c.self = s.self;
        c.ball = s.ball;
        return p.decide(c).command;
    };
    return rollout(nf, simStateOf(ctx), cfg_.horizon, rule, rng);
}

std::optional<int> AutoPolicy::memoCycles(InterceptPolicy& p, RolloutMemo& memo,
                                          const InterceptContext& ctx, int beat) {
    const physics::Model& nf = nf_.of(*ctx.model);
    const SimState s0 = simStateOf(ctx);
    // Where the current state lies on the kept rollout (bit for bit), if it does.
    std::size_t k = memo.states.size();
    if (memo.model == &nf && memo.world == ctx.world && memo.action_set == ctx.action_set)
        for (std::size_t j = 0; j < memo.states.size(); ++j)
            if (sameState(memo.states[j], s0)) {
                k = j;
                break;
            }
    if (k == memo.states.size()) {  // a new rollout from here
        p.reset();
        memo.states.assign(1, s0);
        memo.ended = s0.kickable(nf);
        memo.model = &nf;
        memo.world = ctx.world;
        memo.action_set = ctx.action_set;
        k = 0;
    }
    InterceptContext c = ctx;  // the context rolloutCycles gives the policy
    c.model = &nf;
    physics::Rng rng(0);  // the noise-free model never draws
    const auto horizon = static_cast<std::size_t>(cfg_.horizon);
    for (;;) {
        const std::size_t steps = memo.states.size() - 1 - k;  // cycles played from s0
        // InterceptEnv's rule: kickable at k <= horizon is a success, else the limit.
        if (memo.ended && steps <= horizon) return static_cast<int>(steps);
        if (memo.ended || steps >= horizon) return std::nullopt;
        // Needs more than steps + n cycles if the ball is out of reach for the next n.
        if (beat > 0 &&
            outOfReach(nf, memo.states.back(), beat - 1 - static_cast<int>(steps), reach_traj_, reach_))
            return std::nullopt;
        SimState next = memo.states.back();
        c.self = next.self;
        c.ball = next.ball;
        next.advance(nf, p.decide(c).command, rng);
        memo.ended = next.kickable(nf);
        memo.states.push_back(next);
    }
}

double AutoPolicy::expectedCyclesUnderNoise(const physics::BodyCommand& cmd,
                                            const InterceptContext& ctx,
                                            const physics::Model& world) {
    const physics::Model& nf = nf_.of(*ctx.model);
    const SimState s0 = simStateOf(ctx);
    InterceptContext c = ctx;
    c.model = &nf;
    c.world = nullptr;
    const int n = std::max(1, cfg_.noise_samples);
    double sum = 0.0;
    for (int k = 0; k < n; ++k) {
        // The same seed per k for every candidate: common random numbers, so the comparison is
        // paired (the draws only differ where the two commands consume different counts).
        physics::Rng rng(physics::Rng::seedFor(cfg_.noise_seed, static_cast<std::uint64_t>(k)));
        SimState s = s0;
        s.advance(world, cmd, rng);
        double cost = 1.0;
        if (!s.kickable(world)) {
            c.self = s.self;
            c.ball = s.ball;
            InterceptPolicy& ref = ref_roll_ ? *ref_roll_ : *base_roll_;
            ref.reset();
            const auto d = ref.decide(c);
            cost += d.predicted_cycles ? *d.predicted_cycles : kInterceptHorizon;
        }
        sum += cost;
    }
    return sum / n;
}

InterceptDecision AutoPolicy::decideNoisy(const InterceptContext& ctx, const physics::Model& world) {
    // Every candidate plans noise-free (as in the noise-free arbiter); only the scoring sees noise.
    InterceptContext pc = ctx;
    pc.model = &nf_.of(*ctx.model);
    pc.world = nullptr;
    InterceptDecision r = (ref_act_ ? *ref_act_ : *base_act_).decide(pc);
    std::optional<InterceptDecision> b;
    if (ref_act_) b = base_act_->decide(pc);
    InterceptDecision l = learnt_act_->decide(pc);
    const bool b_same = !b || b->command == r.command;
    if (b_same && l.command == r.command) {
        ++choices_["noisy_same"];
        return r;
    }
    const double qr = expectedCyclesUnderNoise(r.command, ctx, world);
    double best = qr - cfg_.noise_margin;
    const char* choice = "noisy_mb";
    InterceptDecision d = r;
    double qd = qr;
    auto consider = [&](const InterceptDecision& cand, const char* name) {
        if (cand.command == r.command) return;
        const double q = expectedCyclesUnderNoise(cand.command, ctx, world);
        if (q < best) {
            best = q;
            qd = q;
            d = cand;
            choice = name;
        }
    };
    if (!b_same) consider(*b, "noisy_base");
    consider(l, "noisy_learnt");
    ++choices_[choice];
    d.predicted_cycles = static_cast<int>(std::lround(qd));
    return d;
}

InterceptDecision AutoPolicy::decide(const InterceptContext& ctx) {
    // The base acts on the noise-free model too: the player hands over the server's model,
    // whose noise a planner must not draw from (rc2d eval already passes a noise-free one).
    InterceptContext pc = ctx;
    pc.model = &nf_.of(*ctx.model);
    pc.world = nullptr;
    if (!learnt_act_) {
        ++choices_["fallback_missing"];
        return base_act_->decide(pc);
    }
    if (!inLearntDomain(ctx)) {
        ++choices_["fallback_domain"];
        return base_act_->decide(pc);
    }
    const physics::Model& world = worldModelOf(ctx);
    if (cfg_.noise == AutoConfig::Noise::Model && hasMotionNoise(world)) return decideNoisy(ctx, world);
    // Both rollouts, through the memo where the policy is stateless. The learnt one only has to
    // tell whether it beats the base: it stops once outOfReach proves it needs base cycles or
    // more (horizon + 1 when the base does not make it), which cannot change the choice.
    const std::optional<int> base = base_roll_->isStateless()
                                        ? memoCycles(*base_roll_, base_memo_, ctx, 0)
                                        : rolloutCycles(*base_roll_, ctx);
    const int beat = base ? *base : cfg_.horizon + 1;
    const std::optional<int> learnt = learnt_roll_->isStateless()
                                          ? memoCycles(*learnt_roll_, learnt_memo_, ctx, beat)
                                          : rolloutCycles(*learnt_roll_, ctx);
    // None = not within the horizon (or, for learnt, proved not to beat the base). Ties go to
    // the model-based policy (known behaviour).
    const bool take_learnt = learnt && (!base || *learnt < *base);
    InterceptDecision d = take_learnt ? learnt_act_->decide(pc) : base_act_->decide(pc);
    ++choices_[take_learnt ? "learnt" : "mb"];
    if (const auto& cycles = take_learnt ? learnt : base) d.predicted_cycles = *cycles;
    return d;
}

std::unique_ptr<InterceptPolicy> makeAutoPolicy(const std::map<std::string, std::string>& options) {
    std::string base = "mb";
    std::string model = defaultLearntModelPath();
    AutoConfig cfg;
    for (const auto& [k, v] : options) {
        if (k == "base") base = v;
        else if (k == "model") model = v;
        else if (k == "horizon") cfg.horizon = intOption("auto", k, v, 1, 1000);
        else if (k == "noise") {
            if (v == "model") cfg.noise = AutoConfig::Noise::Model;
            else if (v == "ignore") cfg.noise = AutoConfig::Noise::Ignore;
            else throw std::invalid_argument("auto: option noise must be model or ignore, got '" + v + "'");
        }
        else if (k == "samples") cfg.noise_samples = intOption("auto", k, v, 1, 64);
        else if (k == "seed") cfg.noise_seed = seedOption("auto", k, v);
        else if (k == "margin") cfg.noise_margin = numberOption("auto", k, v, 0.0, 100.0);
        else throw std::invalid_argument("auto: unknown option '" + k + "'");
    }
    if (base != "mb" && base != "omni") throw std::invalid_argument("auto: base must be mb or omni");
    std::unique_ptr<InterceptPolicy> la, lr;
    std::string status = "ok";
    auto a = LearntPolicy::fromFile(model);
    auto b = LearntPolicy::fromFile(model);
    if (a && b) {
        la = std::move(a.value());
        lr = std::move(b.value());
    } else {
        status = a ? b.message() : a.message();
    }
    auto arb = std::make_unique<AutoPolicy>(makeInterceptPolicy(base), makeInterceptPolicy(base),
                                            std::move(la), std::move(lr), cfg, status);
    if (base != "mb") arb->setNoisyReference(makeInterceptPolicy("mb"), makeInterceptPolicy("mb"));
    return arb;
}

}  // namespace rc2d::skills
