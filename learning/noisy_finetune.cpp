// SPDX-License-Identifier: MIT
#include "learning/noisy_finetune.h"

#include <Eigen/Dense>

#include <algorithm>
#include <numeric>
#include <vector>

#include "learning/situations.h"
#include "learning/train_episode.h"
#include "skills/intercept/intercept_env.h"
#include "skills/intercept/mb_policy.h"

namespace rc2d::learn {

namespace ph = rc2d::physics;

double meanNoisyMbCycles(const ph::Model& model, const ph::Model& noise_free, const skills::SimState& s,
                         int n, std::uint64_t seed) {
    skills::MbPolicy mb(skills::TurnTolerance{});
    skills::InterceptContext ctx;
    ctx.model = &noise_free;
    double sum = 0.0;
    for (int r = 0; r < n; ++r) {
        ph::Rng rng(ph::Rng::seedFor(seed, static_cast<std::uint64_t>(r)));
        skills::InterceptEnv env(model, rng);
        env.reset(s);
        mb.reset();
        skills::playEpisode(env, mb, ctx);
        sum += env.cycles();
    }
    return sum / std::max(1, n);
}

NoisyFinetuneReport fineTuneUnderNoise(valuefn::ValueFunction& v, const skills::LearntActionConfig& actions,
                                       const NoisyFinetuneConfig& cfg) {
    const ph::Model model = ph::Model::withDefaultType(params::ServerParams::v19Defaults());
    const ph::Model nf = model.noiseFree();
    const auto starts = generateSituations(cfg.starts, cfg.seed, model.server);

    // 1. Behaviour: noisy epsilon-greedy episodes of the lookahead over the current value.
    std::vector<std::vector<skills::SimState>> per_start(starts.size());
    parallelFor(starts.size(), cfg.threads, [&](std::size_t i) {
        ph::Rng rng(ph::Rng::seedFor(cfg.seed ^ 0xBE4A71ULL, i));
        const auto ep = runTrainingEpisode(model, nf, skills::simStateOf(starts[i], model), v, actions,
                                           cfg.epsilon, rng);
        std::vector<skills::SimState>& out = per_start[i];
        std::vector<skills::LearntAction> acts;
        std::vector<std::pair<double, int>> q;
        ph::Rng r0(0);
        for (std::size_t k = 0; k < ep.visited.size(); ++k) {
            const skills::SimState& s = ep.visited[k].state;
            out.push_back(s);
            // 2. The comparisons the lookahead makes: one noisy successor of each of the best
            // few actions by the noise-free Q.
            skills::buildLearntActions(nf, s, actions, acts);
            q.clear();
            for (std::size_t a = 0; a < acts.size(); ++a)
                q.push_back({skills::actionValue(nf, s, acts[a], v, r0), static_cast<int>(a)});
            const auto top = std::min<std::size_t>(q.size(), static_cast<std::size_t>(std::max(0, cfg.contenders)));
            std::partial_sort(q.begin(), q.begin() + static_cast<std::ptrdiff_t>(top), q.end());
            for (std::size_t j = 0; j < top; ++j) {
                skills::SimState n = s;
                n.advance(model, acts[static_cast<std::size_t>(q[j].second)].command, rng);
                if (!n.kickable(model)) out.push_back(n);
            }
        }
    });
    std::vector<skills::SimState> states;
    for (auto& v_i : per_start) states.insert(states.end(), v_i.begin(), v_i.end());

    // 3. Labels: MB's expected cycles under the noise, by Monte Carlo.
    std::vector<double> y(states.size());
    parallelFor(states.size(), cfg.threads, [&](std::size_t i) {
        y[i] = meanNoisyMbCycles(model, nf, states[i], cfg.label_rollouts,
                                 ph::Rng::seedFor(cfg.seed ^ 0x1ABE15ULL, i));
    });

    // 4. The refit, warm from the current weights.
    Eigen::MatrixXd X(static_cast<Eigen::Index>(states.size()), 6);
    Eigen::VectorXd Y(static_cast<Eigen::Index>(states.size()));
    for (std::size_t i = 0; i < states.size(); ++i) {
        const auto x = skills::encodeSim(states[i]);
        for (int c = 0; c < 6; ++c) X(static_cast<Eigen::Index>(i), c) = x[static_cast<std::size_t>(c)];
        Y(static_cast<Eigen::Index>(i)) = y[i];
    }
    valuefn::FitOptions fo;
    fo.epochs = cfg.epochs;
    fo.threads = cfg.threads;
    const auto rep = v.fit(X, Y, fo);
    NoisyFinetuneReport r;
    r.states = states.size();
    r.label_mean = states.empty() ? 0.0 : std::accumulate(y.begin(), y.end(), 0.0) / static_cast<double>(y.size());
    r.initial_mse = rep.initial_mse;
    r.final_mse = rep.final_mse;
    return r;
}

}  // namespace rc2d::learn
