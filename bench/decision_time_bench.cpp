// SPDX-License-Identifier: MIT
// Per-decision CPU time of one intercept policy over whole episodes, single thread, with the
// median, p99 and maximum: what `rc2d eval` times in wall-clock (steady_clock) on a loaded box,
// here in the calling thread's CPU time (CLOCK_THREAD_CPUTIME_ID), so a preemption by another
// process does not count. Episodes run exactly as in rc2d eval (learn::runEpisode's loop:
// plan model noise-free, the environment's model as InterceptContext::world).
//   bench_decision_time POLICY [noise: off|on] [action set: classic|modern] [situations] [seeds]
// Figures go to docs/benchmarks.md ("Noisy ... decision time").
#include <time.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "learning/evaluation.h"
#include "learning/situations.h"
#include "sim/physics/formulas.h"
#include "sim/physics/step.h"
#include "skills/intercept/intercept_env.h"
#include "skills/intercept/intercept_factory.h"

namespace {

namespace learn = rc2d::learn;
namespace ph = rc2d::physics;
namespace skills = rc2d::skills;

double threadCpuUs() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) * 1e6 + static_cast<double>(t.tv_nsec) * 1e-3;
}

double quantile(std::vector<double> v, double q) {
    std::sort(v.begin(), v.end());
    const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())));
    return v[std::min(v.size() - 1, rank == 0 ? 0 : rank - 1)];
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: bench_decision_time POLICY [off|on] [classic|modern] [situations] [seeds]\n");
        return 2;
    }
    const std::string spec = argv[1];
    learn::EvalSettings settings;
    settings.noise = argc > 2 && std::string(argv[2]) == "on";
    const auto set = argc > 3 && std::string(argv[3]) == "modern" ? skills::ActionSet::Modern
                                                                  : skills::ActionSet::Classic;
    const int limit = argc > 4 ? std::atoi(argv[4]) : 1000;
    const int seeds = argc > 5 ? std::atoi(argv[5]) : 1;
    const auto path = std::filesystem::path(RC2D_SOURCE_DIR) / "config/benchmark/intercept_1000.jsonl";
    const auto sits = learn::readSituations(path.string());
    if (!sits) {
        std::fprintf(stderr, "bench_decision_time: %s\n", sits.error().describe().c_str());
        return 2;
    }
    const ph::Model env = learn::environmentModel(settings);
    const ph::Model plan = env.noiseFree();
    auto policy = skills::makeInterceptPolicy(skills::parsePolicySpec(spec));
    std::vector<double> cpu, wall;
    long cycles = 0;
    const int n = std::min<int>(limit, static_cast<int>(sits->situations.size()));
    for (int seed = 0; seed < seeds; ++seed) {
        for (int i = 0; i < n; ++i) {
            const auto& s = sits->situations[static_cast<std::size_t>(i)];
            ph::Rng rng(ph::Rng::seedFor(static_cast<std::uint64_t>(seed), static_cast<std::uint64_t>(s.id)));
            skills::InterceptEnv episode(env, rng);
            episode.reset(s);
            policy->reset();
            while (!episode.done()) {
                const auto& st = episode.state();
                const double c0 = threadCpuUs();
                const auto w0 = std::chrono::steady_clock::now();
                const auto d = skills::decideIntercept(*policy, plan, st.self, st.ball, set, nullptr, &env);
                const auto w1 = std::chrono::steady_clock::now();
                cpu.push_back(threadCpuUs() - c0);
                wall.push_back(std::chrono::duration<double, std::micro>(w1 - w0).count());
                episode.step(d.command);
                ++cycles;
            }
        }
    }
    std::printf("%s noise %s %s, %d situations x %d seeds, %ld decisions: cpu us median %.1f p99 %.1f max %.1f; wall us median %.1f p99 %.1f\n",
                spec.c_str(), settings.noise ? "on" : "off", set == skills::ActionSet::Modern ? "modern" : "classic",
                n, seeds, cycles, quantile(cpu, 0.5), quantile(cpu, 0.99), quantile(cpu, 1.0),
                quantile(wall, 0.5), quantile(wall, 0.99));
    return 0;
}
