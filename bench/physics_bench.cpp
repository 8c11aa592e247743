// SPDX-License-Identifier: MIT
// physics::step() throughput: steps per second for one player and the ball (the planners'
// and learners' case) and for 22 players and the ball, noise-free and with the default noise.
// The state is reset every 50 steps (an intercept episode's length) so everything stays on
// the pitch; the reset is counted in the time. BM_StepSolo_NoiseFree is the intercept's
// specialised step (physics::stepSolo) against the general one on the same commands.
#include <benchmark/benchmark.h>

#include <array>
#include <vector>

#include "sim/physics/solo_step.h"
#include "sim/physics/step.h"

namespace {

using namespace rc2d::physics;

struct World {
    BallState ball;
    std::vector<PlayerState> players;
    std::vector<PlayerCommands> commands;
};

World makeWorld(int n) {
    World w;
    w.ball.pos = {0.0, 0.0};
    w.ball.vel = {1.2, 0.4};
    Rng rng(99);
    for (int i = 0; i < n; ++i) {
        PlayerState p;
        p.side = i < 11 ? Side::Left : Side::Right;
        p.pos = {rng.uniform(-30, 30), rng.uniform(-20, 20)};
        p.body_rad = rng.uniform(-3, 3);
        w.players.push_back(p);
        PlayerCommands c;
        // A mix like a planner's: mostly dashes, some turns and omni-dashes.
        if (i % 5 == 3) c.body = Turn{35.0};
        else if (i % 5 == 4) c.body = Dash{80.0, 45.0};
        else c.body = Dash{100.0, 0.0};
        c.turn_neck_deg = (i % 2) ? 10.0 : -10.0;
        w.commands.push_back(c);
    }
    if (n == 1) w.players[0].pos = {-3.0, -1.0};
    return w;
}

void runSteps(benchmark::State& state, int n, bool noisy) {
    const Model base = Model::withDefaultType(rc2d::params::ServerParams::v19Defaults());
    const Model model = noisy ? base : base.noiseFree();
    const World start = makeWorld(n);
    World w = start;
    Rng rng(Rng::seedFor(1, 0));
    int k = 0;
    for (auto _ : state) {
        if (++k == 50) {
            k = 0;
            w.ball = start.ball;
            std::copy(start.players.begin(), start.players.end(), w.players.begin());
        }
        step(model, w.ball, w.players, w.commands, rng);
        benchmark::DoNotOptimize(w.ball.pos);
    }
    state.SetItemsProcessed(state.iterations());
    state.counters["steps/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// The intercept's case: one player dashing (no neck turn) and the ball, noise-free, stepped by
// the general step() or by stepSolo(); same start, same commands, same reset.
void runSolo(benchmark::State& state, bool solo) {
    const Model model = Model::withDefaultType(rc2d::params::ServerParams::v19Defaults()).noiseFree();
    const World start = makeWorld(1);
    World w = start;
    std::vector<PlayerCommands> commands(1);
    commands[0].body = start.commands[0].body;
    Rng rng(Rng::seedFor(1, 0));
    SoloCache cache;
    int k = 0;
    for (auto _ : state) {
        if (++k == 50) {
            k = 0;
            w.ball = start.ball;
            w.players[0] = start.players[0];
        }
        if (solo) {
            stepSolo(model, w.ball, w.players[0], commands[0].body, rng, &cache);
        } else {
            step(model, w.ball, w.players, commands, rng);
        }
        benchmark::DoNotOptimize(w.ball.pos);
    }
    state.SetItemsProcessed(state.iterations());
    state.counters["steps/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_Step_1Player_NoiseFree(benchmark::State& s) { runSteps(s, 1, false); }
void BM_Step_1Player_NoiseFree_NoNeck(benchmark::State& s) { runSolo(s, false); }
void BM_StepSolo_NoiseFree(benchmark::State& s) { runSolo(s, true); }
void BM_Step_1Player_Noisy(benchmark::State& s) { runSteps(s, 1, true); }
void BM_Step_22Players_NoiseFree(benchmark::State& s) { runSteps(s, 22, false); }
void BM_Step_22Players_Noisy(benchmark::State& s) { runSteps(s, 22, true); }

BENCHMARK(BM_Step_1Player_NoiseFree);
BENCHMARK(BM_Step_1Player_NoiseFree_NoNeck);
BENCHMARK(BM_StepSolo_NoiseFree);
BENCHMARK(BM_Step_1Player_Noisy);
BENCHMARK(BM_Step_22Players_NoiseFree);
BENCHMARK(BM_Step_22Players_Noisy);

}  // namespace

BENCHMARK_MAIN();
