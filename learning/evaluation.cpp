// SPDX-License-Identifier: MIT
#include "learning/evaluation.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <sstream>
#include <thread>

#include "sim/physics/rng.h"

namespace rc2d::learn {

namespace {

double meanOf(const std::vector<double>& v) {
    return v.empty() ? 0.0 : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

double stderrOf(const std::vector<double>& v) {
    if (v.size() < 2) return 0.0;
    const double m = meanOf(v);
    double ss = 0.0;
    for (double x : v) ss += (x - m) * (x - m);
    return std::sqrt(ss / static_cast<double>(v.size() - 1) / static_cast<double>(v.size()));
}

/// The q-quantile (0..1) by the nearest-rank rule on a copy; the median of an even count is
/// the mean of the middle two.
double quantile(std::vector<double> v, double q) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    if (q == 0.5) {
        const std::size_t n = v.size();
        return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    }
    const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())));
    return v[std::min(v.size() - 1, rank == 0 ? 0 : rank - 1)];
}

const char* actionSetName(skills::ActionSet a) {
    return a == skills::ActionSet::Modern ? "modern" : "classic";
}

}  // namespace

physics::Model environmentModel(const EvalSettings& settings) {
    physics::Model m = physics::Model::withDefaultType(settings.server);
    return settings.noise ? m : m.noiseFree();
}

PolicyRun runPolicy(const skills::PolicySpec& spec, const std::vector<Situation>& situations,
                    const EvalSettings& settings) {
    const physics::Model env = environmentModel(settings);
    const physics::Model plan = env.noiseFree();
    const int seeds = settings.noise ? std::max(1, settings.seeds) : 1;
    const std::size_t n = situations.size();
    const std::size_t jobs = n * static_cast<std::size_t>(seeds);

    PolicyRun run;
    run.policy = spec.str();
    for (const auto& s : situations) run.ids.push_back(s.id);
    run.cycles.assign(static_cast<std::size_t>(seeds), std::vector<int>(n, 0));
    run.success.assign(static_cast<std::size_t>(seeds), std::vector<bool>(n, false));
    std::vector<EpisodeTrace> traces(jobs);

    // Make one policy first on this thread so a bad spec throws here, not in a worker.
    auto first = skills::makeInterceptPolicy(spec);
    EpisodeOptions opt;
    opt.action_set = settings.action_set;
    opt.time_decisions = settings.time_decisions;
    std::atomic<std::size_t> next{0};
    auto worker = [&](std::unique_ptr<skills::InterceptPolicy> policy) {
        for (std::size_t job = next++; job < jobs; job = next++) {
            const std::size_t seed = job / n;
            const Situation& s = situations[job % n];
            physics::Rng rng(physics::Rng::seedFor(seed, static_cast<std::uint64_t>(s.id)));
            traces[job] = runEpisode(*policy, s, env, plan, rng, opt);
        }
    };
    const int threads = std::max(1, settings.threads);
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(worker, skills::makeInterceptPolicy(spec));
    worker(std::move(first));
    for (auto& th : pool) th.join();

    for (std::size_t job = 0; job < jobs; ++job) {
        const std::size_t seed = job / n, i = job % n;
        run.cycles[seed][i] = traces[job].result.cycles;
        run.success[seed][i] = traces[job].result.success;
        run.action_violations += traces[job].action_violations;
        run.decision_us.insert(run.decision_us.end(), traces[job].decision_us.begin(),
                               traces[job].decision_us.end());
    }
    return run;
}

std::vector<double> perSituationCycles(const PolicyRun& run) {
    const std::size_t n = run.ids.size();
    std::vector<double> out(n, 0.0);
    for (const auto& seed : run.cycles)
        for (std::size_t i = 0; i < n; ++i) out[i] += seed[i];
    for (double& v : out) v /= static_cast<double>(std::max<std::size_t>(1, run.cycles.size()));
    return out;
}

EvalSummary summarize(const PolicyRun& run, const PolicyRun* mb, const EvalSettings& settings) {
    EvalSummary s;
    s.policy = run.policy;
    s.action_set = actionSetName(settings.action_set);
    s.noise = settings.noise;
    s.n = static_cast<int>(run.ids.size());
    s.seeds = static_cast<int>(run.cycles.size());
    const std::vector<double> c = perSituationCycles(run);
    s.mean = meanOf(c);
    s.stderr_ = stderrOf(c);
    s.median = quantile(c, 0.5);
    for (std::size_t k = 0; k < run.cycles.size(); ++k) {
        std::vector<double> one(run.cycles[k].begin(), run.cycles[k].end());
        s.seed_means.push_back(meanOf(one));
        for (bool ok : run.success[k]) s.failures += ok ? 0 : 1;
    }
    s.seed_stderr = stderrOf(s.seed_means);
    if (mb != nullptr && mb->ids == run.ids) {
        const std::vector<double> m = perSituationCycles(*mb);
        std::vector<double> diff(c.size());
        int faster = 0, equal = 0, slower = 0;
        for (std::size_t i = 0; i < c.size(); ++i) {
            diff[i] = c[i] - m[i];
            if (diff[i] < 0) ++faster; else if (diff[i] > 0) ++slower; else ++equal;
        }
        const double nn = std::max<double>(1.0, static_cast<double>(c.size()));
        s.has_vs_mb = true;
        s.vs_mb_mean_diff = meanOf(diff);
        s.vs_mb_stderr = stderrOf(diff);
        s.vs_mb_faster = faster / nn;
        s.vs_mb_equal = equal / nn;
        s.vs_mb_slower = slower / nn;
    }
    s.decisions = run.decision_us.size();
    s.decision_us_median = quantile(run.decision_us, 0.5);
    s.decision_us_p99 = quantile(run.decision_us, 0.99);
    s.action_violations = run.action_violations;
    return s;
}

nlohmann::ordered_json summaryToJson(const EvalSummary& s) {
    nlohmann::ordered_json j;
    j["policy"] = s.policy;
    j["action_set"] = s.action_set;
    j["noise"] = s.noise ? "on" : "off";
    j["n"] = s.n;
    j["seeds"] = s.seeds;
    j["mean"] = s.mean;
    j["stderr"] = s.stderr_;
    j["median"] = s.median;
    j["failures"] = s.failures;
    j["seed_means"] = s.seed_means;
    j["seed_stderr"] = s.seed_stderr;
    if (s.has_vs_mb) {
        j["vs_mb_mean_diff"] = s.vs_mb_mean_diff;
        j["vs_mb_stderr"] = s.vs_mb_stderr;
        j["vs_mb_faster"] = s.vs_mb_faster;
        j["vs_mb_equal"] = s.vs_mb_equal;
        j["vs_mb_slower"] = s.vs_mb_slower;
    }
    j["decision_us_median"] = s.decision_us_median;
    j["decision_us_p99"] = s.decision_us_p99;
    j["decisions"] = s.decisions;
    j["action_violations"] = s.action_violations;
    return j;
}

std::string formatTable(const std::vector<EvalSummary>& rows) {
    std::ostringstream out;
    char line[256];
    std::snprintf(line, sizeof line, "%-14s %7s %6s %7s %6s %5s %15s %17s %9s %9s\n", "policy",
                  "mean", "stderr", "seed-se", "median", "fail", "vs mb (+-se)",
                  "fast/eq/slow %", "us med", "us p99");
    out << line;
    for (const auto& r : rows) {
        char vs[32] = "-", share[32] = "-";
        if (r.has_vs_mb) {
            std::snprintf(vs, sizeof vs, "%+.3f (%.3f)", r.vs_mb_mean_diff, r.vs_mb_stderr);
            std::snprintf(share, sizeof share, "%.1f/%.1f/%.1f", 100 * r.vs_mb_faster,
                          100 * r.vs_mb_equal, 100 * r.vs_mb_slower);
        }
        char seed_se[16] = "-";
        if (r.seeds > 1) std::snprintf(seed_se, sizeof seed_se, "%.3f", r.seed_stderr);
        std::snprintf(line, sizeof line,
                      "%-14s %7.3f %6.3f %7s %6.1f %5d %15s %17s %9.1f %9.1f\n",
                      r.policy.c_str(), r.mean, r.stderr_, seed_se, r.median, r.failures, vs,
                      share, r.decision_us_median, r.decision_us_p99);
        out << line;
    }
    return out.str();
}

std::string perSituationJsonl(const PolicyRun& run) {
    std::ostringstream out;
    const std::vector<double> c = perSituationCycles(run);
    for (std::size_t i = 0; i < run.ids.size(); ++i) {
        nlohmann::ordered_json j;
        j["id"] = run.ids[i];
        j["policy"] = run.policy;
        j["cycles"] = c[i];
        bool ok = true;
        std::vector<int> per_seed;
        for (std::size_t k = 0; k < run.cycles.size(); ++k) {
            per_seed.push_back(run.cycles[k][i]);
            ok = ok && run.success[k][i];
        }
        j["success"] = ok;
        j["cycles_per_seed"] = per_seed;
        out << j.dump() << '\n';
    }
    return out.str();
}

}  // namespace rc2d::learn
