// SPDX-License-Identifier: MIT
// `rc2d eval --situations FILE --policy NAME|all ...`: runs intercept episodes exactly as
// docs/intercept-benchmark.md defines them and reports mean, standard error, median,
// failures, the paired difference to mb and the decision time per cycle.
#include <CLI/CLI.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "agent/cli.h"
#include "agent/subcommand.h"
#include "learning/evaluation.h"
#include "learning/situations.h"
#include "skills/intercept/learnt_policy.h"
#include "valuefn/value_file.h"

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
    bool seeds_given = false;  ///< --seeds on the command line (it only applies with noise)
};

using rc2d::agent::fail;
using rc2d::agent::warn;

/// Policies that read a learnt model (the `model` option).
bool usesModel(const std::string& name) { return name == "learnt" || name == "auto"; }

/// The learnt model a spec of `learnt` or `auto` will load.
std::string modelOf(const skills::PolicySpec& spec) {
    const auto it = spec.options.find("model");
    return it != spec.options.end() ? it->second : skills::defaultLearntModelPath();
}

/// "run NAME iteration N episodes E" from a learnt model's metadata, or "" if there is none.
std::string modelNote(const std::string& path) {
    const auto v = rc2d::valuefn::loadValue(path);
    if (!v) return {};
    std::istringstream in(v.value().metadata);
    for (std::string line; std::getline(in, line);)
        if (line.rfind("note ", 0) == 0) return line.substr(5);
    return {};
}

int runEval(const EvalArgs& a) {
    auto set = learn::readSituations(a.situations);
    if (!set) return fail("eval", set.error().describe());
    std::vector<learn::Situation> situations = std::move(set->situations);
    if (a.limit > 0 && static_cast<std::size_t>(a.limit) < situations.size())
        situations.resize(static_cast<std::size_t>(a.limit));

    learn::EvalSettings settings;
    settings.noise = a.noise == "on";
    settings.seeds = a.seeds;
    settings.action_set =
        a.action_set == "modern" ? skills::ActionSet::Modern : skills::ActionSet::Classic;
    settings.threads = a.threads;
    if (a.seeds_given && !settings.noise)
        warn("eval", "--seeds " + std::to_string(a.seeds) +
                         " has no effect with --noise off (noise-free episodes are the same for every seed)");

    std::vector<skills::PolicySpec> specs;
    try {
        if (a.policy == "all") {
            specs = skills::defaultComparisonSpecs();
            specs.push_back({"oracle", {}});
            // The learnt policy (shipped model or --model) and the per-cycle arbiter join the
            // table. A --model that does not load is an error; without --model a shipped model
            // that does not load leaves the two rows out with a warning.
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
                if (!a.model.empty()) return fail("eval", "--model " + a.model + ": " + e.what());
                warn("eval", std::string("no learnt and auto rows: the shipped model does not load (") +
                                 e.what() + ")");
            }
        } else {
            specs.push_back(skills::parsePolicySpec(a.policy));
            auto& spec = specs.back();
            if (!a.model.empty()) {
                if (usesModel(spec.name)) {
                    if (spec.options.count("model") && spec.options["model"] != a.model)
                        return fail("eval", "--model " + a.model + " and " + a.policy +
                                                " name two different models");
                    spec.options["model"] = a.model;
                } else {
                    warn("eval", "--model " + a.model + " is not used: policy " + spec.name +
                                     " has no learnt model (learnt and auto have one)");
                }
            }
        }
        for (const auto& s : specs) {
            (void)skills::makeInterceptPolicy(s);  // validate early
            // auto falls back to its base policy when its model does not load; in an
            // evaluation that would be a silently different row.
            if (s.name == "auto") {
                const auto m = skills::LearntPolicy::fromFile(modelOf(s));
                if (!m) return fail("eval", "policy " + s.str() + ": " + m.message());
            }
        }
    } catch (const std::invalid_argument& e) {
        return fail("eval", e.what());
    }

    // An output that cannot be written is an error before the runs, not after them.
    std::ofstream per_situation;
    if (!a.per_situation.empty()) {
        per_situation.open(a.per_situation);
        if (!per_situation) return fail("eval", "cannot write " + a.per_situation);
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

    if (per_situation.is_open()) {
        for (const auto& r : runs) per_situation << learn::perSituationJsonl(r);
        if (!per_situation.flush()) return fail("eval", "cannot write " + a.per_situation, 1);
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
              << a.action_set << "\n";
    // A row with a model file is named without its path (which would break the table's columns)
    // and the line below the table says which model it is: a row alone does not tell, and with
    // --policy all --action-set modern it is not the default model but the modern-trained one.
    std::vector<learn::EvalSummary> shown = rows;
    std::map<std::string, bool> models;  // path -> named by a model option (rows marked *)
    for (std::size_t i = 0; i < specs.size(); ++i) {
        if (!usesModel(specs[i].name)) continue;
        skills::PolicySpec named = specs[i];
        const bool option = named.options.erase("model") > 0;
        models[modelOf(specs[i])] |= option;
        if (option) shown[i].policy = named.str() + "*";
    }
    std::cout << learn::formatTable(shown);
    for (const auto& [m, starred] : models) {
        const std::string note = modelNote(m);
        std::cout << "learnt model" << (starred ? " (*)" : "") << ": " << m << (note.empty() ? "" : " (" + note + ")");
        if (a.policy == "all" && a.model.empty() && a.action_set == "modern" &&
            m != skills::defaultLearntModelPath())
            std::cout << "; trained with the modern action set, not the default model "
                      << skills::defaultLearntModelPath() << " (--model to use that one here)";
        std::cout << "\n";
    }
    int violations = 0;
    for (const auto& r : rows) violations += r.action_violations;
    if (violations > 0) std::cout << "WARNING: " << violations << " commands outside the action set\n";
    return 0;
}

std::function<int()> setupEval(CLI::App& app) {
    using rc2d::agent::integerIn;
    auto a = std::make_shared<EvalArgs>();
    app.add_option("--situations", a->situations, "situation set (JSON Lines)")->required();
    app.add_option("--policy", a->policy,
                   "policy spec name[:k=v,...] (mb, cmu, newton, omni, oracle, learnt, auto) or all");
    app.add_option("--model", a->model,
                   "model file for the learnt and auto policies (ignored with a warning by others)");
    app.add_option("--noise", a->noise, "noise off|on")->check(CLI::IsMember({"off", "on"}));
    auto* seeds = app.add_option("--seeds", a->seeds, "noise seeds (noise on)")->check(integerIn(1, 1000));
    app.add_option("--action-set", a->action_set, "classic|modern")
        ->check(CLI::IsMember({"classic", "modern"}));
    app.add_flag("--json", a->json, "one JSON object on stdout");
    app.add_option("--per-situation", a->per_situation, "write one JSON line per situation");
    app.add_option("--threads", a->threads, "worker threads (results do not depend on it)")
        ->check(integerIn(1, 256));
    app.add_option("--limit", a->limit, "use only the first N situations")
        ->check(rc2d::agent::integerAtLeast(1));
    return [a, seeds] {
        a->seeds_given = seeds->count() > 0;
        return runEval(*a);
    };
}

const bool kRegistered = rc2d::agent::registerSubcommand(
    {"eval", "Evaluate intercept policies on a situation set (docs/intercept-benchmark.md)",
     setupEval});

}  // namespace
