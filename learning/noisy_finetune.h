// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>

#include "valuefn/value_function.h"
#include "skills/intercept/learnt_policy.h"

namespace rc2d::learn {

/// Fine-tuning a learnt intercept value under the server's default noise (issue 17): the
/// value is refitted, warm from its current weights, to MB's expected cycles under the noise
/// (each label the mean of `label_rollouts` noisy MB episodes), on the states where the learnt
/// lookahead acts and decides: the states of noisy episodes of the greedy policy over the value
/// (epsilon-greedy), and one noisy successor of each of its `contenders` best-ranked actions.
/// The greedy lookahead over the refitted value is then one policy-improvement step over MB
/// under the noise. Units: situations, episodes, cycles.
struct NoisyFinetuneConfig {
    int starts = 2000;          ///< training situations (canonical distribution, own seed)
    std::uint64_t seed = 11;    ///< situations, exploration, noise and labels derive from it
    double epsilon = 0.1;       ///< random action share of the behaviour episodes
    int contenders = 4;         ///< labelled successors per visited state (best noise-free Q first)
    int label_rollouts = 4;     ///< noisy MB episodes averaged per label
    int epochs = 150;           ///< RPROP epochs of the refit
    int threads = 2;
};

/// What a fine-tune did.
struct NoisyFinetuneReport {
    std::size_t states = 0;  ///< labelled states
    double label_mean = 0.0; ///< cycles
    double initial_mse = 0.0, final_mse = 0.0;  ///< against the labels, cycles^2
};

/// Refits v in place (see NoisyFinetuneConfig); `actions` is the model's action set.
/// Deterministic for a given config and thread count of 1 or more (per-index seeds).
NoisyFinetuneReport fineTuneUnderNoise(valuefn::ValueFunction& v, const skills::LearntActionConfig& actions,
                                       const NoisyFinetuneConfig& cfg);

/// Mean cycles of `n` noisy MB episodes from s (the episode limit on failure), episode r drawing
/// from Rng(seedFor(seed, r)); MB plans in `noise_free`, the world steps in `model`.
double meanNoisyMbCycles(const physics::Model& model, const physics::Model& noise_free,
                         const skills::SimState& s, int n, std::uint64_t seed);

}  // namespace rc2d::learn
