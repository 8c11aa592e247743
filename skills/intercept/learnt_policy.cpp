// SPDX-License-Identifier: MIT
#include "skills/intercept/learnt_policy.h"

#include <algorithm>
#include <cstring>
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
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
    const auto& type = model.type(self.type_index);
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
    const auto& type = model.type(self.type_index);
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

void successorValues(const ph::Model& model, std::span<const SimState> next,
                     const valuefn::ValueFunction& v, std::span<double> out) {
    // The non-kickable states' encodings go to V in one batch call per chunk. The successors of
    // all turns share the ball and the player's position and velocity, so they share the
    // encoding's frame (an atan2, two rotations): it is recomputed only when those change.
    constexpr std::size_t kChunk = kLookaheadChunk;
    double rows[kChunk * 6], vals[kChunk];
    std::size_t idx[kChunk];
    valuefn::InterceptFrame frame;
    std::array<geom::Vec2, 4> frame_key{};
    bool have_frame = false;
    for (std::size_t i0 = 0; i0 < next.size(); i0 += kChunk) {
        const std::size_t m = std::min(kChunk, next.size() - i0);
        std::size_t n = 0;
        for (std::size_t k = 0; k < m; ++k) {
            const SimState& st = next[i0 + k];
            if (st.kickable(model)) {
                out[i0 + k] = 0.0;
                continue;
            }
            const std::array<geom::Vec2, 4> key{st.ball.pos, st.ball.vel, st.self.pos, st.self.vel};
            if (!have_frame || std::memcmp(key.data(), frame_key.data(), sizeof key) != 0) {
                frame = valuefn::interceptFrame(st.ball.pos, st.ball.vel, st.self.pos, st.self.vel);
                frame_key = key;
                have_frame = true;
            }
            // encodeSim(st), with the shared frame
            const auto x = valuefn::normaliseInterceptState(valuefn::encodeInFrame(frame, st.self.body_rad));
            std::copy(x.begin(), x.end(), rows + n * 6);
            idx[n++] = i0 + k;
        }
        if (n == 0) continue;
        v.evaluateBatch(std::span<const double>(rows, n * 6), std::span<double>(vals, n));
        for (std::size_t j = 0; j < n; ++j)
            out[idx[j]] = std::clamp(vals[j], 0.0, double(kInterceptHorizon));
    }
}

double actionValue(const ph::Model& noise_free, const SimState& s, const LearntAction& a,
                   const valuefn::ValueFunction& v, ph::Rng& rng) {
    SimState n = s;
    n.advance(noise_free, a.command, rng);
    return a.cost + successorValue(noise_free, n, v);
}

void actionValues(const ph::Model& noise_free, const SimState& s,
                  std::span<const LearntAction> actions, const valuefn::ValueFunction& v,
                  std::span<double> q) {
    // The model is noise-free, so rng is never drawn from: one per thread, not one per call
    // (seeding an mt19937_64 was 14% of a grid TD(1) episode).
    thread_local ph::Rng rng(0);
    constexpr std::size_t kChunk = kLookaheadChunk;
    SimState next[kChunk];
    double val[kChunk];
    for (std::size_t i0 = 0; i0 < actions.size(); i0 += kChunk) {
        const std::size_t m = std::min(kChunk, actions.size() - i0);
        for (std::size_t k = 0; k < m; ++k) {
            next[k] = s;
            next[k].advance(noise_free, actions[i0 + k].command, rng);
        }
        successorValues(noise_free, std::span<const SimState>(next, m), v, std::span<double>(val, m));
        for (std::size_t k = 0; k < m; ++k) q[i0 + k] = actions[i0 + k].cost + val[k];
    }
}

double greedyLookahead(const ph::Model& noise_free, const SimState& s,
                       const valuefn::ValueFunction& v, const LearntActionConfig& cfg,
                       std::vector<LearntAction>& actions, int* best_index) {
    buildLearntActions(noise_free, s, cfg, actions);
    double q[kLookaheadChunk];
    double best = std::numeric_limits<double>::infinity();
    int arg = 0;
    for (std::size_t i0 = 0; i0 < actions.size(); i0 += kLookaheadChunk) {
        const std::size_t m = std::min(kLookaheadChunk, actions.size() - i0);
        actionValues(noise_free, s, std::span<const LearntAction>(actions).subspan(i0, m), v,
                     std::span<double>(q, m));
        for (std::size_t k = 0; k < m; ++k) {
            if (q[k] < best) {  // strict: the first of equal values wins
                best = q[k];
                arg = static_cast<int>(i0 + k);
            }
        }
    }
    if (best_index) *best_index = arg;
    return best;
}

std::uint64_t stateSeed(const SimState& s) {
    const double xs[] = {s.ball.pos.x, s.ball.pos.y, s.ball.vel.x, s.ball.vel.y, s.self.pos.x,
                         s.self.pos.y, s.self.vel.x, s.self.vel.y, s.self.body_rad};
    std::uint64_t h = 0x243F6A8885A308D3ULL;
    for (double x : xs) {
        std::uint64_t bits = 0;
        std::memcpy(&bits, &x, sizeof bits);
        h = ph::Rng::seedFor(h, bits);
    }
    return h;
}

double noisyLookahead(const ph::Model& noise_free, const ph::Model& world, const SimState& s,
                      const valuefn::ValueFunction& v, const LearntActionConfig& cfg,
                      const LearntNoiseConfig& noise, NoisyLookaheadScratch& sc, int* best_index) {
    auto& actions = sc.actions;
    buildLearntActions(noise_free, s, cfg, actions);
    sc.q_nf.resize(actions.size());
    sc.order.resize(actions.size());
    actionValues(noise_free, s, actions, v, sc.q_nf);
    for (std::size_t i = 0; i < actions.size(); ++i) sc.order[i] = static_cast<int>(i);
    // The noise-free ranking; ties by index, so order[0] is greedyLookahead's argmin.
    const std::size_t m = noise.contenders > 0
                              ? std::min(actions.size(), static_cast<std::size_t>(noise.contenders))
                              : actions.size();
    std::partial_sort(sc.order.begin(), sc.order.begin() + static_cast<std::ptrdiff_t>(m),
                      sc.order.end(), [&](int a, int b) {
                          const double qa = sc.q_nf[static_cast<std::size_t>(a)];
                          const double qb = sc.q_nf[static_cast<std::size_t>(b)];
                          return qa < qb || (qa == qb && a < b);
                      });
    // K streams seeded from the state: deterministic for a given input, and copied per action
    // so every action meets the same draws (a paired comparison).
    const int k_n = std::max(1, noise.samples);
    const std::uint64_t base = noise.seed ^ stateSeed(s);
    sc.streams.clear();
    for (int k = 0; k < k_n; ++k)
        sc.streams.emplace_back(ph::Rng::seedFor(base, static_cast<std::uint64_t>(k)));
    sc.samples.resize(static_cast<std::size_t>(k_n));
    sc.sample_values.resize(static_cast<std::size_t>(k_n));
    auto score = [&](const LearntAction& a) {
        for (int k = 0; k < k_n; ++k) {
            ph::Rng r = sc.streams[static_cast<std::size_t>(k)];
            SimState& n = sc.samples[static_cast<std::size_t>(k)];
            n = s;
            n.advance(world, a.command, r);
        }
        if (noise.depth >= 2) {
            for (int k = 0; k < k_n; ++k) {
                const SimState& n = sc.samples[static_cast<std::size_t>(k)];
                sc.sample_values[static_cast<std::size_t>(k)] =
                    n.kickable(noise_free) ? 0.0 : greedyLookahead(noise_free, n, v, cfg, sc.inner);
            }
        } else {
            successorValues(noise_free, sc.samples, v, sc.sample_values);
        }
        double sum = 0.0, sum2 = 0.0;
        for (const double val : sc.sample_values) {
            sum += val;
            sum2 += val * val;
        }
        const double mean = sum / k_n;
        const double var = std::max(0.0, sum2 / k_n - mean * mean);
        return a.cost + mean + noise.risk * std::sqrt(var);
    };
    const int nf_best = sc.order[0];
    const double q_keep = score(actions[static_cast<std::size_t>(nf_best)]);
    double best_q = q_keep;
    int best = nf_best;
    for (std::size_t j = 1; j < m; ++j) {
        const int i = sc.order[j];
        const double q = score(actions[static_cast<std::size_t>(i)]);
        if (q < q_keep - noise.margin && q < best_q) {
            best_q = q;
            best = i;
        }
    }
    if (best_index) *best_index = best;
    return best_q;
}

LearntNoiseConfig defaultLearntNoiseConfig() {
    // Chosen on 1000 held-out situations (rc2d situations --seed 2), 3 noise seeds, with the
    // shipped noisy value: 8 samples of the 5 best actions, margin 0.25 cycles
    // (docs/benchmarks.md "learnt under noise").
    LearntNoiseConfig c;
    c.samples = 8;
    c.contenders = 5;
    c.margin = 0.25;
    return c;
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

namespace {

// A shipped model file: relative to the working directory when run from the checkout, else in
// the source tree from the build (not from __FILE__: ccache's base_dir makes __FILE__ relative).
std::string shippedModelPath(const std::string& rel) {
    if (std::filesystem::exists(rel)) return rel;
    return (std::filesystem::path(RC2D_SOURCE_DIR) / rel).string();
}

}  // namespace

std::string defaultLearntModelPath() { return shippedModelPath("models/learnt_intercept.rc2dv"); }

std::string defaultLearntNoisyModelPath() {
    return shippedModelPath("models/learnt_intercept_noisy.rc2dv");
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
    // Under noise: the noisy value where there is one, scored over noisy successors when
    // samples > 0. A noise-free world keeps the plain greedy lookahead over the noise-free value.
    const physics::Model& world = worldModelOf(ctx);
    const bool noisy = (noise_.samples > 0 || v_noisy_) && hasMotionNoise(world);
    const valuefn::ValueFunction& v = noisy && v_noisy_ ? *v_noisy_ : *v_;
    const SimState s0 = simStateOf(ctx);
    InterceptDecision d;
    if (noisy && noise_.samples > 0) {
        const double q = noisyLookahead(nf, world, s0, v, run_cfg_, noise_, noisy_scratch_, &best);
        d.command = noisy_scratch_.actions[static_cast<std::size_t>(best)].command;
        d.predicted_cycles = static_cast<int>(std::lround(q));
        return d;
    }
    const double q = greedyLookahead(nf, s0, v, run_cfg_, scratch_, &best);
    d.command = scratch_[static_cast<std::size_t>(best)].command;
    d.predicted_cycles = static_cast<int>(std::lround(q));
    return d;
}

// `learnt[:model=FILE,noisy_model=FILE|none,samples=K,contenders=M,margin=C,risk=R,depth=D,seed=S]`: the shipped
// model when no file is given, the noisy lookahead of defaultLearntNoiseConfig() unless the
// options say otherwise. A model that does not load is a start-up error (std::invalid_argument,
// like every other bad policy spec).
std::unique_ptr<InterceptPolicy> makeLearntPolicy(const std::map<std::string, std::string>& options) {
    std::string model = defaultLearntModelPath();
    std::optional<std::string> noisy_model;
    LearntNoiseConfig noise = defaultLearntNoiseConfig();
    bool samples_given = false;
    for (const auto& [k, v] : options) {
        if (k == "model") model = v;
        else if (k == "noisy_model") noisy_model = v;
        else if (k == "samples") {
            noise.samples = intOption("learnt", k, v, 0, 64);
            samples_given = true;
        }
        else if (k == "contenders") noise.contenders = intOption("learnt", k, v, 0, 1000);
        else if (k == "depth") noise.depth = intOption("learnt", k, v, 1, 2);
        else if (k == "margin") noise.margin = numberOption("learnt", k, v, 0.0, 100.0);
        else if (k == "risk") noise.risk = numberOption("learnt", k, v, 0.0, 100.0);
        else if (k == "seed") noise.seed = seedOption("learnt", k, v);
        else throw std::invalid_argument("learnt: unknown option '" + k + "'");
    }
    auto p = LearntPolicy::fromFile(model);
    if (!p) throw std::invalid_argument("learnt: " + p.message());
    // The shipped model comes with its noisy refit; another model only with noisy_model=FILE.
    if (!noisy_model && options.find("model") == options.end() &&
        std::filesystem::exists(defaultLearntNoisyModelPath()))
        noisy_model = defaultLearntNoisyModelPath();
    if (noisy_model && *noisy_model != "none") {
        auto nv = valuefn::loadValue(*noisy_model);
        if (!nv) throw std::invalid_argument("learnt: noisy_model: " + nv.message());
        if (nv.value().value->inputDim() != 6)
            throw std::invalid_argument("learnt: noisy_model: " + *noisy_model + ": value function is not 6-D");
        p.value()->setNoisyValue(std::shared_ptr<const valuefn::ValueFunction>(std::move(nv.value().value)));
    }
    // The default noisy lookahead goes with a noisy value: over a noise-free value the mean of
    // noisy successors was measured slower (docs/benchmarks.md), so without one it is off
    // unless asked for.
    if (!p.value()->noisyValue() && !samples_given) noise.samples = 0;
    p.value()->setNoiseConfig(noise);
    return std::unique_ptr<InterceptPolicy>(std::move(p.value()));
}

}  // namespace rc2d::skills
