// SPDX-License-Identifier: MIT
#include "valuefn/case_index.h"

#include <nanoflann.hpp>

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>

namespace rc2d::valuefn {

namespace {

/// The tree's view of the points [0, n) of a CaseIndex (through the vector, which may grow).
struct Points {
    const std::vector<double>* data;
    int dim;
    std::size_t n;
    std::size_t kdtree_get_point_count() const { return n; }
    double kdtree_get_pt(std::size_t i, std::size_t d) const {
        return (*data)[i * static_cast<std::size_t>(dim) + d];
    }
    template <class Box>
    bool kdtree_get_bbox(Box&) const { return false; }
};

/// nanoflann's metric interface with CaseIndex::dist2 as the point distance, so the tree and
/// the linear tail give the same bits as a plain scan.
struct ScanOrderL2 {
    using ElementType = double;
    using DistanceType = double;
    const Points& pts;
    explicit ScanOrderL2(const Points& p) : pts(p) {}
    double evalMetric(const double* a, std::size_t b, std::size_t) const {
        return CaseIndex::dist2(&(*pts.data)[b * static_cast<std::size_t>(pts.dim)], a, pts.dim);
    }
    double accum_dist(double a, double b, std::size_t) const { return (a - b) * (a - b); }
};

/// Keeps the k best (distance², index) pairs in lexicographic order. worstDist() is what the
/// tree prunes with: slightly above the k-th distance, so the tree's own rounding (its box
/// distances are summed incrementally) can never drop a point that ties or beats it; the
/// exact decision is offer()'s.
class ExactKnn {
public:
    using DistanceType = double;
    using IndexType = std::uint32_t;
    using CountType = std::size_t;

    ExactKnn(int k, double* d2, std::size_t* idx) : k_(k), d_(d2), i_(idx) {}

    void offer(double d, std::size_t index) {
        if (n_ == k_ && !(d < d_[k_ - 1] || (d == d_[k_ - 1] && index < i_[k_ - 1]))) return;
        int j = n_ < k_ ? n_++ : k_ - 1;
        while (j > 0 && (d_[j - 1] > d || (d_[j - 1] == d && i_[j - 1] > index))) {
            d_[j] = d_[j - 1];
            i_[j] = i_[j - 1];
            --j;
        }
        d_[j] = d;
        i_[j] = index;
    }
    bool addPoint(double d, IndexType index) {
        offer(d, index);
        return true;
    }
    double worstDist() const {
        return n_ < k_ ? std::numeric_limits<double>::infinity() : d_[k_ - 1] * (1.0 + 1e-9) + 1e-12;
    }
    bool full() const { return n_ == k_; }
    std::size_t size() const { return static_cast<std::size_t>(n_); }
    int count() const { return n_; }

private:
    int k_;
    int n_ = 0;
    double* d_;
    std::size_t* i_;
};

/// Leaf size: 10 is nanoflann's default; measured with bench_training / bench_valuefn.
constexpr std::size_t kLeafSize = 32;

template <int Dim>
struct KdTree {
    Points pts;
    nanoflann::KDTreeSingleIndexAdaptor<ScanOrderL2, Points, Dim> index;
    KdTree(const std::vector<double>* data, int dim, std::size_t n)
        : pts{data, dim, n}, index(dim, pts, nanoflann::KDTreeSingleIndexAdaptorParams(kLeafSize)) {}
    void search(ExactKnn& r, const double* x) const { index.findNeighbors(r, x, nanoflann::SearchParams()); }
};

/// Tail length (points added since the last rebuild) that triggers a rebuild: a rebuild is
/// O(n log n), the tail costs every query a linear pass over it.
std::size_t rebuildAt(std::size_t n) { return std::max<std::size_t>(32, n / 16); }

}  // namespace

/// d = 6 (the intercept state) has a fixed-size tree whose search allocates nothing; other
/// dimensions use nanoflann's run-time dimension.
struct CaseIndex::Tree {
    std::unique_ptr<KdTree<6>> fixed;
    std::unique_ptr<KdTree<-1>> dynamic;
};

CaseIndex::CaseIndex(int dim)
    : dim_(std::max(1, dim)), cols_(static_cast<std::size_t>(dim_)), tree_(std::make_unique<Tree>()) {}

CaseIndex::CaseIndex(const CaseIndex& o)
    : dim_(o.dim_), points_(o.points_), cols_(o.cols_), tree_(std::make_unique<Tree>()) {
    rebuild();  // the tree refers to its owner's points: never shared
}

CaseIndex& CaseIndex::operator=(const CaseIndex& o) {
    if (this != &o) {
        dim_ = o.dim_;
        points_ = o.points_;
        cols_ = o.cols_;
        rebuild();
    }
    return *this;
}

CaseIndex::~CaseIndex() = default;

void CaseIndex::assign(std::span<const double> points) {
    points_.assign(points.begin(), points.end());
    const std::size_t d = static_cast<std::size_t>(dim_);
    for (std::size_t j = 0; j < d; ++j) {
        cols_[j].clear();
        for (std::size_t i = j; i < points_.size(); i += d) cols_[j].push_back(points_[i]);
    }
    rebuild();
}

void CaseIndex::add(std::span<const double> p) {
    points_.insert(points_.end(), p.begin(), p.begin() + dim_);
    for (std::size_t j = 0; j < cols_.size(); ++j) cols_[j].push_back(p[j]);
    if (size() - built_ >= rebuildAt(size())) rebuild();
}

void CaseIndex::rebuild() {
    built_ = size();
    tree_->fixed.reset();
    tree_->dynamic.reset();
    if (built_ == 0) return;
    if (dim_ == 6) tree_->fixed = std::make_unique<KdTree<6>>(&points_, dim_, built_);
    else tree_->dynamic = std::make_unique<KdTree<-1>>(&points_, dim_, built_);
}

int CaseIndex::nearest(std::span<const double> x, int k, double* d2, std::size_t* idx) const {
    const int kk = std::min<int>({k, kMaxK, static_cast<int>(size())});
    if (kk <= 0) return 0;
    ExactKnn r(kk, d2, idx);
    if (tree_->fixed) tree_->fixed->search(r, x.data());
    else if (tree_->dynamic) tree_->dynamic->search(r, x.data());
    const std::size_t d = static_cast<std::size_t>(dim_);
    for (std::size_t i = built_; i < size(); ++i) r.offer(dist2(&points_[i * d], x.data(), dim_), i);
    return r.count();
}

void CaseIndex::nearestSharedPrefix(std::span<const double> prefix, std::span<const double> last,
                                    int k, double* d2, std::size_t* idx, int* counts) const {
    const int nq = static_cast<int>(std::min<std::size_t>(last.size(), kMaxShared));
    const int kk = std::min<int>({k, kMaxK, static_cast<int>(size())});
    if (kk <= 0) {
        std::fill(counts, counts + nq, 0);
        return;
    }
    const std::size_t d = static_cast<std::size_t>(dim_), n = size();
    // Pass 1: the kShortlist points nearest in the shared coordinates by (partial distance²,
    // index), in a max-heap. The partial sums are dist2's first dim-1 additions, in its order,
    // computed a block of points at a time along the coordinate columns.
    struct Cand {
        double pre;
        std::size_t i;
    };
    auto less = [](const Cand& a, const Cand& b) { return a.pre < b.pre || (a.pre == b.pre && a.i < b.i); };
    Cand c[kShortlist];
    int m = 0;
    constexpr std::size_t kBlock = 256;
    double pre[kBlock];
    for (std::size_t b0 = 0; b0 < n; b0 += kBlock) {
        const std::size_t bn = std::min(kBlock, n - b0);
        std::fill(pre, pre + bn, 0.0);
        for (std::size_t j = 0; j + 1 < d; ++j) {
            const double* col = cols_[j].data() + b0;
            const double xj = prefix[j];
            for (std::size_t i = 0; i < bn; ++i) {
                const double e = col[i] - xj;
                pre[i] += e * e;
            }
        }
        for (std::size_t i = 0; i < bn; ++i) {
            if (m < kShortlist) {
                c[m++] = {pre[i], b0 + i};
                std::push_heap(c, c + m, less);
            } else if (pre[i] < c[0].pre) {  // in index order an equal partial sum never displaces
                std::pop_heap(c, c + m, less);
                c[m - 1] = {pre[i], b0 + i};
                std::push_heap(c, c + m, less);
            }
        }
    }
    // Every point outside the shortlist has a partial sum, so a distance², >= t.
    const double t = static_cast<std::size_t>(m) == n ? std::numeric_limits<double>::infinity() : c[0].pre;
    std::array<double, kMaxSharedDim> x{};
    std::copy(prefix.begin(), prefix.begin() + (dim_ - 1), x.begin());
    for (int g = 0; g < nq; ++g) {
        const double a = last[static_cast<std::size_t>(g)];
        double* gd = d2 + g * kMaxK;
        std::size_t* gi = idx + g * kMaxK;
        ExactKnn r(kk, gd, gi);
        for (int j = 0; j < m; ++j) r.offer(addSquare(c[j].pre, cols_[d - 1][c[j].i] - a), c[j].i);
        if (gd[kk - 1] < t) {
            counts[g] = r.count();
        } else {  // a point outside the shortlist could still be as near: the tree decides
            x[d - 1] = a;
            counts[g] = nearest({x.data(), d}, k, gd, gi);
        }
    }
}

}  // namespace rc2d::valuefn
