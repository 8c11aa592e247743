// SPDX-License-Identifier: MIT
// Golden tests per case class (issue 13): traces captured from rcssserver 19.0.0 by
// scripts/capture_random.py --seed 1000 (tests/data/physics/classes, the first 50 cases of
// each class), replayed through simcheck's library path (trace::replayTrace) with its
// tolerance and print-sensitivity bound. Every quantity of every record must be within it.
#include <gtest/gtest.h>

#include <cstdio>
#include <set>
#include <string>

#include "sim/trace/replay.h"

namespace rc2d::trace {
namespace {

const std::string kDir = std::string(RC2D_TEST_DATA_DIR) + "/physics/classes/";

class GoldenClass : public ::testing::TestWithParam<const char*> {};

TEST_P(GoldenClass, EveryQuantityWithinTolerance) {
    const std::string path = kDir + GetParam() + ".jsonl";
    auto loaded = loadTrace(path);
    ASSERT_TRUE(loaded.ok()) << loaded.message();
    const Trace& t = *loaded;
    auto hs = loadHandshake(handshakePathFor(path));
    ASSERT_TRUE(hs.ok());
    const auto& h = *hs;
    ASSERT_EQ(h.types.size(), 18u);
    const auto model = physics::Model::withTypes(h.server, h.types);
    std::set<std::string> cases;
    std::set<int> types;
    for (const auto& r : t.records) {
        cases.insert(r.case_name);
        types.insert(r.before.player.type);
    }
    const ReplayReport rep = replayTrace(t, model, 7);
    std::printf("class %-15s %3zu cases %4d records %2zu types, referees %s, %d records within print "
                "sensitivity only\n",
                GetParam(), cases.size(), rep.records, types.size(), t.referees ? "on" : "off",
                rep.within_print_sensitivity);
    EXPECT_GE(cases.size(), 50u);
    EXPECT_EQ(types.size(), 18u);
    for (std::size_t i = 0; i < kQuantityCount; ++i) {
        const auto& s = rep.stats[i];
        EXPECT_EQ(s.violations, 0) << quantityName(static_cast<Quantity>(i)) << ": worst error " << s.worst_ratio
                                   << "x the tolerance at line " << s.worst_line;
    }
}

INSTANTIATE_TEST_SUITE_P(Classes, GoldenClass,
                         ::testing::Values("types", "kick", "dash", "turn", "tackle", "catch", "collide_ball",
                                           "collide_player", "post", "clamp", "ball_out", "stamina", "mix"));

}  // namespace
}  // namespace rc2d::trace
