// SPDX-License-Identifier: MIT
// Same input, same output: the evaluation's cycles do not depend on the thread count or on
// the run, with and without noise.
#include <gtest/gtest.h>

#include "learning/evaluation.h"
#include "learning/situations.h"

namespace rc2d::learn {
namespace {

TEST(EvaluationDeterminism, ThreadsAndRepeatsGiveIdenticalResults) {
    const auto set = generateSituations(60, 31, params::ServerParams::v19Defaults());
    for (bool noise : {false, true}) {
        for (const char* policy : {"mb", "omni", "oracle"}) {
            EvalSettings s1;
            s1.noise = noise;
            s1.seeds = 2;
            s1.threads = 1;
            s1.time_decisions = false;
            EvalSettings s2 = s1;
            s2.threads = 2;
            const PolicyRun a = runPolicy(skills::parsePolicySpec(policy), set, s1);
            const PolicyRun b = runPolicy(skills::parsePolicySpec(policy), set, s2);
            const PolicyRun c = runPolicy(skills::parsePolicySpec(policy), set, s2);
            EXPECT_EQ(a.cycles, b.cycles) << policy << " noise " << noise;
            EXPECT_EQ(b.cycles, c.cycles) << policy << " noise " << noise;
            EXPECT_EQ(perSituationJsonl(a), perSituationJsonl(c));
            EXPECT_EQ(a.cycles.size(), noise ? 2u : 1u);
        }
    }
}

TEST(EvaluationDeterminism, NoiseChangesOutcomesAndSeedsDiffer) {
    // Guards against a harness that silently ignores --noise or reuses one seed.
    const auto set = generateSituations(100, 32, params::ServerParams::v19Defaults());
    EvalSettings off;
    off.time_decisions = false;
    EvalSettings on = off;
    on.noise = true;
    on.seeds = 2;
    const PolicyRun a = runPolicy({"mb", {}}, set, off);
    const PolicyRun b = runPolicy({"mb", {}}, set, on);
    EXPECT_NE(a.cycles[0], b.cycles[0]);
    EXPECT_NE(b.cycles[0], b.cycles[1]);
}

}  // namespace
}  // namespace rc2d::learn
