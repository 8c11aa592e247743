// SPDX-License-Identifier: MIT
#include "skills/intercept/intercept_factory.h"

#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "skills/intercept/auto_policy.h"
#include "skills/intercept/cmu_policy.h"
#include "skills/intercept/learnt_policy.h"
#include "skills/intercept/mb_policy.h"
#include "skills/intercept/newton_policy.h"
#include "skills/intercept/omni_policy.h"
#include "skills/intercept/oracle_policy.h"

namespace rc2d::skills {

namespace {

void rejectUnknown(const std::string& name, const PolicyOptions& options,
                   std::initializer_list<const char*> known) {
    for (const auto& [k, v] : options) {
        bool ok = false;
        for (const char* n : known) ok = ok || k == n;
        if (!ok) throw std::invalid_argument("policy " + name + ": unknown option '" + k + "'");
    }
}

TurnTolerance toleranceFrom(const std::string& name, const PolicyOptions& options) {
    TurnTolerance tol;  // Brainstormers variant
    if (auto it = options.find("eps_deg"); it != options.end()) {
        tol.brainstormers = false;
        tol.fixed_rad = geom::degToRad(numberOption("policy " + name, "eps_deg", it->second));
    }
    return tol;
}

}  // namespace

int intOption(const std::string& who, const std::string& key, const std::string& value, int lo, int hi) {
    int x = 0;
    const auto [ptr, ec] = std::from_chars(value.data(), value.data() + value.size(), x);
    if (value.empty() || ec != std::errc() || ptr != value.data() + value.size() || x < lo || x > hi)
        throw std::invalid_argument(who + ": option " + key + " needs an integer in " +
                                    std::to_string(lo) + ".." + std::to_string(hi) + ", got '" + value + "'");
    return x;
}

double numberOption(const std::string& who, const std::string& key, const std::string& value,
                    double lo, double hi) {
    double x = 0.0;
    const auto [ptr, ec] = std::from_chars(value.data(), value.data() + value.size(), x);
    if (value.empty() || ec != std::errc() || ptr != value.data() + value.size() ||
        !std::isfinite(x) || x < lo || x > hi) {
        std::ostringstream range;
        if (std::isfinite(lo) || std::isfinite(hi)) range << " in " << lo << ".." << hi;
        throw std::invalid_argument(who + ": option " + key + " needs a number" + range.str() +
                                    ", got '" + value + "'");
    }
    return x;
}

std::uint64_t seedOption(const std::string& who, const std::string& key, const std::string& value) {
    std::uint64_t x = 0;
    const auto [ptr, ec] = std::from_chars(value.data(), value.data() + value.size(), x);
    if (value.empty() || ec != std::errc() || ptr != value.data() + value.size())
        throw std::invalid_argument(who + ": option " + key + " needs a non-negative integer, got '" +
                                    value + "'");
    return x;
}

std::string PolicySpec::str() const {
    std::string s = name;
    char sep = ':';
    for (const auto& [k, v] : options) {
        s += sep + k + "=" + v;
        sep = ',';
    }
    return s;
}

PolicySpec parsePolicySpec(const std::string& text) {
    PolicySpec spec;
    const auto colon = text.find(':');
    spec.name = text.substr(0, colon);
    if (spec.name.empty()) throw std::invalid_argument("empty policy name in '" + text + "'");
    if (colon == std::string::npos) return spec;
    std::stringstream rest(text.substr(colon + 1));
    std::string item;
    while (std::getline(rest, item, ',')) {
        const auto eq = item.find('=');
        if (eq == std::string::npos || eq == 0)
            throw std::invalid_argument("policy option '" + item + "' is not key=value");
        spec.options[item.substr(0, eq)] = item.substr(eq + 1);
    }
    return spec;
}

std::vector<PolicySpec> defaultComparisonSpecs() {
    return {{"mb", {}}, {"mb", {{"eps_deg", "5"}}}, {"cmu", {}}, {"newton", {}}, {"omni", {}}};
}

namespace {

std::unique_ptr<InterceptPolicy> makeMb(const PolicyOptions& options) {
    rejectUnknown("mb", options, {"eps_deg"});
    const std::string label = options.count("eps_deg") ? "mb:eps_deg=" + options.at("eps_deg")
                                                       : "mb";
    return std::make_unique<MbPolicy>(toleranceFrom("mb", options), label);
}

std::unique_ptr<InterceptPolicy> makeCmu(const PolicyOptions& options) {
    rejectUnknown("cmu", options, {"eps_deg"});
    return std::make_unique<CmuPolicy>(toleranceFrom("cmu", options));
}

std::unique_ptr<InterceptPolicy> makeNewton(const PolicyOptions& options) {
    rejectUnknown("newton", options, {"eps_deg"});
    return std::make_unique<NewtonPolicy>(toleranceFrom("newton", options));
}

std::unique_ptr<InterceptPolicy> makeOmni(const PolicyOptions& options) {
    rejectUnknown("omni", options, {});
    return std::make_unique<OmniPolicy>();
}

std::unique_ptr<InterceptPolicy> makeOracle(const PolicyOptions& options) {
    const std::string name = "oracle";
    rejectUnknown(name, options, {"seeds", "max_turn_cycles", "theta_step_deg"});
    std::vector<PolicySpec> seed_specs = defaultComparisonSpecs();
    if (auto it = options.find("seeds"); it != options.end()) {
        seed_specs.clear();
        if (it->second != "none") {
            // '+' separates seeds inside one option value: seeds=mb+cmu
            std::stringstream ss(it->second);
            std::string one;
            while (std::getline(ss, one, '+')) seed_specs.push_back(parsePolicySpec(one));
        }
    }
    std::vector<std::unique_ptr<InterceptPolicy>> seeds;
    for (const auto& s : seed_specs) {
        if (s.name == "oracle") throw std::invalid_argument("the oracle cannot seed itself");
        seeds.push_back(makeInterceptPolicy(s));
    }
    OracleGrid grid;
    if (auto it = options.find("max_turn_cycles"); it != options.end())
        grid.max_turn_cycles = static_cast<int>(numberOption("policy " + name, it->first, it->second));
    if (auto it = options.find("theta_step_deg"); it != options.end())
        grid.theta_step_deg = numberOption("policy " + name, it->first, it->second);
    return std::make_unique<OraclePolicy>(std::move(grid), std::move(seeds));
}

/// The one name table: every policy makeInterceptPolicy knows, in interceptPolicyNames order.
/// learnt and auto are listed here, not self-registered: a static registration in a static
/// library is dropped by the linker from any binary that references nothing else in its file.
struct PolicyEntry {
    const char* name;
    std::unique_ptr<InterceptPolicy> (*make)(const PolicyOptions&);
};
const PolicyEntry kPolicies[] = {
    {"mb", makeMb},         {"cmu", makeCmu},       {"newton", makeNewton},
    {"omni", makeOmni},     {"oracle", makeOracle}, {"learnt", makeLearntPolicy},
    {"auto", makeAutoPolicy},
};

}  // namespace

std::unique_ptr<InterceptPolicy> makeInterceptPolicy(const std::string& name,
                                                     const PolicyOptions& options) {
    for (const PolicyEntry& e : kPolicies)
        if (name == e.name) return e.make(options);
    throw std::invalid_argument("unknown intercept policy '" + name + "'");
}

std::unique_ptr<InterceptPolicy> makeInterceptPolicy(const PolicySpec& spec) {
    return makeInterceptPolicy(spec.name, spec.options);
}

std::vector<std::string> interceptPolicyNames() {
    std::vector<std::string> names;
    for (const PolicyEntry& e : kPolicies) names.emplace_back(e.name);
    return names;
}

}  // namespace rc2d::skills
