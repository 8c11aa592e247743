// SPDX-License-Identifier: MIT
// Decision time of each intercept policy, single thread: decide() on the start states of the
// canonical situation set (the first decision of an episode, where the oracle plans), and a
// whole noise-free episode per iteration. Figures go to docs/benchmarks.md ("Intercept").
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "learning/episode_runner.h"
#include "learning/evaluation.h"
#include "learning/situations.h"
#include "skills/intercept/intercept_factory.h"

namespace {

namespace learn = rc2d::learn;
namespace skills = rc2d::skills;

const std::vector<learn::Situation>& situations() {
    static const std::vector<learn::Situation> set = [] {
        // The repository root from the build (ccache's base_dir makes __FILE__ relative).
        const auto root = std::filesystem::path(RC2D_SOURCE_DIR);
        auto s = learn::readSituations((root / "config/benchmark/intercept_1000.jsonl").string());
        return s ? s->situations
                      : learn::generateSituations(1000, 1, rc2d::params::ServerParams::v19Defaults());
    }();
    return set;
}

void firstDecision(benchmark::State& state, const std::string& spec, skills::ActionSet set) {
    const auto model = learn::environmentModel(learn::EvalSettings{});
    auto policy = skills::makeInterceptPolicy(skills::parsePolicySpec(spec));
    const auto& sits = situations();
    std::size_t i = 0;
    for (auto _ : state) {
        const auto& s = sits[i++ % sits.size()];
        policy->reset();
        skills::InterceptContext ctx{&model, learn::playerStateOf(s, model), learn::ballStateOf(s),
                                     set};
        benchmark::DoNotOptimize(policy->decide(ctx));
    }
}

void wholeEpisode(benchmark::State& state, const std::string& spec, skills::ActionSet set) {
    const auto model = learn::environmentModel(learn::EvalSettings{});
    auto policy = skills::makeInterceptPolicy(skills::parsePolicySpec(spec));
    const auto& sits = situations();
    std::size_t i = 0;
    long cycles = 0;
    learn::EpisodeOptions opt;
    opt.action_set = set;
    for (auto _ : state) {
        rc2d::physics::Rng rng(0);
        const auto t = learn::runEpisode(*policy, sits[i++ % sits.size()], model, model, rng, opt);
        cycles += t.result.cycles;
    }
    state.counters["us_per_cycle"] = benchmark::Counter(
        static_cast<double>(cycles), benchmark::Counter::kIsRate | benchmark::Counter::kInvert,
        benchmark::Counter::kIs1000);
}

const bool kRegistered = [] {
    for (const char* p : {"mb", "mb:eps_deg=5", "cmu", "newton", "omni", "oracle"}) {
        for (auto set : {skills::ActionSet::Classic, skills::ActionSet::Modern}) {
            const std::string suffix = set == skills::ActionSet::Modern ? "/modern" : "/classic";
            benchmark::RegisterBenchmark(("FirstDecision/" + std::string(p) + suffix).c_str(),
                                         firstDecision, std::string(p), set)
                ->Unit(benchmark::kMicrosecond);
            benchmark::RegisterBenchmark(("Episode/" + std::string(p) + suffix).c_str(),
                                         wholeEpisode, std::string(p), set)
                ->Unit(benchmark::kMicrosecond);
        }
    }
    return true;
}();

}  // namespace

BENCHMARK_MAIN();
