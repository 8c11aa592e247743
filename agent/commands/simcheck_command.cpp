// SPDX-License-Identifier: MIT
// `rc2d simcheck --trace FILE.jsonl [--handshake FILE] [--json] [--seed N]`: replays a
// real-server physics trace through rc2d's physics model, record by record from the recorded
// `before` with the recorded command, and reports per quantity the maximum and mean absolute
// error against the recorded `after`. Exit 0 if every comparison is within the trace's print
// precision (trace/replay.cpp toleranceFor), 1 if any is not, 2 if the input is unreadable.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "agent/cli.h"
#include "agent/subcommand.h"
#include "sim/trace/replay.h"

namespace {

struct Options {
    std::string trace;
    std::string handshake;
    bool json = false;
    std::uint64_t seed = 1;
};

int runSimcheck(const Options& o) {
    using namespace rc2d::trace;
    using rc2d::agent::fail;
    auto loaded = loadTrace(o.trace);
    // "FILE:LINE: message", or "FILE: message" for an error about the whole file.
    if (!loaded) return fail("simcheck", loaded.error().inFile(o.trace).describe());
    const Trace& trace = *loaded;
    const std::string hs_path = o.handshake.empty() ? handshakePathFor(o.trace) : o.handshake;
    auto hs = loadHandshake(hs_path);
    if (!hs) return fail("simcheck", hs.error().inFile(hs_path).describe());
    const Handshake& h = *hs;
    for (const auto& r : trace.records) {
        auto known = [&](int type) { return type >= 0 && static_cast<std::size_t>(type) < h.types.size(); };
        bool ok = known(r.before.player.type);
        for (const auto& p : r.before.others) ok = ok && known(p.type);
        if (!ok)
            return fail("simcheck", o.trace + ":" + std::to_string(r.line) + ": a player type not in the handshake " +
                                        hs_path + " (" + std::to_string(h.types.size()) + " types)");
    }
    const auto model = rc2d::physics::Model::withTypes(h.server, h.types);
    const ReplayReport rep = replayTrace(trace, model, o.seed);
    if (o.json) {
        nlohmann::json j;
        j["trace"] = o.trace;
        j["records"] = rep.records;
        j["referees"] = trace.referees;
        j["ok"] = rep.ok();
        j["within_print_sensitivity"] = rep.within_print_sensitivity;
        for (std::size_t i = 0; i < kQuantityCount; ++i) {
            const auto q = static_cast<Quantity>(i);
            const auto& s = rep.stats[i];
            const Tolerance t = toleranceFor(q);
            j["quantities"][std::string(quantityName(q))] = {
                {"unit", std::string(quantityUnit(q))}, {"max_abs", s.max_abs},      {"mean_abs", s.mean()},
                {"steps", s.count},                     {"violations", s.violations}, {"worst_ratio", s.worst_ratio},
                {"worst_line", s.worst_line},           {"tol_abs", t.abs},          {"tol_rel", t.rel}};
        }
        std::cout << j.dump(1) << "\n";
    } else {
        std::printf("simcheck %s: %d records, referees %s\n", o.trace.c_str(), rep.records,
                    trace.referees ? "on" : "off");
        std::printf("%-11s %-8s %6s %11s %11s %10s %6s  %s\n", "quantity", "unit", "steps", "max_abs", "mean_abs",
                    "worst/tol", "line", "status");
        for (std::size_t i = 0; i < kQuantityCount; ++i) {
            const auto q = static_cast<Quantity>(i);
            const auto& s = rep.stats[i];
            std::printf("%-11s %-8s %6d %11.3e %11.3e %10.3f %6d  %s\n", std::string(quantityName(q)).c_str(),
                        std::string(quantityUnit(q)).c_str(), s.count, s.max_abs, s.mean(), s.worst_ratio,
                        s.worst_line, s.violations == 0 ? "ok" : "FAIL");
        }
        std::printf("tolerance per comparison: abs + 1e-5 x (magnitudes of the printed inputs and output)"
                    " = twice the 6-significant-digit print precision\n");
        std::printf("records beyond that but within their print sensitivity (inputs moved by their"
                    " rounding): %d\n", rep.within_print_sensitivity);
        std::printf("%s\n", rep.ok() ? "PASS" : "FAIL");
    }
    return rep.ok() ? 0 : 1;
}

std::function<int()> setupSimcheck(CLI::App& app) {
    auto opts = std::make_shared<Options>();
    app.add_option("--trace", opts->trace, "physics trace (JSON Lines, tests/data/physics format)")
        ->required()
        ->check(rc2d::agent::nonEmptyFile());
    app.add_option("--handshake", opts->handshake,
                   "player handshake with server_param and player_type lines "
                   "(default: <trace stem>_player_handshake.txt)");
    app.add_flag("--json", opts->json, "print the report as JSON");
    app.add_option("--seed", opts->seed, "seed of the model's random generator (noisy traces)")
        ->check(rc2d::agent::integerAtLeast(0));
    return [opts] { return runSimcheck(*opts); };
}

const bool kRegistered = rc2d::agent::registerSubcommand(
    {"simcheck", "Replay a real-server physics trace through the model and report the errors per quantity",
     setupSimcheck});

}  // namespace
