// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <vector>

#include "sim/geom/vec2.h"

namespace rc2d::team {

using geom::Vec2;

/// A Delaunay triangulation of a fixed point set (Bowyer-Watson, built once at start-up) and
/// the barycentric weights of any query point: inside the convex hull those of its triangle,
/// outside them of the nearest point on the hull. Used to interpolate formation samples.
class Delaunay {
public:
    /// A query point as a convex combination of (up to) three of the input points.
    struct Weights {
        std::array<int, 3> index{0, 0, 0};   ///< input point indices
        std::array<double, 3> weight{1, 0, 0};  ///< non-negative, sum 1
    };

    /// Triangulates `points` (at least 3, not all collinear; duplicates are an error).
    /// Returns an empty triangulation when that fails (see valid()).
    explicit Delaunay(std::vector<Vec2> points);

    bool valid() const { return !triangles_.empty(); }
    const std::vector<Vec2>& points() const { return points_; }
    /// Triangles as index triples, counter-clockwise.
    const std::vector<std::array<int, 3>>& triangles() const { return triangles_; }

    /// The interpolation weights of p (m).
    Weights weights(Vec2 p) const;

private:
    std::vector<Vec2> points_;
    std::vector<std::array<int, 3>> triangles_;
    std::vector<std::array<int, 2>> hull_;  ///< convex hull edges (triangle edges used once)
};

}  // namespace rc2d::team
