// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include "skills/intercept/intercept_policy.h"
#include "sim/physics/model.h"

namespace rc2d::skills {

/// Options of the per-cycle arbiter.
struct AutoConfig {
    int horizon = 60;            ///< cycles each candidate is rolled forward at most
    double max_dist = 40.0;      ///< m, the learnt model's training domain (valuefn ranges)
    double max_player_speed = 0.6;  ///< m/cycle per component, ditto
    double max_ball_speed = 3.0;    ///< m/cycle per component, ditto
};

/// The per-cycle arbiter `auto`: each cycle it rolls the model-based policy (mb or omni) and
/// the learnt policy forward through the noise-free physics model from the current state and
/// acts with the one that makes the ball kickable sooner (ties go to the model-based one). It
/// falls back to the model-based policy when no learnt policy is given (missing model file or
/// load failure) or when the state is outside the learnt model's training domain.
/// Each candidate has two instances: one that acts, one that is rolled out, so a stateful
/// policy's acting state is never disturbed by the what-if rollouts.
class AutoPolicy final : public InterceptPolicy {
public:
    AutoPolicy(std::unique_ptr<InterceptPolicy> base_act, std::unique_ptr<InterceptPolicy> base_roll,
               std::unique_ptr<InterceptPolicy> learnt_act,
               std::unique_ptr<InterceptPolicy> learnt_roll, AutoConfig cfg = {},
               std::string learnt_status = "ok");

    std::string name() const override { return "auto"; }
    void reset() override;
    InterceptDecision decide(const InterceptContext& ctx) override;

    /// True when the state lies inside the learnt model's domain.
    bool inLearntDomain(const InterceptContext& ctx) const;
    /// Why the learnt candidate is (not) available: "ok" or the load error.
    const std::string& learntStatus() const { return learnt_status_; }
    /// How often each candidate was chosen ("mb", "learnt", "fallback_domain", "fallback_missing").
    const std::map<std::string, std::int64_t>& choices() const { return choices_; }

private:
    int rolloutCycles(InterceptPolicy& p, const InterceptContext& ctx);
    const physics::Model& noiseFree(const physics::Model& m);

    std::unique_ptr<InterceptPolicy> base_act_, base_roll_, learnt_act_, learnt_roll_;
    AutoConfig cfg_;
    std::string learnt_status_;
    std::map<std::string, std::int64_t> choices_;
    physics::Model nf_;
    const physics::Model* nf_source_ = nullptr;
};

/// Builds `auto` from factory options: base=mb|omni (default mb), model=<file> (default
/// defaultLearntModelPath()), horizon=<cycles>. A missing or unreadable model is not an error:
/// the arbiter then always uses the base policy (learntStatus() says why).
std::unique_ptr<InterceptPolicy> makeAutoPolicy(const std::map<std::string, std::string>& options);

}  // namespace rc2d::skills
