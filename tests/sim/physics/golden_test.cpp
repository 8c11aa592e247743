// SPDX-License-Identifier: MIT
// Golden tests: every record of the real-server noise-free traces, replayed through the model
// from its recorded `before` with its recorded command, must give the recorded `after` within
// the print precision of the trace (tolerances and their derivation: trace/replay.cpp
// toleranceFor: 6 significant digits = 5e-6 relative per printed input; chained steps
// inherit that from `before`, so the bound is 1e-5 x the magnitudes involved).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "sim/trace/replay.h"

namespace rc2d::trace {
namespace {

const std::string kDir = std::string(RC2D_TEST_DATA_DIR) + "/physics/";
// Extra captures of this folder (capture/capture_extra.py, see data/README.md).
const std::string kExtraDir = std::string(RC2D_SOURCE_DIR) + "/tests/sim/physics/data/";

physics::Model modelFor(const std::string& trace_path) {
    auto hs = loadHandshake(handshakePathFor(trace_path));
    EXPECT_TRUE(hs.ok());
    const auto& h = *hs;
    EXPECT_EQ(h.types.size(), 18u);
    return physics::Model::withTypes(h.server, h.types);
}

Trace load(const std::string& path) {
    auto t = loadTrace(path);
    if (!t) ADD_FAILURE() << t.error().inFile(path).describe();
    return *t;
}

void printReport(const ReplayReport& rep) {
    for (std::size_t i = 0; i < kQuantityCount; ++i) {
        const auto& s = rep.stats[i];
        std::printf("%-11s max %.3g mean %.3g n %d worst_ratio %.3f (line %d) violations %d\n",
                    std::string(quantityName(static_cast<Quantity>(i))).c_str(), s.max_abs, s.mean(), s.count,
                    s.worst_ratio, s.worst_line, s.violations);
    }
}

void expectWithinPrecision(const std::string& file, std::size_t expected_records,
                           const std::string& dir = kDir) {
    const Trace t = load(dir + file);
    ASSERT_EQ(t.records.size(), expected_records);
    const physics::Model model = modelFor(dir + file);
    const ReplayReport rep = replayTrace(t, model, 7);
    printReport(rep);
    EXPECT_EQ(rep.records, static_cast<int>(expected_records));
    for (std::size_t i = 0; i < kQuantityCount; ++i) {
        const auto& s = rep.stats[i];
        // Ball quantities once per record, player quantities once per player and record.
        EXPECT_GE(s.count, static_cast<int>(expected_records));
        EXPECT_EQ(s.violations, 0) << quantityName(static_cast<Quantity>(i)) << ": worst error "
                                   << s.worst_ratio << "x the tolerance at line " << s.worst_line;
    }
}

TEST(GoldenPhysics, NoiseFreeTraceWithinPrintPrecision) { expectWithinPrecision("noisefree.jsonl", 2904); }

TEST(GoldenPhysics, GoalieCatchTraceWithinPrintPrecision) { expectWithinPrecision("goalie_catch.jsonl", 41); }

// Goal posts (ball head-on, glancing, from inside the goal, starting inside a post, a player
// dashing into a post), bipedal dashes at rest and moving, and kick + bipedal dash in one cycle.
TEST(GoldenPhysics, ExtraPostsAndBipedalTraceWithinPrintPrecision) {
    expectWithinPrecision("extra.jsonl", 87, kExtraDir);
}

// Players running out of the pitch + 5 m box with the referees on: the field clamp.
TEST(GoldenPhysics, ExtraFieldClampTraceWithinPrintPrecision) {
    expectWithinPrecision("extra_referee.jsonl", 12, kExtraDir);
}

// Player-player collisions: a second player (TeamB 1, the right side) standing, dashed into
// head-on and off-centre, both running at each other, overlapping at placement, and a
// three-body case with the ball.
TEST(GoldenPhysics, ExtraTwoPlayerTraceWithinPrintPrecision) {
    expectWithinPrecision("extra_two_players.jsonl", 21, kExtraDir);
}

// The post cases must really bounce, or the test above would prove nothing about posts.
TEST(GoldenPhysics, ExtraTraceReallyHitsThePosts) {
    const Trace t = load(kExtraDir + "extra.jsonl");
    int reversed = 0;
    for (const auto& r : t.records) {
        if (r.scenario != "post") continue;
        const auto& b = r.before;
        const auto& a = r.after;
        if (b.ball.vx * a.ball.vx < 0.0 || b.ball.vy * a.ball.vy < -1e-12 || b.player.vx * a.player.vx < 0.0) {
            ++reversed;
        }
    }
    EXPECT_GE(reversed, 5);
}

}  // namespace
}  // namespace rc2d::trace
