// SPDX-License-Identifier: MIT
// rc2d learn runs (issue 14): --resume without a checkpoint is an error; a progress line within
// a second; Ctrl-C leaves the last complete checkpoint, says how to resume and exits 130, also
// when the run was started with SIGINT ignored (a background job).
#include <csignal>
#include <string>
#include <vector>

#include "cli_fixture.h"

namespace rc2d::cli_test {
namespace {

using namespace std::chrono_literals;

// Many short iterations: a checkpoint every fraction of a second, the run far from done.
const char* kLong = R"(name = "cli-test"
seed = 3
threads = 1
[value]
kind = "mlp"
layers = [6, 6, 1]
[algorithm]
kind = "fvi"
fit_epochs = 5
buffer_states = 2000
max_train_cycles = 30
[schedule]
episodes = 1000000
episodes_per_iteration = 6
eval_count = 4
[actions]
turn_step_deg = 30
dash_powers = [100]
)";

TEST_F(CliTest, LearnResumeWithoutACheckpointIsAnError) {
    const auto cfg = repo("config/learn/tiny.toml");
    const auto missing = (dir_ / "nowhere").string();
    expectError(runRc2d({"learn", "--config", cfg, "--out", missing, "--resume"}), "learn", "does not exist");
    EXPECT_FALSE(fs::exists(missing));
    // What a run killed before its first checkpoint leaves: the config and the curve header.
    const auto header_only = directory("header_only");
    file("header_only/config.toml", "name = \"tiny\"\n");
    file("header_only/curve.csv", "iteration,episodes\n");
    expectError(runRc2d({"learn", "--config", cfg, "--out", header_only, "--resume"}), "learn",
                "holds no checkpoint (no state.json); start the run without --resume");
    EXPECT_FALSE(fs::exists(fs::path(header_only) / "state.json"));
}

TEST_F(CliTest, LearnShowsProgressWithinASecond) {
    // The README's training command: its first iteration takes about a minute.
    Child c({"learn", "--config", repo("config/learn/api_kinematic5_contenders.toml"), "--out",
             (dir_ / "api").string()});
    const auto t0 = std::chrono::steady_clock::now();
    ASSERT_TRUE(c.waitForStderr("starting iteration 1 of 12", 5s)) << c.stderrSoFar();
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_LT(s, 1.0) << c.stderrSoFar();
    EXPECT_NE(c.stderrSoFar().find("rc2d learn: training run 'api_kinematic5_contenders'"), std::string::npos);
    // Ctrl-C in the first iteration: nothing to resume from, and it says so.
    c.signal(SIGINT);
    const auto o = c.wait(60s);
    ASSERT_TRUE(o.exited) << o.describe();
    EXPECT_EQ(o.status, 130) << o.describe();
    EXPECT_NE(o.err.find("rc2d learn: interrupted during the first iteration: no checkpoint was written"),
              std::string::npos)
        << o.describe();
    EXPECT_FALSE(fs::exists(dir_ / "api" / "state.json"));
}

/// Starts kLong, waits for two checkpoints, interrupts it and checks the message and the
/// checkpoint left behind; then resumes from it.

void interruptAfterACheckpoint(CliTest& t, const fs::path& dir, const std::string& cfg, bool ignore_sigint) {
    const fs::path run = dir / "run";
    Child c({"learn", "--config", cfg, "--out", run.string()}, {.ignore_sigint = ignore_sigint});
    ASSERT_TRUE(c.waitForStderr(" it 2 ", 60s)) << c.stderrSoFar();
    c.signal(SIGINT);
    const auto o = c.wait(60s);
    ASSERT_TRUE(o.exited) << o.describe();
    EXPECT_EQ(o.status, 130) << o.describe();
    EXPECT_NE(o.err.find("rc2d learn: interrupted: the iteration in progress was abandoned; the last complete "
                         "checkpoint is iteration "),
              std::string::npos)
        << o.describe();
    EXPECT_NE(o.err.find("rc2d learn: resume with: rc2d learn --config " + cfg + " --out " + run.string() +
                         " --resume\n"),
              std::string::npos)
        << o.describe();
    EXPECT_EQ(o.out, "") << "no summary of a run that did not end";
    // The last complete checkpoint: state.json and the files it names, nothing half-written.
    ASSERT_TRUE(fs::exists(run / "state.json"));
    int ckpts = 0, temps = 0;
    for (const auto& e : fs::directory_iterator(run)) {
        const auto n = e.path().filename().string();
        ckpts += n.rfind("ckpt_", 0) == 0;
        temps += n.find(".tmp") != std::string::npos;
    }
    EXPECT_EQ(ckpts, 2);
    EXPECT_EQ(temps, 0);
    // It resumes from there.
    const auto r = runRc2d({"learn", "--config", cfg, "--out", run.string(), "--resume", "--stop-after-episodes",
                            "1", "--quiet"});
    EXPECT_EQ(r.status, 0) << r.describe();
    (void)t;
}

TEST_F(CliTest, LearnCtrlCLeavesTheLastCheckpointAndSaysHowToResume) {
    interruptAfterACheckpoint(*this, dir_, file("long.toml", kLong), false);
}

TEST_F(CliTest, LearnCtrlCWorksWhenStartedWithSigintIgnored) {
    interruptAfterACheckpoint(*this, dir_, file("long.toml", kLong), true);
}

}  // namespace
}  // namespace rc2d::cli_test
