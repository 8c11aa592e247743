// SPDX-License-Identifier: MIT
// rc2d learn on MPI (issue 16): `mpirun -n 2 rc2d learn --mpi --threads 1` writes the same model
// files, byte for byte, as one process with --threads 2 (TD(1) on a grid, fitted VI on an MLP,
// approximate policy iteration from MB); errors end every rank with one line and a non-zero
// exit. Skipped when the build has no MPI; then --mpi must be refused.
#include <unistd.h>

#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "cli_fixture.h"

namespace rc2d::cli_test {
namespace {

using namespace std::chrono_literals;

// grid5k_td1.toml and mlp_classic.toml with small counts; api_kinematic5_contenders.toml cut
// to two iterations (iteration 0 follows MB, iteration 1 the greedy policy over V). TD(1) in
// batches of 8: 50 collections, the other rank's copy of V advanced by its own td1Update and
// checked against rank 0's value file at the 32nd follow-up (learning/mpi_pool.h).
const char* kTd1 = R"(name = "mpi-td1"
seed = 1
threads = 2
[value]
kind = "grid"
grid_nodes = [4, 4, 4, 4, 8, 10]
grid_mode = "cell"
[algorithm]
kind = "td1"
td_rate = 0.2
td_batch = 8
epsilon = 0.05
[schedule]
episodes = 400
episodes_per_iteration = 100
eval_count = 40
[actions]
turn_step_deg = 10
dash_powers = [100, 60, 30]
)";

const char* kFvi = R"(name = "mpi-fvi"
seed = 1
threads = 2
[value]
kind = "mlp"
layers = [6, 24, 1]
output_offset = 20.0
output_scale = 20.0
[algorithm]
kind = "fvi"
target = "min"
epsilon = 0.05
fit_epochs = 20
buffer_states = 5000
random_states = 300
max_train_cycles = 50
[schedule]
episodes = 600
episodes_per_iteration = 100
eval_count = 40
[actions]
turn_step_deg = 10
dash_powers = [100, 60, 30]
)";

const char* kApi = R"(name = "mpi-api"
seed = 5
threads = 2
[value]
kind = "mlp"
baseline = "kinematic"
layers = [11, 8, 1]
output_offset = 1.0
output_scale = 3.0
[algorithm]
kind = "api"
epsilon = 0.15
successor_samples = 2
contender_samples = 2
first_epochs = 20
fit_epochs = 10
buffer_states = 20000
max_train_cycles = 60
[schedule]
episodes = 80
episodes_per_iteration = 40
eval_count = 10
[actions]
turn_step_deg = 20
aimed_turns = 10
dash_powers = [100, 50]
[active]
share = 0.3
candidates = 4
[weak]
share = 0.2
probe = 10
)";

std::string bytesOf(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

#ifdef RC2D_MPIEXEC
RunOptions mpirun(int n) {
    RunOptions o;
    o.timeout = 120s;
    o.launcher = {RC2D_MPIEXEC, "-n", std::to_string(n), "--oversubscribe"};
    if (::geteuid() == 0) o.launcher.push_back("--allow-run-as-root");  // containers, CI
    return o;
}

class CliMpiTest : public CliTest {
protected:
    void SetUp() override {
        CliTest::SetUp();
        if (!fs::exists(RC2D_MPIEXEC)) GTEST_SKIP() << RC2D_MPIEXEC << " is missing";
    }
    /// Trains cfg in dir_/name, under mpirun -n `ranks` with `threads` per rank (ranks 0: no
    /// mpirun, no --mpi); fails the test unless it ends with status 0.
    fs::path train(const std::string& cfg, const std::string& name, int ranks, int threads) {
        const fs::path out = dir_ / name;
        std::vector<std::string> args{"learn", "--config", cfg, "--out", out.string(), "--threads",
                                      std::to_string(threads), "--quiet"};
        if (ranks > 0) args.push_back("--mpi");
        const auto o = ranks > 0 ? runRc2d(args, mpirun(ranks)) : runRc2d(args, {.timeout = 120s});
        EXPECT_TRUE(o.exited && o.status == 0) << name << ": " << o.describe();
        return out;
    }
    /// The files that make the model (final, best, the last checkpoint's value and buffer of
    /// visited states) are the same bytes in both runs.
    void expectSameModel(const fs::path& a, const fs::path& b, const std::string& last_ckpt) {
        for (const std::string& f : std::vector<std::string>{"model_final.rc2dv", "model_best.rc2dv", last_ckpt + ".value",
                                    last_ckpt + ".buffer"}) {
            const auto x = bytesOf(a / f), y = bytesOf(b / f);
            EXPECT_FALSE(x.empty()) << a / f;
            EXPECT_TRUE(x == y) << f << " differs between " << a << " and " << b;
        }
    }
};

TEST_F(CliMpiTest, Td1OnTwoRanksIsOneProcessBitForBit) {
    const auto cfg = file("td1.toml", kTd1);
    const auto one = train(cfg, "one_t2", 0, 2);
    const auto mpi = train(cfg, "mpi_2x1", 2, 1);
    expectSameModel(one, mpi, "ckpt_000004");
    // TD(1) updates sequentially: one process does not depend on its thread count either.
    expectSameModel(one, train(cfg, "one_t1", 0, 1), "ckpt_000004");
}

TEST_F(CliMpiTest, FittedViOnTwoRanksIsOneProcessWithTheSameTotalThreads) {
    const auto cfg = file("fvi.toml", kFvi);
    const auto one = train(cfg, "one_t2", 0, 2);
    const auto mpi = train(cfg, "mpi_2x1", 2, 1);
    expectSameModel(one, mpi, "ckpt_000006");
    // The MLP fit sums its gradient in per-thread chunks, so one thread is a different model:
    // the comparison above is the one the thread count allows, and it can fail.
    const auto t1 = train(cfg, "one_t1", 0, 1);
    EXPECT_FALSE(bytesOf(one / "model_final.rc2dv") == bytesOf(t1 / "model_final.rc2dv"));
}

TEST_F(CliMpiTest, PolicyIterationOnTwoRanksIsOneProcessBitForBit) {
    const auto cfg = file("api.toml", kApi);
    expectSameModel(train(cfg, "one_t2", 0, 2), train(cfg, "mpi_2x1", 2, 1), "ckpt_000002");
}

TEST_F(CliMpiTest, AnErrorOnRankZeroEndsEveryRankWithOneLine) {
    const auto bad = file("bad.toml", "name = 3\n");
    const auto o = runRc2d({"learn", "--mpi", "--config", bad, "--out", (dir_ / "r").string()}, mpirun(2));
    ASSERT_TRUE(o.exited) << o.describe();  // not killed at the timeout: no rank hung
    EXPECT_EQ(o.status, 2) << o.describe();
    EXPECT_EQ(o.err.rfind("rc2d learn: " + bad + ":1: name: expected a string", 0), 0u) << o.describe();
    EXPECT_FALSE(fs::exists(dir_ / "r"));
}

TEST_F(CliMpiTest, MpirunWithoutMpiIsRefusedOnce) {
    const auto cfg = file("td1.toml", kTd1);
    const auto o = runRc2d({"learn", "--config", cfg, "--out", (dir_ / "r").string()}, mpirun(2));
    ASSERT_TRUE(o.exited) << o.describe();
    EXPECT_NE(o.status, 0) << o.describe();
    const std::string line = "rc2d learn: started by mpirun as one of 2 processes without --mpi";
    const auto at = o.err.find(line);
    ASSERT_NE(at, std::string::npos) << o.describe();
    EXPECT_EQ(o.err.find(line, at + 1), std::string::npos) << "said by every rank: " << o.describe();
    EXPECT_FALSE(fs::exists(dir_ / "r"));
}
#else
TEST_F(CliTest, LearnMpiIsRefusedInABuildWithoutMpi) {
    expectError(runRc2d({"learn", "--mpi", "--config", repo("config/learn/tiny.toml"), "--out",
                         (dir_ / "r").string()}),
                "learn", "--mpi: this rc2d was built without MPI");
    EXPECT_FALSE(fs::exists(dir_ / "r"));
}
#endif

}  // namespace
}  // namespace rc2d::cli_test
