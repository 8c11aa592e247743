// SPDX-License-Identifier: MIT
#include "rig/server_config.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

namespace rc2d::rig {
namespace {

bool has(const std::vector<std::string>& v, const std::string& s) {
    return std::find(v.begin(), v.end(), s) != v.end();
}

TEST(ServerConfig, BenchmarkSettingsNoiseOffByDefault) {
    ServerSettings s;
    s.port = 17010;
    const auto a = serverArguments(s);
    for (const char* kv :
         {"server::port=17010", "server::coach_port=17011", "server::olcoach_port=17012",
          "server::synch_mode=true", "server::coach_w_referee=true", "server::half_time=-1",
          "server::fullstate_l=false", "server::game_logging=false", "server::text_logging=false",
          "server::ball_rand=0", "server::player_rand=0", "server::kick_rand=0",
          "server::wind_none=true", "server::tackle_rand_factor=0"})
        EXPECT_TRUE(has(a, kv)) << kv;
}

TEST(ServerConfig, NoisyFullstateLogsAndExtras) {
    ServerSettings s;
    s.fullstate = true;
    s.noisy = true;
    s.log_dir = "/tmp/logs";
    s.extra = {"server::foo=1"};
    const auto a = serverArguments(s);
    EXPECT_TRUE(has(a, "server::fullstate_l=true"));
    EXPECT_FALSE(has(a, "server::ball_rand=0"));
    EXPECT_FALSE(has(a, "server::player_rand=0"));
    EXPECT_TRUE(has(a, "server::game_logging=true"));
    EXPECT_TRUE(has(a, "server::game_log_dir=/tmp/logs"));
    EXPECT_EQ(a.back(), "server::foo=1");
}

TEST(ServerConfig, FindExecutableSearchesThePathList) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("rc2d_rig_path_" + std::to_string(::getpid()));
    fs::create_directories(dir / "a");
    fs::create_directories(dir / "b");
    { std::ofstream(dir / "a" / "fake_server") << "#!/bin/sh\n"; }  // not executable
    { std::ofstream(dir / "b" / "fake_server") << "#!/bin/sh\n"; }
    fs::permissions(dir / "b" / "fake_server", fs::perms::owner_all);
    const std::string list = (dir / "a").string() + ":" + (dir / "b").string();
    EXPECT_EQ(findExecutable("fake_server", list), (dir / "b" / "fake_server").string());
    EXPECT_EQ(findExecutable((dir / "b" / "fake_server").string(), ""),
              (dir / "b" / "fake_server").string());
    EXPECT_FALSE(findExecutable((dir / "a" / "fake_server").string(), "").has_value());
    EXPECT_FALSE(findExecutable("no_such_program_rc2d", list).has_value());
    fs::remove_all(dir);
}

TEST(ServerConfig, PlaceholdersAreFilledEverywhere) {
    EXPECT_EQ(fillPlaceholders("p -p {port} -t {team} x{port}", 17000, "HELIOS_base"),
              "p -p 17000 -t HELIOS_base x17000");
    EXPECT_EQ(fillPlaceholders("{po}{team", 1, "T"), "{po}{team");
}

}  // namespace
}  // namespace rc2d::rig
