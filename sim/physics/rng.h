// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <random>

namespace rc2d::physics {

/// The injected random source of the physics model. One per environment, seeded explicitly
/// (seedFor(seed, env_id)); there is no global generator. uniform() follows the server's
/// drand(): it swaps reversed bounds and returns the midpoint WITHOUT drawing when the range is
/// narrower than 1e-10, so noise-free runs consume no random numbers (random.h in rcssserver).
class Rng {
public:
    explicit Rng(std::uint64_t seed = 0) : engine_(seed) {}

    /// A seed for environment env_id derived from a run seed (splitmix64 of both), so
    /// parallel workers get independent, reproducible streams.
    static std::uint64_t seedFor(std::uint64_t seed, std::uint64_t env_id) {
        std::uint64_t z = seed * 0x9E3779B97F4A7C15ULL + env_id + 0x632BE59BD9B4E019ULL;
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
        return z ^ (z >> 31);
    }

    /// Uniform in [a, b) with the server's drand() conventions (see class comment).
    double uniform(double a, double b) {
        if (a > b) std::swap(a, b);
        if (b - a < 1e-10) return 0.5 * (a + b);
        return std::uniform_real_distribution<double>(a, b)(engine_);
    }

    /// true with probability p (p <= 0: false, p >= 1: true, no draw in either case).
    bool bernoulli(double p) {
        if (p <= 0.0) return false;
        if (p >= 1.0) return true;
        return std::uniform_real_distribution<double>(0.0, 1.0)(engine_) < p;
    }

    /// The raw engine, for shuffles.
    std::mt19937_64& engine() { return engine_; }

private:
    std::mt19937_64 engine_;
};

}  // namespace rc2d::physics
