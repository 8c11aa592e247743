// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <memory>

#include "valuefn/kinematic_bound.h"
#include "valuefn/result.h"
#include "valuefn/value_function.h"

namespace rc2d::valuefn {

/// V(x) = kinematicCycles(x) + R(x, f(x)): a fixed kinematic estimate plus a learnt residual R
/// (any other value function, usually the MLP) over the normalised 6-D state x and the first
/// 3 or all 5 kinematicFeatures f(x) (R's input width, 9 or 11, says which). The residual (turns,
/// acceleration lag: mostly 0-5 cycles) is a much smaller and smoother target than the whole
/// cost-to-go (0-100 cycles), so a network of the same size fits it several times more
/// precisely, and the one-step lookahead needs exactly that precision. fit() and update() take
/// targets in cycles and subtract the baseline themselves, so trainers do not know the
/// difference. Input: the normalised 6-D intercept state.
class BaselinedValue final : public ValueFunction {
public:
    static constexpr int kMaxResidualDim = 6 + kKinematicFeatureCount;
    /// The residual input widths a model may have (3 or 5 features).
    static bool validResidualDim(int d) { return d == 9 || d == kMaxResidualDim; }

    BaselinedValue(KinematicParams p, std::unique_ptr<ValueFunction> residual);
    static Result<std::unique_ptr<BaselinedValue>> fromPayload(ByteReader& r);

    std::string kind() const override { return "baselined"; }
    int inputDim() const override { return 6; }
    double evaluate(std::span<const double> x) const override;
    /// The kinematic part state by state, the residual of up to 64 states in one batch call.
    void evaluateBatch(std::span<const double> xs, std::span<double> out) const override;
    FitReport fit(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const FitOptions& opt) override;
    void update(std::span<const double> x, double target, double rate) override;
    void savePayload(ByteWriter& w) const override;
    std::size_t parameterCount() const override { return residual_->parameterCount(); }
    std::string describe() const override;
    std::unique_ptr<ValueFunction> clone() const override;

    double baseline(std::span<const double> x) const;
    /// The residual's input for x: x itself, then the kinematic features (the first
    /// residualDim() entries are used).
    std::array<double, kMaxResidualDim> residualInput(std::span<const double> x,
                                                      double* baseline = nullptr) const;
    int residualDim() const { return residual_->inputDim(); }
    const KinematicParams& params() const { return p_; }
    const ValueFunction& residual() const { return *residual_; }

private:
    int estimateCount() const;
    /// residualInput from the estimates e of the denormalised state s of x.
    std::array<double, kMaxResidualDim> residualInputWith(
        std::span<const double> x, const InterceptState& s,
        const std::array<KinematicEstimate, kMaxKinematicDelay + 1>& e, double* baseline) const;

    KinematicParams p_;
    KinematicTable table_;  ///< kinematicTable(p_)
    std::unique_ptr<ValueFunction> residual_;
};

}  // namespace rc2d::valuefn
