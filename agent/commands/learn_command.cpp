// SPDX-License-Identifier: MIT
// `rc2d learn --config FILE --out DIR [--resume]`: trains a learnt intercept value function
// (TD(1) or fitted value iteration, optional shaping / active learning / weak-region
// sampling), with a progress bar, held-out evaluation, atomic checkpoints and curve.csv.
#include <CLI/CLI.hpp>

#include <nlohmann/json.hpp>

#include <fstream>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "agent/subcommand.h"
#include "learning/situations.h"
#include "learning/trainer.h"

namespace {

struct LearnOptions {
    std::string config;
    std::string out;
    bool resume = false;
    long long stop_after = -1;
    bool quiet = false;
    int threads = 0;
    int sample_starts = 0;
    std::string starts_out;
};

// Writes n training starts as the config's sampler draws them (no training), each with its
// difficulty A, for scripts/plot_start_distribution.py.
int writeStarts(const rc2d::learn::TrainConfig& cfg, int n, const std::string& path) {
    auto model = rc2d::physics::Model::withDefaultType(rc2d::params::ServerParams::v19Defaults()).noiseFree();
    rc2d::learn::StartSampler sampler(cfg.sampler, model);
    std::ofstream out(path);
    if (!out) throw std::runtime_error("cannot write " + path);
    for (int i = 0; i < n; ++i) {
        int kind = 0;
        const auto s = sampler.draw(cfg.seed, static_cast<std::uint64_t>(i), &kind);
        auto j = nlohmann::json::parse(rc2d::learn::situationToJson(s));
        j["difficulty_a"] = rc2d::learn::difficultyA(model, s);
        j["start_kind"] = kind;
        out << j.dump() << "\n";
    }
    return 0;
}

std::function<int()> setupLearn(CLI::App& app) {
    auto o = std::make_shared<LearnOptions>();
    app.add_option("--config", o->config, "Training config (TOML, see config/learn/)")->required();
    app.add_option("--out", o->out, "Run directory (checkpoints, curve.csv, models); required to train");
    app.add_flag("--resume", o->resume, "Continue the run in --out from its last checkpoint");
    app.add_option("--stop-after-episodes", o->stop_after,
                   "Stop after the first checkpoint at or past this many episodes (as if killed)");
    app.add_option("--threads", o->threads, "Override the config's thread count (changes results)");
    app.add_flag("--quiet", o->quiet, "No progress bar");
    app.add_option("--sample-starts", o->sample_starts,
                   "Only write this many training starts (with difficulty A) to --starts-out");
    app.add_option("--starts-out", o->starts_out, "JSONL file for --sample-starts");
    return [o] {
        try {
            auto cfg = rc2d::learn::loadTrainConfig(o->config);
            if (o->threads > 0) cfg.threads = o->threads;
            if (o->sample_starts > 0) return writeStarts(cfg, o->sample_starts, o->starts_out);
            if (o->out.empty()) throw std::runtime_error("--out DIR is required to train");
            rc2d::learn::TrainRunOptions ro;
            ro.out_dir = o->out;
            ro.resume = o->resume;
            ro.stop_after_episodes = o->stop_after;
            ro.progress = !o->quiet;
            rc2d::learn::Trainer t(std::move(cfg), ro);
            const int rc = t.run();
            const auto& st = t.state();
            std::cout << "episodes " << st.episodes << ", iterations " << st.iteration
                      << ", wall " << st.wall_s << " s, best held-out mean " << st.best_eval
                      << " (iteration " << st.best_iteration << "), MB on the held-out set "
                      << t.heldoutMbMean() << "\n";
            return rc;
        } catch (const std::exception& e) {
            std::cerr << "rc2d learn: " << e.what() << "\n";
            return 1;
        }
    };
}

const bool kRegistered = rc2d::agent::registerSubcommand(
    {"learn", "Train a learnt intercept value function (config/learn/*.toml)", setupLearn});

}  // namespace
