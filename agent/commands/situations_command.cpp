// SPDX-License-Identifier: MIT
// `rc2d situations --count N --seed S --out FILE`: draws a set of intercept start situations
// from the canonical distribution (docs/intercept-benchmark.md) and writes it as JSON Lines.
#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>

#include "agent/cli.h"
#include "agent/subcommand.h"
#include "learning/situations.h"

namespace {

struct SituationsArgs {
    int count = 1000;
    std::uint64_t seed = 1;
    std::string out;
};

std::function<int()> setupSituations(CLI::App& app) {
    auto args = std::make_shared<SituationsArgs>();
    app.add_option("--count", args->count, "number of situations")
        ->check(rc2d::agent::integerIn(1, 10'000'000));
    app.add_option("--seed", args->seed, "generator seed")->check(rc2d::agent::integerAtLeast(0));
    app.add_option("--out", args->out, "output JSON Lines file")->required();
    return [args] {
        const auto sp = rc2d::params::ServerParams::v19Defaults();
        const auto set = rc2d::learn::generateSituations(args->count, args->seed, sp);
        const auto written = rc2d::learn::writeSituations(args->out, set);
        if (!written) return rc2d::agent::fail("situations", written.error().describe(), 1);
        std::cout << "wrote " << set.size() << " situations (seed " << args->seed << ") to "
                  << args->out << '\n';
        return 0;
    };
}

const bool kRegistered = rc2d::agent::registerSubcommand(
    {"situations", "Draw intercept start situations from the canonical distribution (JSONL)",
     setupSituations});

}  // namespace
