// SPDX-License-Identifier: MIT
// `rc2d solocheck [--handshake FILE] [--episodes N] [--seed N] [--noise off|on]`: the intercept's
// specialised step (physics::stepSolo) against the general physics::step on random states and
// commands, bit for bit (physics::checkSoloStep). Exit 0 if every step agrees, 1 if any differs,
// 2 for bad options or an unreadable handshake.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <string>

#include "agent/cli.h"
#include "agent/subcommand.h"
#include "sim/physics/solo_check.h"
#include "sim/trace/trace.h"

namespace {

struct Options {
    std::string handshake;
    int episodes = 100000;
    std::uint64_t seed = 1;
    std::string noise = "off";
};

int runSolocheck(const Options& o) {
    using rc2d::physics::Model;
    Model model = Model::withDefaultType(rc2d::params::ServerParams::v19Defaults());
    if (!o.handshake.empty()) {
        auto hs = rc2d::trace::loadHandshake(o.handshake);
        if (!hs) return rc2d::agent::fail("solocheck", hs.error().inFile(o.handshake).describe());
        const auto& h = *hs;
        model = Model::withTypes(h.server, h.types);
    }
    if (o.noise == "off") model = model.noiseFree();
    const auto rep = rc2d::physics::checkSoloStep(model, o.seed, o.episodes);
    std::printf("solocheck: %d episodes, %zu player types, noise %s, seed %llu\n", o.episodes, model.types.size(),
                o.noise.c_str(), static_cast<unsigned long long>(o.seed));
    std::printf("steps %d (ball-player collisions %d, goal posts %d), mismatches %d\n", rep.steps, rep.collisions,
                rep.posts, rep.mismatches);
    if (!rep.first.empty()) std::printf("first mismatch: %s\n", rep.first.c_str());
    std::printf("%s\n", rep.ok() ? "PASS" : "FAIL");
    return rep.ok() ? 0 : 1;
}

std::function<int()> setupSolocheck(CLI::App& app) {
    auto opts = std::make_shared<Options>();
    app.add_option("--handshake", opts->handshake,
                   "player handshake whose server_param and player_type lines make the model "
                   "(default: v19 defaults, the default type only)")
        ->check(rc2d::agent::nonEmptyFile());
    app.add_option("--episodes", opts->episodes, "random starts, each stepped up to 30 cycles")
        ->check(rc2d::agent::integerIn(1, 100000000));
    app.add_option("--seed", opts->seed, "seed of the random states and commands")
        ->check(rc2d::agent::integerAtLeast(0));
    app.add_option("--noise", opts->noise, "off: the noise-free model (the intercept's case); on: the model's noise")
        ->check(CLI::IsMember({"off", "on"}));
    return [opts] { return runSolocheck(*opts); };
}

const bool kRegistered = rc2d::agent::registerSubcommand(
    {"solocheck", "Check the intercept's specialised physics step against the general one, bit for bit",
     setupSolocheck});

}  // namespace
