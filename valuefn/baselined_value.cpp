// SPDX-License-Identifier: MIT
#include "valuefn/baselined_value.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <stdexcept>

#include "valuefn/value_file.h"

namespace rc2d::valuefn {

BaselinedValue::BaselinedValue(KinematicParams p, std::unique_ptr<ValueFunction> residual)
    : p_(p), table_(kinematicTable(p)), residual_(std::move(residual)) {
    if (!residual_ || !validResidualDim(residual_->inputDim()))
        throw std::invalid_argument("BaselinedValue: the residual needs 9 or 11 inputs (6-D state + 3 or 5 features)");
}

double BaselinedValue::baseline(std::span<const double> x) const {
    return kinematicCycles(denormaliseInterceptState({x[0], x[1], x[2], x[3], x[4], x[5]}), p_);
}

std::array<double, BaselinedValue::kMaxResidualDim> BaselinedValue::residualInput(
    std::span<const double> x, double* baseline) const {
    const auto s = denormaliseInterceptState({x[0], x[1], x[2], x[3], x[4], x[5]});
    const auto e = kinematicEstimates(s, p_, table_, estimateCount());
    return residualInputWith(x, s, e, baseline);
}

int BaselinedValue::estimateCount() const {
    // Delays 1 and 2 only when the residual reads them (features 4 and 5).
    return residualDim() - 6 > 3 ? kMaxKinematicDelay + 1 : 1;
}

std::array<double, BaselinedValue::kMaxResidualDim> BaselinedValue::residualInputWith(
    std::span<const double> x, const InterceptState& s,
    const std::array<KinematicEstimate, kMaxKinematicDelay + 1>& e, double* baseline) const {
    const auto f = kinematicFeatures(s, e, residualDim() - 6);
    if (baseline) *baseline = e[0].cycles;
    std::array<double, kMaxResidualDim> in{};
    std::copy(x.begin(), x.begin() + 6, in.begin());
    std::copy(f.begin(), f.end(), in.begin() + 6);
    return in;
}

double BaselinedValue::evaluate(std::span<const double> x) const {
    double b = 0.0;
    const auto in = residualInput(x, &b);
    return b + residual_->evaluate(std::span<const double>(in.data(), static_cast<std::size_t>(residualDim())));
}

void BaselinedValue::evaluateBatch(std::span<const double> xs, std::span<double> out) const {
    // Chunks of 64 states: the baselines and residual inputs on the stack, then one batch call
    // of the residual; each value is b + R exactly as in evaluate(). The kinematic estimates
    // read neither the body angle (x[5]) nor anything else a turn changes, so the successors of
    // the lookahead's turns share them: a state whose x[0..4] equal those of one of the last two
    // estimated states (bit for bit) reuses its estimates.
    constexpr std::size_t kChunk = 64;
    const auto dim = static_cast<std::size_t>(residualDim());
    const int count = estimateCount();
    double in[kChunk * kMaxResidualDim], base[kChunk], res[kChunk];
    struct Memo {
        std::array<double, 5> key{};
        std::array<KinematicEstimate, kMaxKinematicDelay + 1> e{};
        bool valid = false;
    };
    std::array<Memo, 2> memo{};
    std::size_t next_slot = 0;
    for (std::size_t r0 = 0; r0 < out.size(); r0 += kChunk) {
        const std::size_t m = std::min(kChunk, out.size() - r0);
        for (std::size_t k = 0; k < m; ++k) {
            const auto x = xs.subspan((r0 + k) * 6, 6);
            const auto s = denormaliseInterceptState({x[0], x[1], x[2], x[3], x[4], x[5]});
            const Memo* hit = nullptr;
            for (const Memo& mm : memo)
                if (mm.valid && std::memcmp(mm.key.data(), x.data(), sizeof mm.key) == 0) hit = &mm;
            if (!hit) {
                Memo& slot = memo[next_slot];
                next_slot = (next_slot + 1) % memo.size();
                std::copy(x.begin(), x.begin() + 5, slot.key.begin());
                slot.e = kinematicEstimates(s, p_, table_, count);
                slot.valid = true;
                hit = &slot;
            }
            const auto row = residualInputWith(x, s, hit->e, &base[k]);
            std::copy(row.begin(), row.begin() + static_cast<std::ptrdiff_t>(dim), in + k * dim);
        }
        residual_->evaluateBatch(std::span<const double>(in, m * dim), std::span<double>(res, m));
        for (std::size_t k = 0; k < m; ++k) out[r0 + k] = base[k] + res[k];
    }
}

FitReport BaselinedValue::fit(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const FitOptions& opt) {
    const int dim = residualDim();
    Eigen::MatrixXd R(X.rows(), dim);
    Eigen::VectorXd r(y.size());
    for (Eigen::Index i = 0; i < X.rows(); ++i) {
        const double x[6] = {X(i, 0), X(i, 1), X(i, 2), X(i, 3), X(i, 4), X(i, 5)};
        double b = 0.0;
        const auto in = residualInput(x, &b);
        for (int c = 0; c < dim; ++c) R(i, c) = in[static_cast<std::size_t>(c)];
        r(i) = y(i) - b;
    }
    return residual_->fit(R, r, opt);  // the residual's error is V's error
}

void BaselinedValue::update(std::span<const double> x, double target, double rate) {
    double b = 0.0;
    const auto in = residualInput(x, &b);
    residual_->update(std::span<const double>(in.data(), static_cast<std::size_t>(residualDim())), target - b, rate);
}

void BaselinedValue::savePayload(ByteWriter& w) const {
    for (double v : {p_.ball_decay, p_.player_decay, p_.dash_accel_max, p_.player_speed_max, p_.kickable_area})
        w.put<double>(v);
    w.putString(residual_->kind());
    ByteWriter inner;
    residual_->savePayload(inner);
    w.put<std::uint64_t>(inner.bytes().size());
    auto& b = w.bytes();
    b.insert(b.end(), inner.bytes().begin(), inner.bytes().end());
}

Result<std::unique_ptr<BaselinedValue>> BaselinedValue::fromPayload(ByteReader& r) {
    using R = Result<std::unique_ptr<BaselinedValue>>;
    KinematicParams p;
    for (double* v : {&p.ball_decay, &p.player_decay, &p.dash_accel_max, &p.player_speed_max, &p.kickable_area})
        *v = r.get<double>();
    const std::string kind = r.getString();
    const auto size = r.get<std::uint64_t>();
    if (r.failed()) return R::error("baselined: truncated payload");
    for (double v : {p.ball_decay, p.player_decay, p.dash_accel_max, p.player_speed_max, p.kickable_area})
        if (!std::isfinite(v) || v < 0.0) return R::error("baselined: bad physics constant");
    if (kind == "baselined") return R::error("baselined: nested baselines are not allowed");
    auto inner = decodePayload(kind, r, size);
    if (!inner) return R::error("baselined: " + inner.message());
    if (!validResidualDim(inner.value()->inputDim()))
        return R::error("baselined: residual has " + std::to_string(inner.value()->inputDim()) +
                        " inputs, expected 9 or 11");
    return R(std::make_unique<BaselinedValue>(p, std::move(inner.value())));
}

std::string BaselinedValue::describe() const {
    return "kinematic baseline + residual " + residual_->describe();
}

std::unique_ptr<ValueFunction> BaselinedValue::clone() const {
    return std::make_unique<BaselinedValue>(p_, residual_->clone());
}

}  // namespace rc2d::valuefn
