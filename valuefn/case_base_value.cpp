// SPDX-License-Identifier: MIT
#include "valuefn/case_base_value.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <sstream>

namespace rc2d::valuefn {

CaseBaseValue::CaseBaseValue(Config c) : cfg_(c), radius_(c.merge_radius), index_(c.dim) {
    cfg_.k = std::max(1, cfg_.k);
    cfg_.capacity = std::max(1, cfg_.capacity);
}

double CaseBaseValue::evaluate(std::span<const double> x) const {
    if (size() == 0) return cfg_.initial_value;
    double bd[CaseIndex::kMaxK];
    std::size_t bi[CaseIndex::kMaxK];
    return weighted(bd, bi, index_.nearest(x, cfg_.k, bd, bi));
}

double CaseBaseValue::weighted(const double* bd, const std::size_t* bi, int have) const {
    if (bd[0] < 1e-18) return values_[bi[0]];
    double num = 0.0, den = 0.0;
    for (int j = 0; j < have; ++j) {
        const double w = 1.0 / std::sqrt(bd[j]);
        num += w * values_[bi[j]];
        den += w;
    }
    return num / den;
}

void CaseBaseValue::evaluateBatch(std::span<const double> xs, std::span<double> out) const {
    const std::size_t d = static_cast<std::size_t>(cfg_.dim);
    if (size() == 0 || d < 2 || d > static_cast<std::size_t>(CaseIndex::kMaxSharedDim)) {
        ValueFunction::evaluateBatch(xs, out);
        return;
    }
    // A shared pass costs about one linear scan plus a short list per query, a tree query
    // about half a scan: from three rows on the group is cheaper.
    constexpr int kMinGroup = 3;
    constexpr std::size_t kChunk = CaseIndex::kMaxShared;
    const std::size_t prefix_bytes = (d - 1) * sizeof(double);
    double last[kChunk], bd[kChunk * CaseIndex::kMaxK];
    std::size_t bi[kChunk * CaseIndex::kMaxK], row[kChunk];
    int have[kChunk];
    for (std::size_t c0 = 0; c0 < out.size(); c0 += kChunk) {
        const std::size_t m = std::min(kChunk, out.size() - c0);
        std::uint64_t done = 0;
        for (std::size_t i = 0; i < m; ++i) {
            if (done >> i & 1U) continue;
            const double* lead = &xs[(c0 + i) * d];
            int g = 0;
            for (std::size_t j = i; j < m; ++j) {
                const double* xj = &xs[(c0 + j) * d];
                if ((done >> j & 1U) || std::memcmp(xj, lead, prefix_bytes) != 0) continue;
                row[g] = j;
                last[g++] = xj[d - 1];
            }
            if (g < kMinGroup) {
                out[c0 + i] = evaluate(xs.subspan((c0 + i) * d, d));
                done |= std::uint64_t{1} << i;
                continue;
            }
            index_.nearestSharedPrefix({lead, d - 1}, {last, static_cast<std::size_t>(g)}, cfg_.k, bd, bi, have);
            for (int q = 0; q < g; ++q) {
                out[c0 + row[q]] = weighted(bd + q * CaseIndex::kMaxK, bi + q * CaseIndex::kMaxK, have[q]);
                done |= std::uint64_t{1} << row[q];
            }
        }
    }
}

void CaseBaseValue::update(std::span<const double> x, double target, double rate) {
    double bd = 0.0;
    std::size_t best = 0;
    if (size() > 0 && index_.nearest(x, 1, &bd, &best) == 1 && bd <= radius_ * radius_) {
        counts_[best] += 1.0;
        const double a = rate > 0.0 ? rate : 1.0 / counts_[best];
        values_[best] += a * (target - values_[best]);
        return;
    }
    if (static_cast<int>(size()) >= cfg_.capacity) {
        compact();
        update(x, target, rate);  // the radius grew: retry (terminates, radius is unbounded)
        return;
    }
    index_.add(x);
    values_.push_back(target);
    counts_.push_back(1.0);
}

void CaseBaseValue::compact() {
    // Grow the radius until merging frees at least 10% of the capacity.
    const std::size_t d = static_cast<std::size_t>(cfg_.dim);
    const std::size_t goal = static_cast<std::size_t>(cfg_.capacity * 0.9);
    if (radius_ <= 0.0) radius_ = 1e-3;
    while (size() > goal) {
        radius_ *= 1.25;
        std::vector<double> np, nv, nc;
        const double r2 = radius_ * radius_;
        const auto pos = index_.points();
        for (std::size_t i = 0; i < size(); ++i) {
            const auto xi = pos.subspan(i * d, d);
            std::size_t best = 0;
            double bd = std::numeric_limits<double>::infinity();
            for (std::size_t j = 0; j < nv.size(); ++j) {
                double s = 0.0;
                for (std::size_t c = 0; c < d; ++c) {
                    const double e = np[j * d + c] - xi[c];
                    s += e * e;
                }
                if (s < bd) {
                    bd = s;
                    best = j;
                }
            }
            if (!nv.empty() && bd <= r2) {
                // Count-weighted merge of position and value.
                const double w = counts_[i], W = nc[best] + w;
                for (std::size_t c = 0; c < d; ++c)
                    np[best * d + c] = (np[best * d + c] * nc[best] + xi[c] * w) / W;
                nv[best] = (nv[best] * nc[best] + values_[i] * w) / W;
                nc[best] = W;
            } else {
                np.insert(np.end(), xi.begin(), xi.end());
                nv.push_back(values_[i]);
                nc.push_back(counts_[i]);
            }
        }
        index_.assign(np);
        values_ = std::move(nv);
        counts_ = std::move(nc);
    }
}

FitReport CaseBaseValue::fit(const Eigen::MatrixXd& X, const Eigen::VectorXd& y,
                             const FitOptions& opt) {
    FitReport rep;
    rep.initial_mse = meanSquaredError(*this, X, y);
    Eigen::VectorXd row(X.cols());
    for (Eigen::Index i = 0; i < X.rows(); ++i) {
        row = X.row(i).transpose();
        update({row.data(), static_cast<std::size_t>(row.size())}, y(i), opt.rate);
    }
    rep.final_mse = meanSquaredError(*this, X, y);
    rep.epochs = 1;
    return rep;
}

void CaseBaseValue::savePayload(ByteWriter& w) const {
    w.put<std::int32_t>(cfg_.dim);
    w.put<std::int32_t>(cfg_.capacity);
    w.put<std::int32_t>(cfg_.k);
    w.put<double>(cfg_.merge_radius);
    w.put<double>(cfg_.initial_value);
    w.put<double>(radius_);
    w.putDoubles(index_.points().data(), index_.points().size());
    w.putDoubles(values_);
    w.putDoubles(counts_);
}

Result<std::unique_ptr<CaseBaseValue>> CaseBaseValue::fromPayload(ByteReader& r) {
    using R = Result<std::unique_ptr<CaseBaseValue>>;
    Config c;
    c.dim = r.get<std::int32_t>();
    c.capacity = r.get<std::int32_t>();
    c.k = r.get<std::int32_t>();
    c.merge_radius = r.get<double>();
    c.initial_value = r.get<double>();
    const double radius = r.get<double>();
    if (r.failed() || c.dim < 1 || c.dim > 64 || c.capacity < 1 || c.k < 1)
        return R::error("casebase: bad header");
    auto cb = std::make_unique<CaseBaseValue>(c);
    cb->radius_ = radius;
    cb->index_.assign(r.getDoubles());
    cb->values_ = r.getDoubles();
    cb->counts_ = r.getDoubles();
    if (r.failed() || cb->index_.points().size() != cb->values_.size() * static_cast<std::size_t>(c.dim) ||
        cb->counts_.size() != cb->values_.size())
        return R::error("casebase: case arrays truncated or inconsistent");
    return R(std::move(cb));
}

std::string CaseBaseValue::describe() const {
    std::ostringstream s;
    s << "casebase " << size() << "/" << cfg_.capacity << " cases, k=" << cfg_.k
      << ", merge radius " << radius_;
    return s.str();
}

}  // namespace rc2d::valuefn
