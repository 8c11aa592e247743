// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "learning/situations.h"

namespace rc2d::learn {
namespace {

const params::ServerParams kSp = params::ServerParams::v19Defaults();

bool sameSituation(const Situation& a, const Situation& b) {
    return a.id == b.id && a.ball_x == b.ball_x && a.ball_y == b.ball_y && a.ball_vx == b.ball_vx &&
           a.ball_vy == b.ball_vy && a.player_x == b.player_x && a.player_y == b.player_y &&
           a.player_vx == b.player_vx && a.player_vy == b.player_vy &&
           a.player_body_dir == b.player_body_dir && a.player_type == b.player_type &&
           a.stamina == b.stamina && a.effort == b.effort && a.recovery == b.recovery;
}

TEST(Situations, GenerationFollowsTheCanonicalDistribution) {
    const auto set = generateSituations(2000, 42, kSp);
    ASSERT_EQ(set.size(), 2000u);
    double max_pv = 0, min_bd = 1e9, max_bd = 0, max_bv = 0;
    for (std::size_t i = 0; i < set.size(); ++i) {
        const Situation& s = set[i];
        EXPECT_EQ(s.id, static_cast<std::int64_t>(i));
        EXPECT_EQ(s.player_x, 0.0);
        EXPECT_EQ(s.player_y, 0.0);
        EXPECT_GT(s.player_body_dir, -180.0);
        EXPECT_LE(s.player_body_dir, 180.0);
        max_pv = std::max(max_pv, std::hypot(s.player_vx, s.player_vy));
        const double bd = std::hypot(s.ball_x, s.ball_y);
        min_bd = std::min(min_bd, bd);
        max_bd = std::max(max_bd, bd);
        max_bv = std::max(max_bv, std::hypot(s.ball_vx, s.ball_vy));
        // The rejection rule, checked independently: the noise-free ball stays on the pitch.
        double x = s.ball_x, y = s.ball_y, vx = s.ball_vx, vy = s.ball_vy;
        for (int c = 0; c < 60; ++c) {
            x += vx;
            y += vy;
            vx *= 0.94;
            vy *= 0.94;
            ASSERT_LE(std::abs(x), 52.5) << s.id;
            ASSERT_LE(std::abs(y), 34.0) << s.id;
        }
        EXPECT_EQ(s.stamina, 8000.0);
        EXPECT_EQ(s.player_type, 0);
    }
    // Rounding to 6 decimals may push a value by 1e-6 past a bound.
    EXPECT_LE(max_pv, 0.6 + 2e-6);
    EXPECT_GT(max_pv, 0.55);
    EXPECT_GE(min_bd, 3.0 - 2e-6);
    EXPECT_LE(max_bd, 20.0 + 2e-6);
    EXPECT_LE(max_bv, 3.0 + 2e-6);
    EXPECT_GT(max_bv, 2.5);
}

TEST(Situations, SameSeedSameSetOtherSeedOtherSet) {
    const auto a = generateSituations(50, 9, kSp), b = generateSituations(50, 9, kSp);
    const auto c = generateSituations(50, 10, kSp);
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(sameSituation(a[i], b[i]));
    EXPECT_FALSE(sameSituation(a[0], c[0]));
}

TEST(Situations, JsonLinesRoundTripIsExact) {
    auto set = generateSituations(100, 5, kSp);
    set[3].player_type = 4;
    set[3].stamina = 3000.5;
    const std::string path = ::testing::TempDir() + "/rc2d_situations_rt.jsonl";
    const Status written = writeSituations(path, set);
    ASSERT_TRUE(written.ok()) << written.error().describe();
    const auto read = readSituations(path);
    ASSERT_TRUE(read.ok()) << read.error().describe();
    const SituationSet& back = *read;
    ASSERT_EQ(back.situations.size(), set.size());
    ASSERT_EQ(back.has_player_type.size(), set.size());
    for (std::size_t i = 0; i < set.size(); ++i) {
        EXPECT_TRUE(sameSituation(set[i], back.situations[i])) << i;
        // player_type is written only when not the default type 0.
        EXPECT_EQ(back.has_player_type[i], i == 3) << i;
    }
    std::remove(path.c_str());
}

TEST(Situations, TheStateKeysInTheBenchmarksOrder) {
    Situation s;
    s.ball_x = 1.5;
    s.player_body_dir = -90.0;
    nlohmann::ordered_json j;
    putSituationState(j, s);
    std::vector<std::string> keys;
    for (const auto& [k, v] : j.items()) keys.push_back(k);
    EXPECT_EQ(keys, (std::vector<std::string>{"ball_x", "ball_y", "ball_vx", "ball_vy", "player_x",
                                              "player_y", "player_vx", "player_vy",
                                              "player_body_dir"}));
    EXPECT_EQ(j["ball_x"], 1.5);
    EXPECT_EQ(j["player_body_dir"], -90.0);
    EXPECT_EQ(situationToJson(s).find(j.dump().substr(1, j.dump().size() - 2)), 8u);
}

TEST(Situations, ParsesTheDocumentedExampleAndDefaults) {
    const auto p = situationFromJson(
        R"({"id":0,"ball_x":-9.491178,"ball_y":-2.780477,"ball_vx":1.312769,"ball_vy":0.446387,)"
        R"("player_x":0.0,"player_y":0.0,"player_vx":0.128881,"player_vy":0.100484,"player_body_dir":0.60354})");
    ASSERT_TRUE(p.ok()) << p.message();
    EXPECT_EQ(p->situation.ball_x, -9.491178);
    EXPECT_EQ(p->situation.player_body_dir, 0.60354);
    EXPECT_EQ(p->situation.player_type, 0);
    EXPECT_EQ(p->situation.stamina, 8000.0);
    EXPECT_FALSE(p->has_player_type);
}

TEST(Situations, ErrorsNameTheProblemAndLine) {
    EXPECT_EQ(situationFromJson("{\"id\":1}").message(), "missing key 'ball_x'");
    EXPECT_EQ(situationFromJson("not json").message(), "not a JSON object");
    const std::string path = ::testing::TempDir() + "/rc2d_situations_bad.jsonl";
    {
        std::ofstream out(path);
        out << situationToJson(Situation{}) << "\n\n{\"id\":2,\"ball_x\":\"a\"}\n";
    }
    const auto set = readSituations(path);
    ASSERT_FALSE(set.ok());
    // The third line (the blank second one counted), the file, the key.
    EXPECT_EQ(set.error().line, std::optional<std::size_t>(3));
    EXPECT_EQ(set.error().file, path);
    EXPECT_EQ(set.error().describe(), path + ":3: key 'ball_x' is not a number");
    std::remove(path.c_str());
    const auto missing = readSituations("/nonexistent/x.jsonl");
    ASSERT_FALSE(missing.ok());
    EXPECT_EQ(missing.error().describe(), "/nonexistent/x.jsonl: cannot open");
    EXPECT_FALSE(writeSituations("/nonexistent/dir/x.jsonl", {}).ok());
    EXPECT_EQ(writeSituations("/nonexistent/dir/x.jsonl", {}).error().describe(),
              "/nonexistent/dir/x.jsonl: cannot open for writing");
}

TEST(Situations, CommittedCanonicalSetIsSeedOneOfTheGenerator) {
    const auto read =
        readSituations(std::string(RC2D_SOURCE_DIR) + "/config/benchmark/intercept_1000.jsonl");
    ASSERT_TRUE(read.ok()) << read.error().describe();
    const SituationSet& set = *read;
    ASSERT_EQ(set.situations.size(), 1000u);
    const auto gen = generateSituations(1000, 1, kSp);
    for (std::size_t i = 0; i < gen.size(); ++i)
        ASSERT_TRUE(sameSituation(gen[i], set.situations[i])) << i;
}

TEST(Situations, StartStateOfASituation) {
    Situation s;
    s.player_body_dir = 190.0;  // normalised to -170
    s.player_vx = 0.1;
    s.ball_x = 3;
    s.ball_vy = -1;
    const auto m = physics::Model::withDefaultType(kSp);
    const auto p = playerStateOf(s, m);
    EXPECT_NEAR(p.body_rad, geom::degToRad(-170.0), 1e-12);
    EXPECT_EQ(p.pending_body_rad, p.body_rad);
    EXPECT_EQ(p.vel.x, 0.1);
    const auto b = ballStateOf(s);
    EXPECT_EQ(b.pos.x, 3.0);
    EXPECT_EQ(b.vel.y, -1.0);
}

}  // namespace
}  // namespace rc2d::learn
