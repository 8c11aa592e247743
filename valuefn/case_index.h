// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <memory>
#include <span>
#include <vector>

namespace rc2d::valuefn {

/// Exact k-nearest-neighbour search over a growing set of points in R^d, ordered by (squared
/// Euclidean distance, insertion index): the same answer, bit for bit and ties included, as a
/// linear scan that keeps the first of equal distances. A nanoflann KD-tree holds the points up
/// to the last rebuild; points added since are scanned linearly until the tail is long enough
/// to pay for a rebuild. The distance is summed in coordinate order, as the scan does.
class CaseIndex {
public:
    static constexpr int kMaxK = 32;

    explicit CaseIndex(int dim);
    CaseIndex(const CaseIndex& o);
    CaseIndex& operator=(const CaseIndex& o);
    ~CaseIndex();

    /// Replaces every point by `points` (row-major, dim per point) and rebuilds the tree.
    void assign(std::span<const double> points);
    /// Appends one point (index size() before the call).
    void add(std::span<const double> p);
    std::size_t size() const { return points_.size() / static_cast<std::size_t>(dim_); }
    int dim() const { return dim_; }
    /// Every point, row-major, in index order.
    std::span<const double> points() const { return points_; }

    /// The min(k, size(), kMaxK) nearest points to x in (distance², index) order: their squared
    /// distances in d2[] and indices in idx[]. Returns how many. Thread-safe for concurrent
    /// calls (no mutation, no allocation for d = 6).
    int nearest(std::span<const double> x, int k, double* d2, std::size_t* idx) const;

    /// How many queries nearestSharedPrefix answers per call, and the largest dim it serves.
    static constexpr int kMaxShared = 64;
    static constexpr int kMaxSharedDim = 64;
    /// nearest() for up to kMaxShared queries that agree in every coordinate but the last (the
    /// greedy lookahead's turn successors: only the body direction differs): query g is
    /// (prefix[0..dim-2], last[g]). Query g's answer goes to d2[g*kMaxK ...], idx[g*kMaxK ...],
    /// its count to counts[g]: the same answer as nearest() for that query, bit for bit, ties
    /// included. One pass over the points finds the candidate set C (the kShortlist points
    /// nearest to the shared part, at most T away in it); a query whose k-th distance² within C
    /// is below T has its answer in C (every other point is at least T away), the others go
    /// through nearest(). 2 <= dim <= kMaxSharedDim. No allocation; thread-safe like nearest().
    void nearestSharedPrefix(std::span<const double> prefix, std::span<const double> last, int k,
                             double* d2, std::size_t* idx, int* counts) const;
    /// Size of nearestSharedPrefix's candidate set.
    static constexpr int kShortlist = 64;

    /// The squared distance the search uses (coordinate order).
    static double dist2(const double* a, const double* b, int dim) {
        double s = 0.0;
        for (int j = 0; j < dim; ++j) {
            const double e = a[j] - b[j];
            s += e * e;
        }
        return s;
    }
    /// dist2 continued from the partial sum `pre` of the first coordinates: dist2(a, b, dim)
    /// == addSquare(dist2(a, b, dim - 1), a[dim-1] - b[dim-1]) bit for bit (the same additions
    /// in the same order).
    static double addSquare(double pre, double e) { return pre + e * e; }

private:
    struct Tree;
    void rebuild();

    int dim_;
    std::vector<double> points_;
    /// The same points by coordinate (cols_[j][i] = coordinate j of point i): the shared-prefix
    /// pass runs along them, several points per instruction.
    std::vector<std::vector<double>> cols_;
    std::size_t built_ = 0;  ///< points [0, built_) are in the tree
    std::unique_ptr<Tree> tree_;
};

}  // namespace rc2d::valuefn
