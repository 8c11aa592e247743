// SPDX-License-Identifier: MIT
#include "valuefn/grid_value.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace rc2d::valuefn {

GridValue::GridValue(std::vector<int> nodes, Mode mode, double initial_value)
    : nodes_(std::move(nodes)), mode_(mode) {
    std::size_t total = 1;
    stride_.resize(nodes_.size());
    for (std::size_t i = 0; i < nodes_.size(); ++i) {
        nodes_[i] = std::max(1, nodes_[i]);
        stride_[i] = total;
        total *= static_cast<std::size_t>(nodes_[i]);
    }
    values_.assign(total, initial_value);
    weights_.assign(total, 0.0);
}

namespace {

/// std::lround for 0 <= u < 2^52 without the libm call (6% of a grid TD(1) episode): u - t is
/// exact there, so the half-way test is the one lround makes (away from zero).
std::size_t roundHalfUp(double u) {
    auto t = static_cast<std::size_t>(u);
    if (u - static_cast<double>(t) >= 0.5) ++t;
    return t;
}

}  // namespace

template <class Fn>
void GridValue::forEachNode(std::span<const double> x, Fn&& fn) const {
    const std::size_t d = nodes_.size();
    if (mode_ == Mode::Cell) {
        std::size_t flat = 0;
        for (std::size_t i = 0; i < d; ++i) {
            const double u = std::clamp(x[i], 0.0, 1.0) * (nodes_[i] - 1);
            flat += stride_[i] * roundHalfUp(u);
        }
        fn(flat, 1.0);
        return;
    }
    // Multilinear: lower corner index and fraction per dimension, then all 2^d corners
    // (dimensions with a single node contribute only their one corner).
    std::size_t base = 0;
    double frac[16];
    for (std::size_t i = 0; i < d; ++i) {
        if (nodes_[i] == 1) {
            frac[i] = 0.0;
            continue;
        }
        const double u = std::clamp(x[i], 0.0, 1.0) * (nodes_[i] - 1);
        const int lo = std::min(static_cast<int>(u), nodes_[i] - 2);
        frac[i] = u - lo;
        base += stride_[i] * static_cast<std::size_t>(lo);
    }
    const std::size_t corners = std::size_t{1} << d;
    for (std::size_t c = 0; c < corners; ++c) {
        double w = 1.0;
        std::size_t flat = base;
        bool skip = false;
        for (std::size_t i = 0; i < d; ++i) {
            const bool hi = (c >> i) & 1U;
            if (nodes_[i] == 1) {
                if (hi) { skip = true; break; }
                continue;
            }
            w *= hi ? frac[i] : 1.0 - frac[i];
            if (hi) flat += stride_[i];
        }
        if (!skip && w > 0.0) fn(flat, w);
    }
}

double GridValue::evaluate(std::span<const double> x) const {
    double v = 0.0, wsum = 0.0;
    forEachNode(x, [&](std::size_t flat, double w) {
        v += w * values_[flat];
        wsum += w;
    });
    return wsum > 0.0 ? v / wsum : values_[0];
}

void GridValue::update(std::span<const double> x, double target, double rate) {
    if (mode_ == Mode::Cell || rate <= 0.0) {
        // Per-node update; with rate <= 0 the weighted running mean of all targets seen.
        forEachNode(x, [&](std::size_t flat, double w) {
            weights_[flat] += w;
            const double a = rate > 0.0 ? rate * w : w / weights_[flat];
            values_[flat] += a * (target - values_[flat]);
        });
        return;
    }
    // Multilinear with a fixed rate: gradient step on the squared interpolation error.
    const double err = target - evaluate(x);
    forEachNode(x, [&](std::size_t flat, double w) {
        weights_[flat] += w;
        values_[flat] += rate * w * err;
    });
}

FitReport GridValue::fit(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const FitOptions& opt) {
    (void)opt;
    FitReport rep;
    rep.initial_mse = meanSquaredError(*this, X, y);
    std::vector<double> num(values_.size(), 0.0), den(values_.size(), 0.0);
    Eigen::VectorXd row(X.cols());
    for (Eigen::Index i = 0; i < X.rows(); ++i) {
        row = X.row(i).transpose();
        forEachNode({row.data(), static_cast<std::size_t>(row.size())},
                    [&](std::size_t flat, double w) {
                        num[flat] += w * y(i);
                        den[flat] += w;
                    });
    }
    for (std::size_t k = 0; k < values_.size(); ++k) {
        if (den[k] > 0.0) {
            values_[k] = num[k] / den[k];
            weights_[k] += den[k];
        }
    }
    rep.final_mse = meanSquaredError(*this, X, y);
    rep.epochs = 1;
    return rep;
}

void GridValue::savePayload(ByteWriter& w) const {
    w.put<std::uint8_t>(static_cast<std::uint8_t>(mode_));
    w.put<std::uint32_t>(static_cast<std::uint32_t>(nodes_.size()));
    for (int n : nodes_) w.put<std::int32_t>(n);
    w.putDoubles(values_);
    w.putDoubles(weights_);
}

Result<std::unique_ptr<GridValue>> GridValue::fromPayload(ByteReader& r) {
    using R = Result<std::unique_ptr<GridValue>>;
    const auto mode = r.get<std::uint8_t>();
    const auto d = r.get<std::uint32_t>();
    if (r.failed() || mode > 1 || d == 0 || d > 16) return R::error("grid: bad header");
    std::vector<int> nodes(d);
    std::size_t total = 1;
    for (auto& n : nodes) {
        n = r.get<std::int32_t>();
        if (n < 1 || n > 1'000'000) return R::error("grid: bad node count");
        total *= static_cast<std::size_t>(n);
        if (total > (1ULL << 31)) return R::error("grid: too many nodes");
    }
    auto g = std::make_unique<GridValue>(nodes, static_cast<Mode>(mode), 0.0);
    auto values = r.getDoubles(total);
    auto weights = r.getDoubles(total);
    if (r.failed() || values.size() != total || weights.size() != total)
        return R::error("grid: value arrays truncated or of the wrong size");
    g->values_ = std::move(values);
    g->weights_ = std::move(weights);
    return R(std::move(g));
}

std::string GridValue::describe() const {
    std::ostringstream s;
    s << "grid ";
    for (std::size_t i = 0; i < nodes_.size(); ++i) s << (i ? "x" : "") << nodes_[i];
    s << (mode_ == Mode::Cell ? " cell" : " multilinear") << " (" << values_.size() << " nodes)";
    return s.str();
}

}  // namespace rc2d::valuefn
