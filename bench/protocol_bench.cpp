// SPDX-License-Identifier: MIT
// Parse rate of the net/protocol parser on real rcssserver 19 datagrams (copied verbatim from
// tests/data/stream/v19_recv.txt) and the command serialiser. Figures: docs/benchmarks.md.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "net/protocol/commands.h"
#include "net/protocol/parser.h"

namespace {

// A wide-view see with 36 landmarks, the ball, two players and a line (846 bytes, the longest
// of the v19 capture), and a narrow one with a full player (the median is 432 bytes).
const std::string kSeeWide =
    "(see 233 ((f c) 48.8 70) ((f c t) 72.1 46) ((f r t) 111.3 69) ((f l t) 59.8 0) ((f g r b) "
    "96.1 90) ((g r) 97.4 86) ((f g r t) 99.6 82) ((f g l b) 20.7 -20 0 -0) ((g l) 26.9 -13 -0 "
    "-0) ((f g l t) 33.5 -8) ((f p r c) 81.5 83) ((f p r t) 89.9 70) ((f p l b) 7.5 62 -0 -0) "
    "((f p l c) 25.5 24 -0 -0) ((f p l t) 45.3 18) ((f t 0) 76.4 44) ((f t r 10) 82.1 50) ((f t "
    "r 20) 89.2 55) ((f t r 30) 96.5 59) ((f t r 40) 103.9 63) ((f t r 50) 112.1 66) ((f t l "
    "10) 71.4 37) ((f t l 20) 67.4 29) ((f t l 30) 64.9 21) ((f t l 40) 63.9 12) ((f t l 50) "
    "64.2 3) ((f r 0) 102.7 86) ((f r t 10) 105.7 81) ((f r t 20) 109.2 76) ((f r t 30) 113.3 "
    "72) ((f l 0) 29.3 -22) ((f l t 10) 38.1 -14) ((f l t 20) 47.5 -9) ((f l t 30) 56.8 -5) "
    "((f l b 10) 21.5 -36 0 -0) ((f l b 20) 16.3 -62 0 -0) ((b) 5 46 1.6 -0.3) ((p \"TeamA\") "
    "39.8 44) ((p \"TeamB\") 60.7 71) ((l l) 58.6 10))";
const std::string kSeeNarrow =
    "(see 101 ((f l t) 54 10) ((f g l b) 30.2 -39 0 -0.4) ((g l) 31.9 -26 0 -0.4) ((f g l t) "
    "34.8 -16) ((f p l c) 17.3 -8 0 -0.9) ((f p l t) 33.8 20) ((f t l 10) 51.5 58) ((f t l 20) "
    "49.8 47) ((f t l 30) 50.5 35) ((f t l 40) 52.9 24) ((f t l 50) 56.9 15) ((f l 0) 36.5 -29) "
    "((f l t 10) 40.7 -16) ((f l t 20) 46.7 -5) ((f l t 30) 53.7 3) ((f l b 10) 35 -45) ((p "
    "\"TeamA\" 2) 18.7 51 -0.374 -0.5 134 134) ((l l) 43.4 44))";
const std::string kSenseBody =
    "(sense_body 185 (view_mode high narrow) (stamina 4415 1 122365) (speed 0.04 -94) "
    "(head_angle -90) (kick 10) (dash 154) (turn 20) (say 13) (turn_neck 26) (catch 0) (move 1) "
    "(change_view 7) (change_focus 4) (arm (movable 0) (expires 0) (target 0 0) (count 12)) "
    "(focus (target l 2) (count 7)) (tackle (expires 0) (count 0)) (collision (ball)) (foul "
    "(charged 0) (card none)) (focus_point 8 20))";

void seeVariant(benchmark::State& state, const std::string& text) {
    for (auto _ : state) {
        auto r = rc2d::net::parseServerMessage(text);
        benchmark::DoNotOptimize(r);
    }
    state.SetItemsProcessed(state.iterations());
    state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(text.size()));
}

void seeInto(benchmark::State& state, const std::string& text) {
    rc2d::net::See see;
    for (auto _ : state) {
        auto e = rc2d::net::parseSeeInto(text, see);
        benchmark::DoNotOptimize(e);
        benchmark::DoNotOptimize(see);
    }
    state.SetItemsProcessed(state.iterations());
    state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(text.size()));
}

void BM_SeeWide_Variant(benchmark::State& s) { seeVariant(s, kSeeWide); }
void BM_SeeWide_Into(benchmark::State& s) { seeInto(s, kSeeWide); }
void BM_SeeNarrow_Variant(benchmark::State& s) { seeVariant(s, kSeeNarrow); }
void BM_SeeNarrow_Into(benchmark::State& s) { seeInto(s, kSeeNarrow); }

void BM_SenseBody_Variant(benchmark::State& state) {
    for (auto _ : state) {
        auto r = rc2d::net::parseServerMessage(kSenseBody);
        benchmark::DoNotOptimize(r);
    }
    state.SetItemsProcessed(state.iterations());
}

void BM_SenseBody_Into(benchmark::State& state) {
    rc2d::net::SenseBody sb;
    for (auto _ : state) {
        auto e = rc2d::net::parseSenseBodyInto(kSenseBody, sb);
        benchmark::DoNotOptimize(e);
        benchmark::DoNotOptimize(sb);
    }
    state.SetItemsProcessed(state.iterations());
}

void BM_SerializeCycleCommands(benchmark::State& state) {
    // A typical cycle: one body command, turn_neck and change_view.
    const std::vector<rc2d::net::Command> cmds = {
        rc2d::physics::Dash{87.5, -33.7}, rc2d::net::TurnNeck{-45},
        rc2d::net::ChangeView{rc2d::net::ViewWidth::Narrow, std::nullopt}};
    std::string out;
    for (auto _ : state) {
        out.clear();
        for (const auto& c : cmds) rc2d::net::appendCommand(out, c);
        benchmark::DoNotOptimize(out);
    }
    state.SetItemsProcessed(state.iterations());
}

}  // namespace

BENCHMARK(BM_SeeWide_Variant);
BENCHMARK(BM_SeeWide_Into);
BENCHMARK(BM_SeeNarrow_Variant);
BENCHMARK(BM_SeeNarrow_Into);
BENCHMARK(BM_SenseBody_Variant);
BENCHMARK(BM_SenseBody_Into);
BENCHMARK(BM_SerializeCycleCommands);
BENCHMARK_MAIN();
