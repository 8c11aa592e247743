// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <vector>

#include "valuefn/result.h"
#include "valuefn/value_function.h"

namespace rc2d::valuefn {

/// The MLP's hidden activation 1 / (1 + exp(-z)), exp computed branch-free (vectorisable)
/// to within a few ulp of std::exp; evaluation and training both use it.
double mlpSigmoid(double z);

/// A multi-layer perceptron in Eigen: logistic sigmoid hidden units, one linear output, the
/// output rescaled as offset + scale*net so targets in cycles need no manual normalisation.
/// Default shape 6-24-1 (the paper's). Batch fitting uses iRprop- (Igel & Huesken 2000: RPROP
/// without weight backtracking) on the mean squared error of the whole batch.
class MlpValue final : public ValueFunction {
public:
    struct Config {
        std::vector<int> layers{6, 24, 1};  ///< input, hidden..., output (must be 1)
        double output_offset = 0.0;
        double output_scale = 1.0;
        std::uint64_t seed = 1;             ///< weight initialisation
        double init_range = 0.0;            ///< uniform init half-width; 0: 1/sqrt(fan_in)
    };
    /// RPROP step-size constants (the usual ones: eta+ 1.2, eta- 0.5).
    struct RpropParams {
        double eta_plus = 1.2, eta_minus = 0.5;
        double delta_init = 0.01, delta_min = 1e-8, delta_max = 1.0;
    };

    explicit MlpValue(Config c);
    static Result<std::unique_ptr<MlpValue>> fromPayload(ByteReader& r);

    std::string kind() const override { return "mlp"; }
    int inputDim() const override { return cfg_.layers.front(); }
    double evaluate(std::span<const double> x) const override;
    /// Eight states per pass through each layer (each weight loaded once for all of them);
    /// the same doubles as evaluate().
    void evaluateBatch(std::span<const double> xs, std::span<double> out) const override;
    /// iRprop- batch fit for opt.epochs epochs; step sizes persist across calls (warm start).
    FitReport fit(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const FitOptions& opt) override;
    /// One gradient step of size rate (default 0.01 if rate <= 0) on the squared error at x.
    void update(std::span<const double> x, double target, double rate) override;
    void savePayload(ByteWriter& w) const override;
    std::size_t parameterCount() const override { return params_.size(); }
    std::string describe() const override;
    std::unique_ptr<ValueFunction> clone() const override { return std::make_unique<MlpValue>(*this); }

    /// Mean squared error (target units) and its gradient w.r.t. all parameters on (X, y).
    double lossAndGradient(const Eigen::MatrixXd& X, const Eigen::VectorXd& y,
                           std::vector<double>& grad, int threads = 1) const;
    std::vector<double>& parameters() { return params_; }
    const Config& config() const { return cfg_; }
    void setRprop(RpropParams p) { rprop_ = p; }

private:
    /// The buffers of the gradient on one (X, y), made once per fit: every epoch reuses them, so
    /// the epochs allocate nothing (a fresh set per epoch was a third of a fitted-VI run, in
    /// page faults).
    struct GradWorkspace;
    GradWorkspace makeWorkspace(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, int threads) const;
    /// lossAndGradient over the workspace's (X, y).
    double gradient(GradWorkspace& ws, std::vector<double>& grad) const;
    /// Sum of squared errors (scaled net units) and gradient over chunk t of the workspace.
    double chunkGradient(GradWorkspace& ws, std::size_t t) const;
    std::size_t wOffset(std::size_t l) const { return offsets_[l]; }
    std::size_t bOffset(std::size_t l) const {
        return offsets_[l] + static_cast<std::size_t>(cfg_.layers[l + 1] * cfg_.layers[l]);
    }

    Config cfg_;
    std::vector<std::size_t> offsets_;  ///< start of layer l's weights (then its biases)
    std::vector<double> params_;
    std::vector<double> step_;          ///< RPROP per-parameter step sizes
    std::vector<double> prev_grad_;
    RpropParams rprop_;
};

}  // namespace rc2d::valuefn
