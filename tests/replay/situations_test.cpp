// SPDX-License-Identifier: MIT
// Loose-ball extraction on the cut-down real match, checked frame by frame against the
// definition (play_on, nobody within their type's kickable area, ball moving at the start).
#include <gtest/gtest.h>

#include <string>

#include "replay/situations.h"

namespace rc2d::replay {
namespace {

const std::string kDir = std::string(RC2D_TEST_DATA_DIR) + "/replay/";

bool anyoneKickable(const GameLog& log, const Frame& f) {
    for (const auto& p : f.players) {
        if ((p.pos - f.ball.pos).norm() <= kickableArea(log, p.type)) return true;
    }
    return false;
}

class SituationsTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        GameLog r_value;
        auto r = readGameLog(kDir + "match_880_1110.rcg.gz", r_value);
        ASSERT_TRUE(r.ok());
        log_ = new GameLog(std::move(r_value));
    }
    static void TearDownTestSuite() { delete log_; }
    static GameLog* log_;
};
GameLog* SituationsTest::log_ = nullptr;

TEST_F(SituationsTest, KickableAreaFollowsThePlayerType) {
    // Type 0: 0.3 + 0.7 + 0.085; heterogeneous types use their own size and margin.
    EXPECT_DOUBLE_EQ(kickableArea(*log_, 0), 1.085);
    const auto& t5 = log_->types[5];
    EXPECT_DOUBLE_EQ(kickableArea(*log_, 5), t5.player_size + t5.kickable_margin + 0.085);
}

TEST_F(SituationsTest, EveryPhaseMatchesTheDefinition) {
    const auto sits = extractSituations(*log_);
    ASSERT_GT(sits.size(), 20u);
    for (const auto& s : sits) {
        SCOPED_TRACE("situation " + std::to_string(s.id) + " at " + std::to_string(s.start_time));
        const auto& fs = log_->frames;
        ASSERT_LT(s.start_frame, s.end_frame);
        EXPECT_GE(s.start.ball.vel.norm(), 0.1);
        // Before the phase someone could kick, or the mode was not play_on.
        ASSERT_GT(s.start_frame, 0u);
        const Frame& before = fs[s.start_frame - 1];
        EXPECT_TRUE(before.mode != PlayMode::PlayOn || anyoneKickable(*log_, before));
        for (std::size_t i = s.start_frame; i < s.end_frame; ++i) {
            EXPECT_EQ(fs[i].mode, PlayMode::PlayOn);
            EXPECT_FALSE(anyoneKickable(*log_, fs[i]));
        }
        EXPECT_EQ(s.cycles, s.end_time - s.start_time);
        EXPECT_EQ(s.start.time, s.start_time);
        EXPECT_EQ(s.start.players.size(), 22u);
        if (s.end == PhaseEnd::Reached) {
            ASSERT_TRUE(s.first.has_value());
            const PlayerFrame* p = fs[s.end_frame].find(s.first->side, s.first->unum);
            ASSERT_NE(p, nullptr);
            EXPECT_LE((p->pos - fs[s.end_frame].ball.pos).norm(), kickableArea(*log_, p->type));
            // first is the closest of the reachers
            for (const auto& id : s.reachers) {
                const PlayerFrame* q = fs[s.end_frame].find(id.side, id.unum);
                EXPECT_GE((q->pos - fs[s.end_frame].ball.pos).norm(),
                          (p->pos - fs[s.end_frame].ball.pos).norm());
            }
        } else {
            EXPECT_EQ(s.end, PhaseEnd::ModeChange);
            EXPECT_NE(fs[s.end_frame].mode, PlayMode::PlayOn);
        }
    }
}

TEST_F(SituationsTest, NoPhaseIsMissed) {
    const auto sits = extractSituations(*log_);
    std::size_t k = 0;
    const auto& fs = log_->frames;
    for (std::size_t i = 1; i < fs.size(); ++i) {
        const bool loose = fs[i].mode == PlayMode::PlayOn && !anyoneKickable(*log_, fs[i]);
        const bool was_loose =
            fs[i - 1].mode == PlayMode::PlayOn && !anyoneKickable(*log_, fs[i - 1]);
        if (loose && !was_loose && fs[i].ball.vel.norm() >= 0.1) {
            ASSERT_LT(k, sits.size());
            EXPECT_EQ(sits[k].start_frame, i);
            ++k;
        }
    }
    EXPECT_EQ(k, sits.size());
}

TEST_F(SituationsTest, TheGoalEndsAPhaseByModeChange) {
    // The ball crosses the goal line at 923 (goal_l) with nobody near it.
    const auto sits = extractSituations(*log_);
    bool found = false;
    for (const auto& s : sits) {
        if (s.end_time == 923) {
            found = true;
            EXPECT_EQ(s.end, PhaseEnd::ModeChange);
            EXPECT_EQ(s.end_mode, PlayMode::AfterGoalL);
            ASSERT_TRUE(s.last_kicker.has_value());
            EXPECT_EQ(s.last_kicker->side, physics::Side::Left);
        }
    }
    EXPECT_TRUE(found);
}

}  // namespace
}  // namespace rc2d::replay
