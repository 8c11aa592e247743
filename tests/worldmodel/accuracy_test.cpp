// SPDX-License-Identifier: MIT
// Holds the world model to the accuracy reported in docs/benchmarks.md ("World model"). Short
// pieces of the real-server recording (tests/data/worldmodel/*_rc2dA-7.rec, 400 cycles of
// player 7 per view width, cut with scripts/cut_recording.py) are replayed; their error medians
// and 95th percentiles must stay within 20 % of the figures reported for these pieces
// (reference.json "piece", written by `rc2d wm-accuracy --json`). The replay is deterministic,
// so any change of the world model by more than 20 % either way shows up here and the reported
// figures must be renewed. The pieces' medians are also tied to the full recording's figures
// ("full"): one player's 400 cycles differ from 11 players' 3000 by situation, so that check
// is loose (within a factor 2).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include <nlohmann/json.hpp>

#include "worldmodel/accuracy_replay.h"

namespace {

double percentile(std::vector<double> v, double p) {
    std::sort(v.begin(), v.end());
    const auto k = static_cast<std::size_t>(std::ceil(p * static_cast<double>(v.size())));
    return v[std::min(v.size() - 1, k == 0 ? 0 : k - 1)];
}

class Accuracy : public ::testing::TestWithParam<const char*> {};

TEST_P(Accuracy, PieceStaysWithin20PercentOfTheReportedFigures) {
    const std::string view = GetParam();
    std::ifstream ref_in(RC2D_TEST_DATA_DIR "/worldmodel/reference.json");
    ASSERT_TRUE(ref_in);
    const auto all = nlohmann::json::parse(ref_in);
    const auto& ref = all.at("piece").at(view);
    const auto& full = all.at("full").at(view);
    std::ifstream in(std::string(RC2D_TEST_DATA_DIR "/worldmodel/") + view + "_rc2dA-7.rec");
    ASSERT_TRUE(in);
    const auto r = rc2d::wm::replayAccuracy(in);
    EXPECT_EQ(r.bad_lines, 0) << r.first_bad;
    ASSERT_GE(r.samples.size(), 120u);
    std::vector<double> pos, body, ball, ball_vel;
    for (const auto& s : r.samples) {
        EXPECT_EQ(s.view == rc2d::net::ViewWidth::Narrow ? "narrow"
                  : s.view == rc2d::net::ViewWidth::Wide ? "wide" : "normal", view);
        pos.push_back(s.self_pos_err);
        body.push_back(s.body_err_deg);
        if (s.ball_known) {
            ball.push_back(s.ball_pos_err);
            ball_vel.push_back(s.ball_vel_err);
        }
    }
    auto check = [&](const char* key, const std::vector<double>& v) {
        ASSERT_FALSE(v.empty()) << key;
        const double med = percentile(v, 0.5), p95 = percentile(v, 0.95);
        const double ref_med = ref.at(key).at("median").get<double>();
        const double ref_p95 = ref.at(key).at("p95").get<double>();
        const double full_med = full.at(key).at("median").get<double>();
        std::printf("%-7s %-14s median %.4f (reported %.4f, full %.4f)  p95 %.4f (reported %.4f)\n",
                    view.c_str(), key, med, ref_med, full_med, p95, ref_p95);
        EXPECT_NEAR(med, ref_med, 0.2 * ref_med) << key;
        EXPECT_NEAR(p95, ref_p95, 0.2 * ref_p95) << key;
        EXPECT_LE(med, 2.0 * full_med) << key;
    };
    check("self_pos_m", pos);
    check("body_dir_deg", body);
    check("ball_pos_m", ball);
    check("ball_vel_mpc", ball_vel);
}

INSTANTIATE_TEST_SUITE_P(ViewWidths, Accuracy, ::testing::Values("narrow", "normal", "wide"));

}  // namespace
