// SPDX-License-Identifier: MIT
// Value-function evaluations per second (single thread) for every approximator the learner
// uses, and one batch RPROP epoch of the MLPs. Figures go to docs/benchmarks.md
// ("Training speed").
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <memory>
#include <random>
#include <vector>

#include "valuefn/baselined_value.h"
#include "valuefn/case_base_value.h"
#include "valuefn/grid_value.h"
#include "valuefn/mlp_value.h"

namespace {

namespace vf = rc2d::valuefn;

std::vector<std::array<double, 6>> inputs() {
    std::mt19937_64 g(1);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<std::array<double, 6>> x(4096);
    for (auto& a : x)
        for (double& v : a) v = u(g);
    return x;
}

void evaluations(benchmark::State& state, const vf::ValueFunction& f) {
    const auto x = inputs();
    std::size_t i = 0;
    for (auto _ : state) benchmark::DoNotOptimize(f.evaluate(x[i++ & 4095]));
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

std::unique_ptr<vf::MlpValue> mlp(std::vector<int> layers) {
    return std::make_unique<vf::MlpValue>(vf::MlpValue::Config{.layers = std::move(layers), .seed = 1});
}

void BM_Mlp_6_24_1(benchmark::State& s) { evaluations(s, *mlp({6, 24, 1})); }
void BM_Baselined_9_40_40_1(benchmark::State& s) {
    evaluations(s, vf::BaselinedValue(vf::KinematicParams{}, mlp({9, 40, 40, 1})));
}
/// evaluateBatch over 64 random states per call (items = states): the lookahead's batch path.
void BM_Baselined_11_40_40_1_Batch64(benchmark::State& state) {
    const vf::BaselinedValue v(vf::KinematicParams{}, mlp({11, 40, 40, 1}));
    const auto x = inputs();
    std::vector<double> rows(64 * 6);
    std::array<double, 64> out{};
    std::size_t i = 0;
    for (auto _ : state) {
        for (std::size_t k = 0; k < 64; ++k) std::copy(x[(i + k) & 4095].begin(), x[(i + k) & 4095].end(), rows.begin() + static_cast<std::ptrdiff_t>(6 * k));
        i += 64;
        v.evaluateBatch(rows, out);
        benchmark::DoNotOptimize(out);
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * 64);
}
void BM_KinematicEstimateOnly(benchmark::State& state) {
    const auto x = inputs();
    std::size_t i = 0;
    for (auto _ : state)
        benchmark::DoNotOptimize(vf::kinematicCycles(vf::denormaliseInterceptState(x[i++ & 4095]), {}));
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
void BM_Grid_5120_Cell(benchmark::State& s) {
    evaluations(s, vf::GridValue({4, 4, 4, 4, 8, 10}, vf::GridValue::Mode::Cell, 1.0));
}
void BM_Grid_620928_Cell(benchmark::State& s) {
    evaluations(s, vf::GridValue({7, 7, 6, 6, 22, 16}, vf::GridValue::Mode::Cell, 1.0));
}
void BM_CaseBase(benchmark::State& state) {
    vf::CaseBaseValue c(vf::CaseBaseValue::Config{.dim = 6, .capacity = static_cast<int>(state.range(0))});
    std::mt19937_64 g(2);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int i = 0; i < state.range(0); ++i)
        c.update(std::array{u(g), u(g), u(g), u(g), u(g), u(g)}, 10.0 * u(g), 0.0);
    evaluations(state, c);
}

/// One RPROP epoch over a batch of state.range(0) samples, two threads (the trainer's setting).
void fitEpoch(benchmark::State& state, vf::ValueFunction& f) {
    const auto n = static_cast<Eigen::Index>(state.range(0));
    Eigen::MatrixXd X = (Eigen::MatrixXd::Random(n, 6).array() + 1.0) * 0.5;
    Eigen::VectorXd y = Eigen::VectorXd::Random(n) * 10.0;
    vf::FitOptions fo;
    fo.epochs = 1;
    fo.threads = 2;
    for (auto _ : state) benchmark::DoNotOptimize(f.fit(X, y, fo));
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * n);
}
void BM_FitEpoch_Mlp_6_24_1(benchmark::State& s) {
    auto m = mlp({6, 24, 1});
    fitEpoch(s, *m);
}
void BM_FitEpoch_Baselined_9_40_40_1(benchmark::State& s) {
    vf::BaselinedValue b(vf::KinematicParams{}, mlp({9, 40, 40, 1}));
    fitEpoch(s, b);
}

}  // namespace

BENCHMARK(BM_Mlp_6_24_1);
BENCHMARK(BM_Baselined_9_40_40_1);
BENCHMARK(BM_Baselined_11_40_40_1_Batch64);
BENCHMARK(BM_KinematicEstimateOnly);
BENCHMARK(BM_Grid_5120_Cell);
BENCHMARK(BM_Grid_620928_Cell);
BENCHMARK(BM_CaseBase)->Arg(500)->Arg(2000);
BENCHMARK(BM_FitEpoch_Mlp_6_24_1)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FitEpoch_Baselined_9_40_40_1)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
