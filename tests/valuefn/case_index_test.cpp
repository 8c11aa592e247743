// SPDX-License-Identifier: MIT
// The KD-tree kNN against brute force: sorted (distance², index) pairs, so exact ties must go
// to the lower index. Lattice coordinates make ties (and duplicate points) common.
#include "valuefn/case_index.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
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

/// The m-th smallest partial distance² (first dim-1 coordinates) over the points: the bound
/// below which nearestSharedPrefix's shortlist is proven to hold a query's answer.
double shortlistBound(const std::vector<std::vector<double>>& pts, const std::vector<double>& x, std::size_t m) {
    std::vector<double> pre;
    for (const auto& p : pts) {
        double s = 0.0;
        for (std::size_t j = 0; j + 1 < x.size(); ++j) s += (p[j] - x[j]) * (p[j] - x[j]);
        pre.push_back(s);
    }
    if (pre.size() <= m) return std::numeric_limits<double>::infinity();
    std::sort(pre.begin(), pre.end());
    return pre[m - 1];
}

/// Groups of queries that differ only in the last coordinate (lattice values, so exact ties in
/// distance are common) against brute force, while the index grows (tree and tail).
TEST(CaseIndex, SharedPrefixQueriesEqualBruteForceTiesIncluded) {
    std::mt19937_64 g(5);
    CaseIndex index(6);
    std::vector<std::vector<double>> pts;
    int in_shortlist = 0, past_shortlist = 0, ties_seen = 0;
    std::uniform_int_distribution<int> nq(1, CaseIndex::kMaxShared);
    for (int i = 0; i < 1200; ++i) {
        pts.push_back(latticePoint(g, 6, 3));
        index.add(pts.back());
        if (i % 29 != 0) continue;
        for (int k : {1, 4, 9}) {
            const auto base = latticePoint(g, 6, (i / 29) % 2 == 0 ? 3 : 12);
            std::vector<double> last;  // in [-1, 2]: far outside the points too
            const int n = nq(g);
            for (int q = 0; q < n; ++q) last.push_back(3.0 * latticePoint(g, 1, 12)[0] - 1.0);
            double d2[CaseIndex::kMaxShared * CaseIndex::kMaxK];
            std::size_t idx[CaseIndex::kMaxShared * CaseIndex::kMaxK];
            int counts[CaseIndex::kMaxShared];
            index.nearestSharedPrefix({base.data(), 5}, last, k, d2, idx, counts);
            for (int q = 0; q < n; ++q) {
                auto x = base;
                x[5] = last[static_cast<std::size_t>(q)];
                const auto want = bruteForce(pts, x, k);
                ASSERT_EQ(static_cast<std::size_t>(counts[q]), want.size());
                for (int j = 0; j < counts[q]; ++j) {
                    EXPECT_EQ(idx[q * CaseIndex::kMaxK + j], want[static_cast<std::size_t>(j)].second)
                        << "query " << q << " rank " << j << " of " << pts.size();
                    EXPECT_EQ(d2[q * CaseIndex::kMaxK + j], want[static_cast<std::size_t>(j)].first);
                }
                const auto w = bruteForce(pts, x, std::min<int>(static_cast<int>(pts.size()), k + 1));
                for (std::size_t j = 1; j < w.size(); ++j) ties_seen += w[j].first == w[j - 1].first;
                const double t = shortlistBound(pts, x, CaseIndex::kShortlist);
                (want.back().first < t ? in_shortlist : past_shortlist)++;
            }
        }
    }
    // Both ways of answering must have been taken for the comparison to cover them.
    EXPECT_GT(in_shortlist, 300);
    EXPECT_GT(past_shortlist, 300);
    EXPECT_GT(ties_seen, 300);
}

/// More than kShortlist points at partial distance 0 but far in the last coordinate, and the
/// true nearest ones elsewhere: the shortlist cannot hold the answer, the tree must give it.
TEST(CaseIndex, SharedPrefixFallsBackWhenTheShortlistIsNotEnough) {
    CaseIndex index(3);
    std::vector<std::vector<double>> pts;
    for (int i = 0; i < 100; ++i) pts.push_back({0.5, 0.5, 1.0});          // prefix equal, last far
    for (int i = 0; i < 10; ++i) pts.push_back({0.5 + 0.01 * i, 0.5, 0.0});  // near in all three
    for (const auto& p : pts) index.add(p);
    const std::vector<double> base{0.5, 0.5};
    const std::vector<double> last{0.0, 0.02, 1.0};
    double d2[CaseIndex::kMaxShared * CaseIndex::kMaxK];
    std::size_t idx[CaseIndex::kMaxShared * CaseIndex::kMaxK];
    int counts[CaseIndex::kMaxShared];
    index.nearestSharedPrefix(base, last, 4, d2, idx, counts);
    for (std::size_t q = 0; q < last.size(); ++q) {
        const auto want = bruteForce(pts, {base[0], base[1], last[q]}, 4);
        ASSERT_EQ(counts[q], 4);
        for (std::size_t j = 0; j < 4; ++j) {
            EXPECT_EQ(idx[q * CaseIndex::kMaxK + j], want[j].second) << q << " " << j;
            EXPECT_EQ(d2[q * CaseIndex::kMaxK + j], want[j].first);
        }
    }
    EXPECT_EQ(idx[0], 100U);  // the hand-computed answer of query 0: the first near point
    EXPECT_EQ(idx[2 * CaseIndex::kMaxK], 0U);  // query 2 (last = 1): the duplicates, lowest index first
}

/// A tie at the shortlist's bound (exact binary fractions): B (index 63) leaves the shortlist
/// when M (index 64, nearer in the shared coordinate) comes, and both are 0.390625 from the
/// query. The shortlist's answer would be M; the lower index, B, is the right one.
TEST(CaseIndex, SharedPrefixTieAtTheShortlistBoundGoesToTheLowerIndex) {
    CaseIndex index(2);
    for (int i = 0; i < CaseIndex::kShortlist - 1; ++i) index.add(std::vector<double>{0.625, 1.0});
    index.add(std::vector<double>{0.625, 0.0});  // B: 0.625² = 0.390625
    index.add(std::vector<double>{0.375, 0.5});  // M: 0.375² + 0.5² = 0.390625
    double d2[CaseIndex::kMaxShared * CaseIndex::kMaxK];
    std::size_t idx[CaseIndex::kMaxShared * CaseIndex::kMaxK];
    int counts[CaseIndex::kMaxShared];
    const std::vector<double> prefix{0.0}, last{0.0};
    index.nearestSharedPrefix(prefix, last, 1, d2, idx, counts);
    ASSERT_EQ(counts[0], 1);
    EXPECT_EQ(d2[0], 0.390625);
    EXPECT_EQ(idx[0], static_cast<std::size_t>(CaseIndex::kShortlist - 1));
}

TEST(CaseBaseValue, BatchEvaluationIsBitIdenticalToEvaluate) {
    std::mt19937_64 g(6);
    std::uniform_real_distribution<double> u(0.0, 50.0);
    CaseBaseValue cb({.dim = 6, .capacity = 5000, .k = 4, .merge_radius = 0.0, .initial_value = 0});
    for (int i = 0; i < 2500; ++i) cb.update(latticePoint(g, 6, 5), u(g), 0.0);
    ASSERT_GT(cb.size(), 1000U);
    // Batches like a lookahead's: runs of rows sharing the first five coordinates (one per
    // mirror side of the turns), single rows (dashes), duplicates; longer than one chunk.
    for (int b = 0; b < 60; ++b) {
        std::vector<double> xs;
        const auto p1 = latticePoint(g, 6, 10), p2 = latticePoint(g, 6, 10);
        const int rows = 1 + b * 3;
        for (int r = 0; r < rows; ++r) {
            const int kind = r % 5;
            auto x = kind < 2 ? p1 : kind < 4 ? p2 : latticePoint(g, 6, 10);
            x[5] = latticePoint(g, 1, 20)[0];
            xs.insert(xs.end(), x.begin(), x.end());
        }
        std::vector<double> out(static_cast<std::size_t>(rows));
        cb.evaluateBatch(xs, out);
        for (int r = 0; r < rows; ++r)
            EXPECT_EQ(out[static_cast<std::size_t>(r)],
                      cb.evaluate(std::span<const double>(xs).subspan(static_cast<std::size_t>(r) * 6, 6)))
                << "batch " << b << " row " << r;
    }
}

}  // namespace
}  // namespace rc2d::valuefn
