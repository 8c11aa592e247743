// SPDX-License-Identifier: MIT
#include "replay/distribution.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace rc2d::replay {

Distribution summarize(std::vector<double>& samples, const std::vector<double>& bounds) {
    Distribution d;
    d.n = samples.size();
    if (d.n == 0) return d;
    if (!bounds.empty()) {
        std::size_t inside = 0;
        for (std::size_t i = 0; i < samples.size() && i < bounds.size(); ++i) {
            if (samples[i] <= bounds[i]) ++inside;
        }
        d.within_bound = static_cast<double>(inside) / static_cast<double>(d.n);
    }
    std::sort(samples.begin(), samples.end());
    d.mean = std::accumulate(samples.begin(), samples.end(), 0.0) / static_cast<double>(d.n);
    // Nearest-rank quantiles: the value of the ceil(q*n)-th smallest sample.
    auto q = [&](double p) {
        const auto rank = static_cast<std::size_t>(std::ceil(p * static_cast<double>(d.n)));
        return samples[std::clamp<std::size_t>(rank, 1, d.n) - 1];
    };
    d.median = q(0.5);
    d.p90 = q(0.9);
    d.p99 = q(0.99);
    d.max = samples.back();
    return d;
}

}  // namespace rc2d::replay
