// SPDX-License-Identifier: MIT
// The oracle's defining property: on every situation it is never slower than any other
// policy (noise-free, both action sets). 300 situations of a fresh seed in the default run;
// the canonical 1000 in oracle_bound_slow.cpp.
#include <gtest/gtest.h>

#include "learning/evaluation.h"
#include "learning/situations.h"

namespace rc2d::learn {
namespace {

void expectOracleBound(const std::vector<Situation>& set, skills::ActionSet action_set) {
    EvalSettings settings;
    settings.action_set = action_set;
    settings.time_decisions = false;
    const PolicyRun oracle = runPolicy({"oracle", {}}, set, settings);
    int strictly_better_somewhere = 0;
    for (const auto& spec : skills::defaultComparisonSpecs()) {
        const PolicyRun other = runPolicy(spec, set, settings);
        int better = 0;
        for (std::size_t i = 0; i < set.size(); ++i) {
            ASSERT_LE(oracle.cycles[0][i], other.cycles[0][i])
                << spec.str() << " situation " << set[i].id;
            better += oracle.cycles[0][i] < other.cycles[0][i];
        }
        strictly_better_somewhere += better > 0;
    }
    // Not a tautology: the oracle's own search finds faster sequences than each seed.
    EXPECT_EQ(strictly_better_somewhere,
              static_cast<int>(skills::defaultComparisonSpecs().size()));
}

TEST(OracleBound, NeverSlowerClassic) {
    expectOracleBound(generateSituations(300, 2024, params::ServerParams::v19Defaults()),
                      skills::ActionSet::Classic);
}

TEST(OracleBound, NeverSlowerModern) {
    expectOracleBound(generateSituations(300, 2024, params::ServerParams::v19Defaults()),
                      skills::ActionSet::Modern);
}

TEST(OracleBound, SearchWithoutSeedsIsNotWorseThanMbOnMostSituations) {
    // The discretised family alone (no seed trajectories) already matches or beats mb almost
    // everywhere: the search itself, not only the seeds, carries the oracle.
    EvalSettings settings;
    settings.time_decisions = false;
    const auto set = generateSituations(200, 77, params::ServerParams::v19Defaults());
    const PolicyRun family = runPolicy({"oracle", {{"seeds", "none"}}}, set, settings);
    const PolicyRun mb = runPolicy({"mb", {}}, set, settings);
    const EvalSummary s = summarize(family, &mb, settings);
    EXPECT_LT(s.vs_mb_mean_diff, 0.0);
    EXPECT_LT(s.vs_mb_slower, 0.03);
}

}  // namespace
}  // namespace rc2d::learn
