// SPDX-License-Identifier: MIT
#include "skills/intercept/learnt_policy.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <variant>

#include "valuefn/value_file.h"
#include "skills/intercept/intercept_factory.h"
#include "sim/physics/control.h"
#include "sim/params/formulas.h"

namespace rc2d::skills {

namespace ph = rc2d::physics;

namespace {

/// Appends the aimed turns of LearntActionConfig::aimed_turns. The ball's noise-free position
/// t cycles ahead is pos + vel * (1 - decay^t) / (1 - decay) (no collision: the player is not
/// stepped here).
void addAimedTurns(const ph::Model& model, const SimState& s, const LearntActionConfig& cfg,
                   std::vector<LearntAction>& out) {
    if (cfg.aimed_turns <= 0) return;
    const double decay = model.server.ball_decay;
    const std::size_t first = out.size();
    double sum = 0.0, pow_t = 1.0;  // sum = 1 + decay + ... + decay^(t-1)
    for (int t = 1; t <= cfg.aimed_turns; ++t) {
        sum += pow_t;
        pow_t *= decay;
        const geom::Vec2 target = s.ball.pos + s.ball.vel * sum;
        const geom::Vec2 to = target - s.self.pos;
        if (to.norm() < 1e-9) continue;
        const double err = geom::normalizeRad(to.angleRad() - s.self.body_rad);
        const double moment = ph::turnMomentDegFor(model, s.self, err);
        bool duplicate = std::abs(moment) < 0.25;  // no turn at all: that is NoCommand
        for (std::size_t i = first; i < out.size() && !duplicate; ++i)
            duplicate = std::abs(std::get<ph::Turn>(out[i].command).moment_deg - moment) < 0.25;
        if (!duplicate) out.push_back({ph::Turn{moment}, cfg.turn_cost_factor, true});
    }
}

}  // namespace

void buildLearntActions(const ph::Model& model, const SimState& s,
                        const LearntActionConfig& cfg, std::vector<LearntAction>& out) {
    out.clear();
    const ph::PlayerState& self = s.self;
    // Dashes first: the lookahead keeps the first of equal Q values, and a tie between moving
    // and turning is better broken towards moving (turning can always be done later).
    for (double p : cfg.dash_powers) out.push_back({ph::Dash{p, 0.0}, 1.0, false});
    if (cfg.action_set == ActionSet::Modern)
        for (double d : cfg.dash_dirs_deg) out.push_back({ph::Dash{100.0, d}, 1.0, false});
    // Player::turn: achieved turn = moment / (1 + inertia_moment * |v|), moment clamped to
    // [minmoment, maxmoment]. Ask for whole multiples of turn_step_deg of achieved turn.
    const auto& type = model.types.at(static_cast<std::size_t>(self.type_index));
    const double damp = params::turnDivisor(type, self.vel.norm());
    const double max_turn = model.server.maxmoment / damp;
    const double step = std::max(0.5, cfg.turn_step_deg);
    for (int side : {1, -1}) {
        for (double t = step; t <= 180.0 + 1e-9; t += step) {
            const bool last = t >= max_turn;
            const double moment = last ? model.server.maxmoment : t * damp;
            out.push_back({ph::Turn{side * moment}, cfg.turn_cost_factor, true});
            if (last) break;
        }
    }
    addAimedTurns(model, s, cfg, out);
    out.push_back({ph::NoCommand{}, 1.0, false});
}

valuefn::KinematicParams kinematicParamsOf(const ph::Model& model, int type_index) {
    ph::PlayerState self;
    self.type_index = type_index >= 0 && static_cast<std::size_t>(type_index) < model.types.size() ? type_index : 0;
    const auto& type = model.types.at(static_cast<std::size_t>(self.type_index));
    valuefn::KinematicParams p;
    p.ball_decay = model.server.ball_decay;
    p.player_decay = type.player_decay;
    p.dash_accel_max = ph::maxDashAccel(model, self);
    p.player_speed_max = type.player_speed_max;
    p.kickable_area = kickableArea(model, self);
    return p;
}

std::array<double, 6> encodeSim(const SimState& s) {
    return valuefn::normaliseInterceptState(valuefn::encodeInterceptState(
        s.ball.pos, s.ball.vel, s.self.pos, s.self.vel, s.self.body_rad));
}

double successorValue(const ph::Model& model, const SimState& next, const valuefn::ValueFunction& v) {
    if (next.kickable(model)) return 0.0;
    const auto x = encodeSim(next);
    return std::clamp(v.evaluate(x), 0.0, double(kInterceptHorizon));
}

double actionValue(const ph::Model& noise_free, const SimState& s, const LearntAction& a,
                   const valuefn::ValueFunction& v, ph::Rng& rng) {
    SimState n = s;
    n.advance(noise_free, a.command, rng);
    return a.cost + successorValue(noise_free, n, v);
}

double greedyLookahead(const ph::Model& noise_free, const SimState& s,
                       const valuefn::ValueFunction& v, const LearntActionConfig& cfg,
                       std::vector<LearntAction>& actions, int* best_index) {
    buildLearntActions(noise_free, s, cfg, actions);
    ph::Rng rng(0);  // the model is noise-free: never drawn from
    double best = std::numeric_limits<double>::infinity();
    int arg = 0;
    for (std::size_t i = 0; i < actions.size(); ++i) {
        const double q = actionValue(noise_free, s, actions[i], v, rng);
        if (q < best) {
            best = q;
            arg = static_cast<int>(i);
        }
    }
    if (best_index) *best_index = arg;
    return best;
}

std::string learntMetadata(const LearntActionConfig& cfg, const std::string& note) {
    std::ostringstream s;
    s.precision(17);
    s << "rc2d-learnt-intercept 1\n";
    s << "action_set " << (cfg.action_set == ActionSet::Modern ? "modern" : "classic") << "\n";
    s << "turn_step_deg " << cfg.turn_step_deg << "\n";
    s << "dash_powers";
    for (double p : cfg.dash_powers) s << " " << p;
    s << "\ndash_dirs_deg";
    for (double d : cfg.dash_dirs_deg) s << " " << d;
    s << "\nturn_cost_factor " << cfg.turn_cost_factor << "\n";
    if (cfg.aimed_turns > 0) s << "aimed_turns " << cfg.aimed_turns << "\n";
    std::string n = note;
    std::replace(n.begin(), n.end(), '\n', ' ');
    s << "note " << n << "\n";
    return s.str();
}

valuefn::Result<LearntActionConfig> parseLearntMetadata(const std::string& text) {
    using R = valuefn::Result<LearntActionConfig>;
    std::istringstream in(text);
    std::string line;
    if (!std::getline(in, line) || line != "rc2d-learnt-intercept 1")
        return R::error("metadata is not 'rc2d-learnt-intercept 1' (not a learnt intercept model?)");
    LearntActionConfig c;
    int lineno = 1;
    while (std::getline(in, line)) {
        ++lineno;
        std::istringstream ls(line);
        std::string key;
        ls >> key;
        if (key == "action_set") {
            std::string v;
            ls >> v;
            if (v != "classic" && v != "modern") return R::error("metadata line " + std::to_string(lineno) + ": bad action_set");
            c.action_set = v == "modern" ? ActionSet::Modern : ActionSet::Classic;
        } else if (key == "turn_step_deg") {
            ls >> c.turn_step_deg;
        } else if (key == "dash_powers" || key == "dash_dirs_deg") {
            auto& vec = key == "dash_powers" ? c.dash_powers : c.dash_dirs_deg;
            vec.clear();
            double v;
            while (ls >> v) vec.push_back(v);
            ls.clear();
        } else if (key == "turn_cost_factor") {
            ls >> c.turn_cost_factor;
        } else if (key == "aimed_turns") {
            ls >> c.aimed_turns;
        } else if (key == "note" || key.empty()) {
            continue;
        } else {
            return R::error("metadata line " + std::to_string(lineno) + ": unknown key " + key);
        }
        if (ls.fail()) return R::error("metadata line " + std::to_string(lineno) + ": bad value");
    }
    return R(c);
}

std::string defaultLearntModelPath() {
    const std::string rel = "models/learnt_intercept.rc2dv";
    if (std::filesystem::exists(rel)) return rel;
    // The source tree from the build, not from __FILE__: ccache's base_dir makes __FILE__ relative.
    return (std::filesystem::path(RC2D_SOURCE_DIR) / rel).string();
}

LearntPolicy::LearntPolicy(std::shared_ptr<const valuefn::ValueFunction> v, LearntActionConfig cfg)
    : v_(std::move(v)), cfg_(std::move(cfg)), run_cfg_(cfg_) {
    scratch_.reserve(128);
}

valuefn::Result<std::unique_ptr<LearntPolicy>> LearntPolicy::fromFile(const std::string& path) {
    using R = valuefn::Result<std::unique_ptr<LearntPolicy>>;
    auto loaded = valuefn::loadValue(path);
    if (!loaded) return R::error(loaded.message());
    auto cfg = parseLearntMetadata(loaded.value().metadata);
    if (!cfg) return R::error(path + ": " + cfg.message());
    if (loaded.value().value->inputDim() != 6) return R::error(path + ": value function is not 6-D");
    std::shared_ptr<const valuefn::ValueFunction> v(std::move(loaded.value().value));
    return R(std::make_unique<LearntPolicy>(std::move(v), cfg.value()));
}

InterceptDecision LearntPolicy::decide(const InterceptContext& ctx) {
    // The lookahead plans in the noise-free model (the expectation of the noisy one to first
    // order).
    const ph::Model& nf = nf_.of(*ctx.model);
    run_cfg_.action_set = ctx.action_set;  // the caller decides classic or modern
    int best = 0;
    const physics::Model& world = worldModelOf(ctx);
    double q = 0.0;
    if (noise_samples_ > 0 && hasMotionNoise(world)) {
        // Expected successor value under the world's noise: a plan that only just reaches the
        // ball noise-free scores what its noisy successors are worth.
        const SimState s0 = simStateOf(ctx);
        buildLearntActions(nf, s0, run_cfg_, scratch_);
        q = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < scratch_.size(); ++i) {
            double sum = 0.0;
            for (int k = 0; k < noise_samples_; ++k) {
                ph::Rng rng(ph::Rng::seedFor(noise_seed_, static_cast<std::uint64_t>(k)));
                SimState n = s0;
                n.advance(world, scratch_[i].command, rng);
                sum += successorValue(nf, n, *v_);
            }
            const double qi = scratch_[i].cost + sum / noise_samples_;
            if (qi < q) {
                q = qi;
                best = static_cast<int>(i);
            }
        }
    } else {
        q = greedyLookahead(nf, simStateOf(ctx), *v_, run_cfg_, scratch_, &best);
    }
    InterceptDecision d;
    d.command = scratch_[static_cast<std::size_t>(best)].command;
    d.predicted_cycles = static_cast<int>(std::lround(q));
    return d;
}

// `learnt[:model=FILE]`: the shipped model when no file is given. A model that does not load is
// a start-up error (std::invalid_argument, like every other bad policy spec).
std::unique_ptr<InterceptPolicy> makeLearntPolicy(const std::map<std::string, std::string>& options) {
    std::string model = defaultLearntModelPath();
    int samples = kLearntNoiseSamples;
    for (const auto& [k, v] : options) {
        if (k == "model") model = v;
        else if (k == "samples") {
            const auto [ptr, ec] = std::from_chars(v.data(), v.data() + v.size(), samples);
            if (ec != std::errc() || ptr != v.data() + v.size() || samples < 0 || samples > 64)
                throw std::invalid_argument("learnt: option samples needs an integer in 0..64, got '" + v + "'");
        }
        else throw std::invalid_argument("learnt: unknown option '" + k + "'");
    }
    auto p = LearntPolicy::fromFile(model);
    if (!p) throw std::invalid_argument("learnt: " + p.message());
    p.value()->setNoiseSamples(samples);
    return std::unique_ptr<InterceptPolicy>(std::move(p.value()));
}

}  // namespace rc2d::skills
