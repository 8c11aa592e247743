// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <optional>

#include "net/protocol/messages.h"
#include "sim/pitch/landmarks.h"

namespace rc2d::wm {

/// A pose belief in the own frame: position (m), head direction (rad, absolute = body + neck)
/// and the 3x3 covariance of (x, y, head) in row-major order (m², m·rad, rad²).
struct PoseEstimate {
    Vec2 pos;
    double head_rad = 0.0;
    std::array<double, 9> cov{};
    int flags_used = 0;     ///< identified flags/goals that entered the fit
    bool line_used = false; ///< a pitch line constrained the head direction

    /// Variance of the position along x plus along y (m²).
    double posVariance() const { return cov[0] + cov[4]; }
    /// Variance of the head direction (rad²).
    double headVariance() const { return cov[8]; }
};

/// Self localisation from one see message: a weighted Gauss-Newton fit of (x, y, head) to
/// every identified flag and goal (distance and direction), the pitch line (head direction and
/// distance) and, if given, the predicted pose as a prior. The weights are the quantisation
/// errors of rcssserver's default see (rcssserver-model.md §9.2-9.3): flag distances are
/// exp-quantised with quantize_step_l then rounded to 0.1 m, directions rounded to 1°.
class SelfLocalizer {
public:
    explicit SelfLocalizer(const Landmarks& landmarks, double quantize_step_l = 0.01)
        : landmarks_(landmarks), qstep_l_(quantize_step_l) {}

    /// The pose at the see's time, or nullopt if the see holds too little (no identified
    /// landmark and no prior, or one landmark without a line and without a prior).
    std::optional<PoseEstimate> localize(const net::See& see,
                                         const std::optional<PoseEstimate>& prior) const;

private:
    Landmarks landmarks_;
    double qstep_l_;
};

}  // namespace rc2d::wm
