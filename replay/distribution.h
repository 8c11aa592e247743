// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace rc2d::replay {

/// Summary of a sample of non-negative errors (or cycle counts).
struct Distribution {
    std::size_t n = 0;
    double mean = 0.0;
    double median = 0.0;
    double p90 = 0.0;
    double p99 = 0.0;
    double max = 0.0;
    /// Share of samples within a per-sample bound (e.g. the server's noise limit); none when
    /// no bound applies.
    std::optional<double> within_bound;
};

/// Summarises samples (sorted in place). bounds, if not empty, holds one bound per sample.
Distribution summarize(std::vector<double>& samples, const std::vector<double>& bounds = {});

}  // namespace rc2d::replay
