// SPDX-License-Identifier: MIT
// Skill regression over the cut-down real match: the shipped intercept policies must not get
// slower on its recorded situations than the figures measured when this test was written
// (docs/results.md "Replay"), the replay is deterministic, and the report layout is stable.
#include <gtest/gtest.h>

#include <regex>
#include <sstream>
#include <string>

#include "replay/skill_report.h"

namespace rc2d::replay {
namespace {

const std::string kDir = std::string(RC2D_TEST_DATA_DIR) + "/replay/";

class SkillReplayTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        GameLog g_value;
        auto g = readGameLog(kDir + "match_880_1110.rcg.gz", g_value);
        ASSERT_TRUE(g.ok());
        game_ = new GameLog(std::move(g_value));
        situations_ = new std::vector<LooseBallSituation>(extractSituations(*game_));
    }
    /// mb with the default options, computed on first use (ctest runs each test alone).
    static const std::vector<SituationResult>& mb() {
        if (mb_ == nullptr) mb_ = new std::vector<SituationResult>(run("mb"));
        return *mb_;
    }
    static void TearDownTestSuite() {
        delete game_;
        delete situations_;
        delete mb_;
    }
    static std::vector<SituationResult> run(const std::string& policy,
                                            skills::ActionSet set = skills::ActionSet::Classic) {
        SkillReplayOptions o;
        o.policy = policy;
        o.action_set = set;
        return replaySkill(*game_, *situations_, modelFromLog(*game_), o);
    }
    static GameLog* game_;
    static std::vector<LooseBallSituation>* situations_;
    static std::vector<SituationResult>* mb_;  ///< mb with the default options, run once
};
GameLog* SkillReplayTest::game_ = nullptr;
std::vector<LooseBallSituation>* SkillReplayTest::situations_ = nullptr;
std::vector<SituationResult>* SkillReplayTest::mb_ = nullptr;

// Figures measured with `rc2d replay tests/data/replay/match_880_1110.rcg.gz --skill intercept
// --policy NAME [--action-set modern]` (noisy environment, seed 1, at most 50 cycles) when this
// test was written (2026-12-12, build of commit c133c3b). mb uses the classic action set, omni
// the modern one it is made for.
// A policy may get faster; it must not get slower than these plus a rounding margin.
struct Recorded {
    const char* policy;
    skills::ActionSet set;
    double reacher_mean;  ///< "all" row, policy column
    double best_l;        ///< team best, left
    double best_r;        ///< team best, right
};
constexpr Recorded kRecorded[] = {
    {"mb", skills::ActionSet::Classic, 5.111, 4.370, 9.000},
    {"omni", skills::ActionSet::Modern, 5.259, 4.333, 9.296},
};
constexpr double kMargin = 0.01;

TEST_F(SkillReplayTest, ShippedPoliciesAreNoSlowerThanRecorded) {
    for (const auto& rec : kRecorded) {
        SCOPED_TRACE(rec.policy);
        const auto results = std::string(rec.policy) == "mb" ? mb() : run(rec.policy, rec.set);
        const SkillSummary sum = summarizeSkill(*situations_, results);
        ASSERT_EQ(sum.all.n, 27);  // every reached situation has its first reacher replayed
        EXPECT_LE(sum.all.policy_mean, rec.reacher_mean + kMargin);
        ASSERT_EQ(sum.team_best.size(), 2u);
        EXPECT_LE(sum.team_best[0].best_mean, rec.best_l + kMargin);
        EXPECT_LE(sum.team_best[1].best_mean, rec.best_r + kMargin);
        // The recorded side of the comparison is the match itself.
        EXPECT_NEAR(sum.all.recorded_mean, 4.0, 1e-9);
    }
}

TEST_F(SkillReplayTest, ResultsDoNotDependOnThreads) {
    // mb() ran on the default 2 threads; one thread must give the same episodes.
    SkillReplayOptions o;
    o.policy = "mb";
    o.threads = 1;
    const auto one = replaySkill(*game_, *situations_, modelFromLog(*game_), o);
    ASSERT_EQ(one.size(), mb().size());
    for (std::size_t i = 0; i < one.size(); ++i) {
        ASSERT_EQ(one[i].attempts.size(), mb()[i].attempts.size());
        for (std::size_t k = 0; k < one[i].attempts.size(); ++k) {
            EXPECT_EQ(one[i].attempts[k].cycles, mb()[i].attempts[k].cycles);
        }
    }
}

TEST_F(SkillReplayTest, PruningKeepsTheTeamBestExact) {
    // Branch and bound must not change the team best: replaying everybody to the limit gives
    // the same best per team (on every third situation, to keep the test short).
    std::vector<LooseBallSituation> some;
    for (std::size_t i = 0; i < situations_->size(); i += 3) some.push_back((*situations_)[i]);
    SkillReplayOptions o;
    o.policy = "mb";
    const auto pruned = replaySkill(*game_, some, modelFromLog(*game_), o);
    o.prune = false;
    const auto full = replaySkill(*game_, some, modelFromLog(*game_), o);
    int skipped = 0;
    for (std::size_t i = 0; i < some.size(); ++i) {
        skipped += pruned[i].skipped;
        EXPECT_EQ(full[i].skipped, 0);
        EXPECT_EQ(full[i].attempts.size(), 22u);
        for (int k = 0; k < 2; ++k) {
            ASSERT_TRUE(pruned[i].best[k] && full[i].best[k]);
            EXPECT_EQ(pruned[i].best[k]->cycles, full[i].best[k]->cycles) << "situation " << i;
        }
        ASSERT_TRUE(full[i].reacher.has_value() == pruned[i].reacher.has_value());
        if (full[i].reacher) {
            EXPECT_EQ(full[i].reacher->cycles, pruned[i].reacher->cycles);
        }
    }
    EXPECT_GT(skipped, 0);
}

TEST_F(SkillReplayTest, ReportLayoutIsStable) {
    SkillReplayOptions o;
    o.policy = "mb";
    const auto& results = mb();
    std::ostringstream os;
    ReportSource src;
    src.rcg_path = "match.rcg.gz";
    writeReportHeader(os, *game_, src, *situations_);
    writeSkillSection(os, *game_, *situations_, results, o, 1.0);
    std::istringstream in(os.str());
    std::vector<std::string> lines;
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    ASSERT_GT(lines.size(), 40u);
    EXPECT_EQ(lines[0], "# rc2d replay report, format 1");
    EXPECT_EQ(lines[1], "match       match.rcg.gz");
    EXPECT_EQ(lines[2],
              "game log    version 6, 341 frames (time 880..1110), HELIOS_A (l) 1 - 0 HELIOS_B (r)");
    EXPECT_EQ(lines[3], "text log    none");
    EXPECT_EQ(lines[4].rfind("situations  28 loose-ball phases in play_on (27 reached, 1 ended", 0),
              0u);
    const auto at = [&](const std::string& heading) {
        for (std::size_t i = 0; i < lines.size(); ++i) {
            if (lines[i] == heading) return i;
        }
        ADD_FAILURE() << "missing " << heading;
        return std::size_t{0};
    };
    EXPECT_EQ(lines[at("## skill intercept, policy mb") + 1].rfind("settings    action set classic", 0), 0u);
    const std::size_t ps = at("### per situation");
    ASSERT_GE(lines.size(), ps + 2 + situations_->size());
    EXPECT_EQ(lines[ps + 1],
              "  id  time kind          first cycles type  ball_x  ball_y  speed    ours  best_l  best_r");
    const std::regex row(R"(^ +\d+ +\d+ (dribble|pass|interception|free|unreached) +(-|[lr]\d+) +(-|\d+) +(-|\d+) +-?\d+\.\d\d +-?\d+\.\d\d +\d+\.\d\d +(-|\d+) +(-|\d+:\d+) +(-|\d+:\d+)$)");
    for (std::size_t i = 0; i < situations_->size(); ++i) {
        EXPECT_TRUE(std::regex_match(lines[ps + 2 + i], row)) << lines[ps + 2 + i];
    }
    const std::size_t pt = at("### per team: the recorded first reacher vs our policy from the "
                              "same player's start state");
    EXPECT_EQ(lines[pt + 1], "team         n  recorded    policy      diff      se  faster   equal  slower  failed");
    EXPECT_EQ(lines[pt + 2].substr(0, 2), "l ");
    EXPECT_EQ(lines[pt + 4].substr(0, 4), "all ");
    const std::size_t pty = at("### per player type (of the first reacher)");
    EXPECT_EQ(lines[pty + 1], "type         n  recorded    policy      diff      se  faster   equal  slower  failed");
    const std::size_t tb = at("### team best: the team's fastest player under our policy vs the "
                              "recorded first reach");
    EXPECT_EQ(lines[tb + 1], "team         n      best  recorded  no later");
}

}  // namespace
}  // namespace rc2d::replay
