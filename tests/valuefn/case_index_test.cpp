// SPDX-License-Identifier: MIT
// The KD-tree kNN against brute force: sorted (distance², index) pairs, so exact ties must go
// to the lower index. Lattice coordinates make ties (and duplicate points) common.
#include "valuefn/case_index.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include "valuefn/case_base_value.h"

namespace rc2d::valuefn {
namespace {

std::vector<double> latticePoint(std::mt19937_64& g, int dim, int steps) {
    std::uniform_int_distribution<int> u(0, steps);
    std::vector<double> p(static_cast<std::size_t>(dim));
    for (double& v : p) v = u(g) / double(steps);
    return p;
}

/// The k nearest by brute force: every distance, summed in coordinate order, sorted by
/// (distance², index).
std::vector<std::pair<double, std::size_t>> bruteForce(const std::vector<std::vector<double>>& pts,
                                                       const std::vector<double>& x, int k) {
    std::vector<std::pair<double, std::size_t>> all;
    for (std::size_t i = 0; i < pts.size(); ++i) {
        double s = 0.0;
        for (std::size_t j = 0; j < x.size(); ++j) s += (pts[i][j] - x[j]) * (pts[i][j] - x[j]);
        all.emplace_back(s, i);
    }
    std::sort(all.begin(), all.end());
    all.resize(std::min<std::size_t>(all.size(), static_cast<std::size_t>(k)));
    return all;
}

void expectSame(const CaseIndex& index, const std::vector<std::vector<double>>& pts,
                const std::vector<double>& x, int k) {
    double d2[CaseIndex::kMaxK];
    std::size_t idx[CaseIndex::kMaxK];
    const int n = index.nearest(x, k, d2, idx);
    const auto want = bruteForce(pts, x, k);
    ASSERT_EQ(static_cast<std::size_t>(n), want.size());
    for (int j = 0; j < n; ++j) {
        EXPECT_EQ(idx[j], want[static_cast<std::size_t>(j)].second) << "rank " << j << " of " << pts.size();
        EXPECT_EQ(d2[j], want[static_cast<std::size_t>(j)].first) << "rank " << j;
    }
}

void growAndCompare(int dim, int steps, std::uint64_t seed) {
    std::mt19937_64 g(seed);
    CaseIndex index(dim);
    std::vector<std::vector<double>> pts;
    int ties_seen = 0;
    for (int i = 0; i < 1500; ++i) {
        pts.push_back(latticePoint(g, dim, steps));
        index.add(pts.back());
        if (i % 7 != 0) continue;  // queries at every stage of the tail and the tree
        for (int k : {1, 4, 9}) {
            const auto x = (i / 7) % 2 == 0 ? latticePoint(g, dim, steps) : latticePoint(g, dim, 4 * steps);
            expectSame(index, pts, x, k);
            const auto w = bruteForce(pts, x, std::min<int>(static_cast<int>(pts.size()), k + 1));
            for (std::size_t j = 1; j < w.size(); ++j) ties_seen += w[j].first == w[j - 1].first;
        }
    }
    EXPECT_GT(ties_seen, 100) << "the lattice must produce exact ties for this test to mean anything";
}

TEST(CaseIndex, SixDimensionalTreeEqualsBruteForceTiesIncluded) { growAndCompare(6, 3, 1); }
TEST(CaseIndex, RunTimeDimensionTreeEqualsBruteForceTiesIncluded) { growAndCompare(2, 6, 2); }

TEST(CaseIndex, AssignAndCopyKeepTheirOwnPoints) {
    std::mt19937_64 g(3);
    std::vector<std::vector<double>> pts;
    std::vector<double> flat;
    for (int i = 0; i < 300; ++i) {
        pts.push_back(latticePoint(g, 6, 4));
        flat.insert(flat.end(), pts.back().begin(), pts.back().end());
    }
    CaseIndex a(6);
    a.assign(flat);
    const CaseIndex b = a;  // the copy must search its own points
    a.add(std::vector<double>(6, 0.5));
    a.assign(std::vector<double>(6, 0.0));
    EXPECT_EQ(a.size(), 1U);
    for (int q = 0; q < 50; ++q) expectSame(b, pts, latticePoint(g, 6, 8), 4);
}

/// The case base as it was before the tree (a linear scan over the cases in insertion order),
/// for cases that never merge except exact duplicates.
struct ScanCaseBase {
    std::vector<std::vector<double>> pos;
    std::vector<double> val;
    double evaluate(const std::vector<double>& x, int k) const {
        const auto nn = bruteForce(pos, x, k);
        if (nn[0].first < 1e-18) return val[nn[0].second];
        double num = 0.0, den = 0.0;
        for (const auto& [d, i] : nn) {
            const double w = 1.0 / std::sqrt(d);
            num += w * val[i];
            den += w;
        }
        return num / den;
    }
};

TEST(CaseBaseValue, KdTreeEvaluationIsBitIdenticalToTheLinearScan) {
    std::mt19937_64 g(4);
    std::uniform_real_distribution<double> u(0.0, 50.0);
    CaseBaseValue cb({.dim = 6, .capacity = 5000, .k = 4, .merge_radius = 0.0, .initial_value = 0});
    ScanCaseBase ref;
    for (int i = 0; i < 1200; ++i) {
        const auto x = latticePoint(g, 6, 3);
        const double t = u(g);
        cb.update(x, t, 0.5);
        const auto it = std::find(ref.pos.begin(), ref.pos.end(), x);  // radius 0: duplicates merge
        if (it == ref.pos.end()) {
            ref.pos.push_back(x);
            ref.val.push_back(t);
        } else {
            double& v = ref.val[static_cast<std::size_t>(it - ref.pos.begin())];
            v += 0.5 * (t - v);
        }
    }
    ASSERT_EQ(cb.size(), ref.pos.size());
    for (int q = 0; q < 500; ++q) {
        const auto x = latticePoint(g, 6, q % 2 ? 6 : 12);
        EXPECT_EQ(cb.evaluate(x), ref.evaluate(x, 4)) << "query " << q;
    }
}

}  // namespace
}  // namespace rc2d::valuefn
