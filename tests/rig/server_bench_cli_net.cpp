// SPDX-License-Identifier: MIT
// `rc2d server-bench` as a user runs it: bad input fails with a non-zero status, and against
// the fake server with real player processes (rc2d play) every started process is gone after
// a normal end and after Ctrl-C (exit 130).
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "fake_coach_server.h"

extern char** environ;

namespace rc2d::rig {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

struct TempDir {
    fs::path path;
    TempDir() {
        path = fs::temp_directory_path() /
               ("rc2d_cli_net_" + std::to_string(::getpid()) + "_" +
                std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
        fs::create_directories(path);
    }
    ~TempDir() { fs::remove_all(path); }
    std::string file(const std::string& name, const std::string& text = {}) const {
        std::ofstream(path / name) << text;
        return (path / name).string();
    }
};

std::string slurp(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

/// Starts build/bin/rc2d with `args`, stdout/stderr into files; extra env entries "K=V".
pid_t start(const std::vector<std::string>& args, const TempDir& dir,
            const std::vector<std::string>& env_extra = {}) {
    std::vector<std::string> argv = {RC2D_BIN_DIR "/rc2d"};
    argv.insert(argv.end(), args.begin(), args.end());
    std::vector<char*> cargv;
    for (auto& a : argv) cargv.push_back(a.data());
    cargv.push_back(nullptr);
    std::vector<std::string> env;
    for (char** e = environ; *e; ++e) {
        const std::string kv(*e);
        bool replaced = false;
        for (const auto& x : env_extra)
            replaced = replaced || kv.substr(0, kv.find('=')) == x.substr(0, x.find('='));
        if (!replaced) env.push_back(kv);
    }
    env.insert(env.end(), env_extra.begin(), env_extra.end());
    std::vector<char*> cenv;
    for (auto& e : env) cenv.push_back(e.data());
    cenv.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    const std::string out = (dir.path / "stdout").string(), err = (dir.path / "stderr").string();
    posix_spawn_file_actions_addopen(&fa, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&fa, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    pid_t pid = -1;
    EXPECT_EQ(posix_spawn(&pid, cargv[0], &fa, nullptr, cargv.data(), cenv.data()), 0);
    posix_spawn_file_actions_destroy(&fa);
    return pid;
}

/// The exit status (128+signal if killed), or -1 after `timeout`.
int wait(pid_t pid, std::chrono::milliseconds timeout = 60s) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    int st = 0;
    while (::waitpid(pid, &st, WNOHANG) == 0) {
        if (std::chrono::steady_clock::now() > deadline) {
            ::kill(pid, SIGKILL);
            ::waitpid(pid, &st, 0);
            return -1;
        }
        std::this_thread::sleep_for(10ms);
    }
    return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}

int run(const std::vector<std::string>& args, const TempDir& dir,
        const std::vector<std::string>& env_extra = {}) {
    return wait(start(args, dir, env_extra));
}

/// Alive and not a zombie (a reparented zombie may wait for a PID 1 that does not reap).
bool alive(pid_t pid) {
    std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
    if (!stat) return false;
    std::string line;
    std::getline(stat, line);
    const auto close = line.rfind(')');
    return close != std::string::npos && close + 2 < line.size() && line[close + 2] != 'Z';
}

std::vector<pid_t> pidsIn(const fs::path& p) {
    std::ifstream in(p);
    std::vector<pid_t> out;
    for (pid_t x; in >> x;) out.push_back(x);
    return out;
}

const char* kSituation =
    "{\"id\":%d,\"ball_x\":3.0,\"ball_y\":0.0,\"ball_vx\":-0.3,\"ball_vy\":0.0,\"player_x\":0.0,"
    "\"player_y\":0.0,\"player_vx\":0.0,\"player_vy\":0.0,\"player_body_dir\":0.0}\n";
const char* kAway =
    "{\"id\":%d,\"ball_x\":5.0,\"ball_y\":0.0,\"ball_vx\":1.0,\"ball_vy\":0.0,\"player_x\":0.0,"
    "\"player_y\":0.0,\"player_vx\":0.0,\"player_vy\":0.0,\"player_body_dir\":0.0}\n";

std::string situations(const char* fmt, int n) {
    std::string s;
    char buf[400];
    for (int i = 0; i < n; ++i) {
        std::snprintf(buf, sizeof buf, fmt, i);
        s += buf;
    }
    return s;
}

TEST(ServerBenchCli, MissingAndEmptySituationFilesFail) {
    TempDir d;
    EXPECT_EQ(run({"server-bench", "--situations", (d.path / "none.jsonl").string()}, d), 2);
    EXPECT_NE(slurp(d.path / "stderr").find("cannot open"), std::string::npos);
    const auto empty = d.file("empty.jsonl", "\n\n");
    EXPECT_EQ(run({"server-bench", "--situations", empty}, d), 2);
    EXPECT_NE(slurp(d.path / "stderr").find("no situations"), std::string::npos);
    const auto bad = d.file("bad.jsonl", "{\"id\":1}\n");
    EXPECT_EQ(run({"server-bench", "--situations", bad}, d), 2);
    EXPECT_NE(run({"server-bench"}, d), 0);  // --situations is required
}

TEST(ServerBenchCli, AMissingServerIsAClearError) {
    TempDir d;
    const auto sits = d.file("s.jsonl", situations(kSituation, 1));
    EXPECT_EQ(run({"server-bench", "--situations", sits, "--server", "/nonexistent/rcssserver"}, d), 2);
    EXPECT_NE(slurp(d.path / "stderr").find("rcssserver not found"), std::string::npos);
    EXPECT_EQ(run({"server-bench", "--situations", sits}, d,
                  {"RCSSSERVER=/nonexistent/rcssserver"}),
              2);
    EXPECT_NE(slurp(d.path / "stderr").find("RCSSSERVER=/nonexistent/rcssserver"),
              std::string::npos);
}

/// Two players (rc2d play, each with a background sleep in its process group), the first
/// released; both write their pids so the test can check that they are gone afterwards.
std::vector<std::string> playerArgs(const TempDir& d) {
    const std::string cmd = "echo $$ >> " + (d.path / "pids").string() + "; sleep 60 & echo $! >> " +
                            (d.path / "pids").string() + "; exec " RC2D_BIN_DIR
                            "/rc2d play -h 127.0.0.1 -p {port} -t {team} --timeout-s 60";
    return {"--player-cmd", cmd, "--player-cmd", cmd, "--release-first", "1"};
}

TEST(ServerBenchCli, EndToEndWithPlayerProcessesThatAreAllStoppedAfterwards) {
    TempDir d;
    testing::FakeCoachServer fake;
    const auto sits = d.file("s.jsonl", situations(kSituation, 3));
    std::vector<std::string> args = {
        "server-bench", "--situations", sits, "--connect",
        "127.0.0.1:" + std::to_string(fake.playerPort()), "--trainer-port",
        std::to_string(fake.coachPort()), "--team", "FAKE", "--unum", "2", "--out",
        (d.path / "out.jsonl").string(), "--summary", (d.path / "sum.json").string(), "--json",
        "--horizon", "30", "--workdir", (d.path / "work").string()};
    for (auto& a : playerArgs(d)) args.push_back(a);
    ASSERT_EQ(run(args, d), 0) << slurp(d.path / "stderr");
    std::ifstream out(d.path / "out.jsonl");
    int n = 0;
    for (std::string l; std::getline(out, l); ++n) {
        const auto j = nlohmann::json::parse(l);
        EXPECT_EQ(j["id"], n);
        EXPECT_EQ(j["status"], "ok");
        EXPECT_EQ(j["cycles"], 8);
    }
    EXPECT_EQ(n, 3);
    const auto summary = nlohmann::json::parse(slurp(d.path / "stdout"));
    EXPECT_EQ(summary["n"], 3);
    EXPECT_DOUBLE_EQ(summary["mean_cycles"].get<double>(), 8.0);
    EXPECT_EQ(nlohmann::json::parse(slurp(d.path / "sum.json")), summary);
    EXPECT_EQ(fake.byes(), 2);  // the released player and the tested one said (bye)
    const auto pids = pidsIn(d.path / "pids");
    ASSERT_EQ(pids.size(), 4u);
    for (pid_t p : pids) EXPECT_FALSE(alive(p)) << "pid " << p << " still running";
}

TEST(ServerBenchCli, CtrlCStopsEveryStartedProcessAndExits130) {
    TempDir d;
    testing::FakeCoachServer fake;
    const auto sits = d.file("s.jsonl", situations(kAway, 500));
    std::vector<std::string> args = {
        "server-bench", "--situations", sits, "--connect",
        "127.0.0.1:" + std::to_string(fake.playerPort()), "--trainer-port",
        std::to_string(fake.coachPort()), "--team", "FAKE", "--out",
        (d.path / "out.jsonl").string(), "--summary", (d.path / "sum.json").string(),
        "--workdir", (d.path / "work").string()};
    for (auto& a : playerArgs(d)) args.push_back(a);
    const pid_t pid = start(args, d);
    // Wait for the first result line, then Ctrl-C.
    const auto deadline = std::chrono::steady_clock::now() + 30s;
    while (slurp(d.path / "out.jsonl").find('\n') == std::string::npos &&
           std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(20ms);
    ::kill(pid, SIGINT);
    EXPECT_EQ(wait(pid), 130) << slurp(d.path / "stderr");
    const auto lines = slurp(d.path / "out.jsonl");
    const auto n = std::count(lines.begin(), lines.end(), '\n');
    EXPECT_GE(n, 1);
    EXPECT_LT(n, 500);
    const auto summary = nlohmann::json::parse(slurp(d.path / "sum.json"));
    EXPECT_EQ(summary["interrupted"], true);
    const auto pids = pidsIn(d.path / "pids");
    ASSERT_EQ(pids.size(), 4u);
    for (pid_t p : pids) EXPECT_FALSE(alive(p)) << "pid " << p << " still running";
}

}  // namespace
}  // namespace rc2d::rig
