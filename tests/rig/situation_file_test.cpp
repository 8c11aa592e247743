// SPDX-License-Identifier: MIT
#include "rig/situation_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace rc2d::rig {
namespace {

std::string write(const std::string& name, const std::string& text) {
    const auto p = std::filesystem::temp_directory_path() /
                   ("rc2d_rig_" + std::to_string(::getpid()) + "_" + name);
    std::ofstream(p) << text;
    return p.string();
}

TEST(SituationFile, ReadsTheCanonicalSet) {
    const auto set = readBenchSituations(RC2D_SOURCE_DIR "/config/benchmark/intercept_1000.jsonl");
    ASSERT_TRUE(set.ok()) << set.error().describe();
    ASSERT_EQ(set->size(), 1000u);
    EXPECT_EQ((*set)[0].situation.id, 0);
    EXPECT_FALSE((*set)[0].has_player_type);
}

TEST(SituationFile, NotesAnExplicitPlayerType) {
    const auto p = write("typed.jsonl",
                         "\n{\"id\":4,\"ball_x\":1,\"ball_y\":2,\"ball_vx\":0,\"ball_vy\":0,"
                         "\"player_x\":0,\"player_y\":0,\"player_vx\":0,\"player_vy\":0,"
                         "\"player_body_dir\":0,\"player_type\":3}\n\n");
    const auto set = readBenchSituations(p);
    ASSERT_TRUE(set.ok()) << set.error().describe();
    ASSERT_EQ(set->size(), 1u);
    EXPECT_TRUE((*set)[0].has_player_type);
    EXPECT_EQ((*set)[0].situation.id, 4);
    EXPECT_EQ((*set)[0].situation.player_type, 3);
    std::filesystem::remove(p);
}

TEST(SituationFile, EmptyMissingAndBadFilesAreErrors) {
    const auto empty = write("empty.jsonl", "\n  \n");
    EXPECT_FALSE(readBenchSituations(empty).ok());
    EXPECT_NE(readBenchSituations(empty).message().find("no situations"), std::string::npos);
    EXPECT_FALSE(readBenchSituations("/nonexistent/rc2d/s.jsonl").ok());
    const auto bad = write("bad.jsonl", "{\"id\":1,\"ball_x\":1}\n");
    const auto r = readBenchSituations(bad);
    EXPECT_FALSE(r.ok());
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().describe(), bad + ":1: missing key 'ball_y'");
    std::filesystem::remove(empty);
    std::filesystem::remove(bad);
}

}  // namespace
}  // namespace rc2d::rig
