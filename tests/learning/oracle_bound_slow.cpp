// SPDX-License-Identifier: MIT
// The oracle bound on the canonical 1000-situation set, both action sets (label slow).
#include <gtest/gtest.h>

#include "learning/evaluation.h"
#include "learning/situations.h"

namespace rc2d::learn {
namespace {

TEST(OracleBoundCanonical, NeverSlowerOnTheCanonicalSet) {
    const auto read =
        readSituations(std::string(RC2D_SOURCE_DIR) + "/config/benchmark/intercept_1000.jsonl");
    ASSERT_TRUE(read.ok()) << read.error().describe();
    const SituationSet& set = *read;
    for (auto action_set : {skills::ActionSet::Classic, skills::ActionSet::Modern}) {
        EvalSettings settings;
        settings.action_set = action_set;
        settings.time_decisions = false;
        const PolicyRun oracle = runPolicy({"oracle", {}}, set.situations, settings);
        for (const auto& spec : skills::defaultComparisonSpecs()) {
            const PolicyRun other = runPolicy(spec, set.situations, settings);
            for (std::size_t i = 0; i < set.situations.size(); ++i)
                ASSERT_LE(oracle.cycles[0][i], other.cycles[0][i])
                    << spec.str() << " situation " << set.situations[i].id;
        }
    }
}

}  // namespace
}  // namespace rc2d::learn
