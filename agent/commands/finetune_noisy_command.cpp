// SPDX-License-Identifier: MIT
// `rc2d finetune-noisy --model IN --out OUT`: refits a learnt intercept model under the
// server's default noise (learning/noisy_finetune.h) and writes it as a new model file, the
// action set and metadata of IN kept. The shipped noisy model was made by
//   rc2d finetune-noisy --model models/learnt_intercept.rc2dv --out models/learnt_intercept_noisy.rc2dv
#include <CLI/CLI.hpp>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>

#include "agent/cli.h"
#include "agent/subcommand.h"
#include "learning/noisy_finetune.h"
#include "valuefn/value_file.h"
#include "skills/intercept/learnt_policy.h"

namespace {

struct FinetuneArgs {
    std::string model, out;
    rc2d::learn::NoisyFinetuneConfig cfg;
};

std::function<int()> setupFinetune(CLI::App& app) {
    auto a = std::make_shared<FinetuneArgs>();
    namespace ag = rc2d::agent;
    app.add_option("--model", a->model, "learnt model to start from (.rc2dv)")->required()->check(ag::nonEmptyFile());
    app.add_option("--out", a->out, "model file to write")->required();
    app.add_option("--starts", a->cfg.starts, "training situations")->check(ag::integerIn(1, 1'000'000));
    app.add_option("--seed", a->cfg.seed, "seed of situations, exploration, noise and labels")
        ->check(ag::integerAtLeast(0));
    app.add_option("--epsilon", a->cfg.epsilon, "random action share of the behaviour episodes")
        ->check(ag::numberIn(0.0, 1.0));
    app.add_option("--contenders", a->cfg.contenders, "labelled successors per visited state")
        ->check(ag::integerIn(0, 100));
    app.add_option("--rollouts", a->cfg.label_rollouts, "noisy MB episodes per label")->check(ag::integerIn(1, 1000));
    app.add_option("--epochs", a->cfg.epochs, "RPROP epochs of the refit")->check(ag::integerIn(0, 100000));
    app.add_option("--threads", a->cfg.threads, "worker threads (results do not depend on it)")
        ->check(ag::integerIn(1, 256));
    return [a] {
        auto loaded = rc2d::valuefn::loadValue(a->model);
        if (!loaded) return ag::fail("finetune-noisy", loaded.message());
        auto actions = rc2d::skills::parseLearntMetadata(loaded.value().metadata);
        if (!actions) return ag::fail("finetune-noisy", a->model + ": " + actions.message());
        if (loaded.value().value->inputDim() != 6)
            return ag::fail("finetune-noisy", a->model + ": value function is not 6-D");
        const auto t0 = std::chrono::steady_clock::now();
        const auto rep = rc2d::learn::fineTuneUnderNoise(*loaded.value().value, actions.value(), a->cfg);
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const std::string note = "noisy fine-tune of " + std::filesystem::path(a->model).filename().string() + " (starts " + std::to_string(a->cfg.starts) +
                                 " seed " + std::to_string(a->cfg.seed) + " contenders " +
                                 std::to_string(a->cfg.contenders) + " rollouts " +
                                 std::to_string(a->cfg.label_rollouts) + " epochs " +
                                 std::to_string(a->cfg.epochs) + ")";
        const auto saved =
            rc2d::valuefn::saveValue(a->out, *loaded.value().value, rc2d::skills::learntMetadata(actions.value(), note));
        if (!saved) return ag::fail("finetune-noisy", saved.message(), 1);
        std::cout << "wrote " << a->out << ": " << rep.states << " labelled states, label mean "
                  << rep.label_mean << " cycles, fit mse " << rep.initial_mse << " -> " << rep.final_mse
                  << ", " << wall << " s\n";
        return 0;
    };
}

const bool kRegistered = rc2d::agent::registerSubcommand(
    {"finetune-noisy", "Refit a learnt intercept model to MB's expected cycles under the server's noise",
     setupFinetune});

}  // namespace
