// SPDX-License-Identifier: MIT
// `rc2d eval --situations FILE --policy NAME|all ...`: runs intercept episodes exactly as
// docs/intercept-benchmark.md defines them and reports mean, standard error, median,
// failures, the paired difference to mb and the decision time per cycle.
#include <CLI/CLI.hpp>

#include <filesystem>

#include <fstream>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "agent/subcommand.h"
#include "learning/evaluation.h"
#include "learning/situations.h"
#include "skills/intercept/learnt_policy.h"

namespace {

namespace learn = rc2d::learn;
namespace skills = rc2d::skills;

struct EvalArgs {
    std::string situations;
    std::string policy = "mb";
    std::string model;
    std::string noise = "off";
    int seeds = 3;
    std::string action_set = "classic";
    bool json = false;
    std::string per_situation;
    int threads = 2;
    int limit = 0;
};

int runEval(const EvalArgs& a) {
    const learn::SituationSet set = learn::readSituations(a.situations);
    if (!set.ok()) {
        std::cerr << "rc2d eval: " << set.error << '\n';
        return 1;
    }
    std::vector<learn::Situation> situations = set.situations;
    if (a.limit > 0 && static_cast<std::size_t>(a.limit) < situations.size())
        situations.resize(static_cast<std::size_t>(a.limit));

    learn::EvalSettings settings;
    settings.noise = a.noise == "on";
    settings.seeds = a.seeds;
    settings.action_set =
        a.action_set == "modern" ? skills::ActionSet::Modern : skills::ActionSet::Classic;
    settings.threads = a.threads;

    std::vector<skills::PolicySpec> specs;
    try {
        if (a.policy == "all") {
            specs = skills::defaultComparisonSpecs();
            specs.push_back({"oracle", {}});
            // The learnt policy (shipped model or --model) and the per-cycle arbiter join the
            // table when a model loads; without one the table says so and goes on.
            skills::PolicySpec learnt{"learnt", {}};
            if (!a.model.empty()) {
                learnt.options["model"] = a.model;
            } else if (a.action_set == "modern") {
                // The shipped modern-trained model sits beside the classic one.
                const auto modern = std::filesystem::path(skills::defaultLearntModelPath())
                                        .replace_filename("learnt_intercept_modern.rc2dv");
                if (std::filesystem::exists(modern)) learnt.options["model"] = modern.string();
            }
            try {
                (void)skills::makeInterceptPolicy(learnt);
                specs.push_back(learnt);
                skills::PolicySpec arbiter{"auto", learnt.options};
                if (a.action_set == "modern") arbiter.options["base"] = "omni";
                specs.push_back(arbiter);
            } catch (const std::invalid_argument& e) {
                std::cerr << "rc2d eval: no learnt row (" << e.what() << ")\n";
            }
        } else {
            specs.push_back(skills::parsePolicySpec(a.policy));
            if (!a.model.empty()) specs.back().options["model"] = a.model;
        }
        for (const auto& s : specs) (void)skills::makeInterceptPolicy(s);  // validate early
    } catch (const std::invalid_argument& e) {
        std::cerr << "rc2d eval: " << e.what() << '\n';
        return 2;
    }

    // mb is the reference of every paired comparison: run it once, first.
    const skills::PolicySpec mb_spec{"mb", {}};
    const learn::PolicyRun mb_run = learn::runPolicy(mb_spec, situations, settings);
    std::vector<learn::EvalSummary> rows;
    std::vector<learn::PolicyRun> runs;
    for (const auto& spec : specs) {
        runs.push_back(spec.str() == mb_spec.str() ? mb_run
                                                   : learn::runPolicy(spec, situations, settings));
        rows.push_back(learn::summarize(runs.back(), &mb_run, settings));
    }

    if (!a.per_situation.empty()) {
        std::ofstream out(a.per_situation);
        for (const auto& r : runs) out << learn::perSituationJsonl(r);
        if (!out) {
            std::cerr << "rc2d eval: cannot write " << a.per_situation << '\n';
            return 1;
        }
    }
    if (a.json) {
        if (rows.size() == 1) {
            std::cout << learn::summaryToJson(rows[0]).dump() << '\n';
        } else {
            nlohmann::ordered_json j;
            j["situations"] = a.situations;
            j["results"] = nlohmann::ordered_json::array();
            for (const auto& r : rows) j["results"].push_back(learn::summaryToJson(r));
            std::cout << j.dump() << '\n';
        }
        return 0;
    }
    std::cout << "situations " << a.situations << " (n=" << situations.size() << "), noise "
              << (settings.noise ? "on" : "off") << ", seeds "
              << (settings.noise ? std::max(1, settings.seeds) : 1) << ", action set "
              << a.action_set << "\n"
              << learn::formatTable(rows);
    int violations = 0;
    for (const auto& r : rows) violations += r.action_violations;
    if (violations > 0) std::cout << "WARNING: " << violations << " commands outside the action set\n";
    return 0;
}

std::function<int()> setupEval(CLI::App& app) {
    auto a = std::make_shared<EvalArgs>();
    app.add_option("--situations", a->situations, "situation set (JSON Lines)")->required();
    app.add_option("--policy", a->policy,
                   "policy spec name[:k=v,...] (mb, cmu, newton, omni, oracle, ...) or all");
    app.add_option("--model", a->model, "model file for a learnt policy");
    app.add_option("--noise", a->noise, "noise off|on")->check(CLI::IsMember({"off", "on"}));
    app.add_option("--seeds", a->seeds, "noise seeds (noise on)")->check(CLI::PositiveNumber);
    app.add_option("--action-set", a->action_set, "classic|modern")
        ->check(CLI::IsMember({"classic", "modern"}));
    app.add_flag("--json", a->json, "one JSON object on stdout");
    app.add_option("--per-situation", a->per_situation, "write one JSON line per situation");
    app.add_option("--threads", a->threads, "worker threads (results do not depend on it)")
        ->check(CLI::PositiveNumber);
    app.add_option("--limit", a->limit, "use only the first N situations");
    return [a] { return runEval(*a); };
}

const bool kRegistered = rc2d::agent::registerSubcommand(
    {"eval", "Evaluate intercept policies on a situation set (docs/intercept-benchmark.md)",
     setupEval});

}  // namespace
