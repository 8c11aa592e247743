// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <functional>  // kept for the includers that rely on it
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "skills/intercept/intercept_policy.h"

namespace rc2d::skills {

/// Options of one policy, key=value strings (e.g. {"eps_deg", "5"}); "model" names a file.
using PolicyOptions = std::map<std::string, std::string>;

/// A policy name with its options, as written on the command line: "mb", "mb:eps_deg=5",
/// "learnt:model=out/v.bin".
struct PolicySpec {
    std::string name;
    PolicyOptions options;
    /// The spec back as a string (name[:k=v,...]).
    std::string str() const;
};

/// One option value of a policy spec (start-up only): an integer in [lo, hi], a finite number in
/// [lo, hi], or a 64-bit seed. Anything else throws std::invalid_argument naming `who` (e.g.
/// "auto", "policy mb") and the key.
int intOption(const std::string& who, const std::string& key, const std::string& value, int lo, int hi);
double numberOption(const std::string& who, const std::string& key, const std::string& value,
                    double lo = -std::numeric_limits<double>::infinity(),
                    double hi = std::numeric_limits<double>::infinity());
std::uint64_t seedOption(const std::string& who, const std::string& key, const std::string& value);

/// Parses "name[:key=value[,key=value...]]". Throws std::invalid_argument on a malformed spec
/// (start-up only).
PolicySpec parsePolicySpec(const std::string& text);

/// Makes a policy by name. Built-ins: mb (options eps_deg=<deg> for a fixed tolerance,
/// default the Brainstormers max(0.3 rad, asin(1/d))), cmu, newton (same eps option), omni,
/// oracle (seeds=a+b+... or none; default: every spec in defaultComparisonSpecs()). Throws
/// std::invalid_argument for an unknown name or option (start-up only, never in the cycle).
std::unique_ptr<InterceptPolicy> makeInterceptPolicy(const std::string& name,
                                                     const PolicyOptions& options = {});
/// Same from a parsed spec.
std::unique_ptr<InterceptPolicy> makeInterceptPolicy(const PolicySpec& spec);

/// Every name makeInterceptPolicy accepts, from its one name table.
std::vector<std::string> interceptPolicyNames();

/// The non-oracle policies of `rc2d eval --policy all` and the oracle's default seeds:
/// mb, mb:eps_deg=5, cmu, newton, omni.
std::vector<PolicySpec> defaultComparisonSpecs();

}  // namespace rc2d::skills
