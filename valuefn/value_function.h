// SPDX-License-Identifier: MIT
#pragma once

#include <functional>

#include <Eigen/Core>

#include <memory>
#include <span>
#include <string>

#include "valuefn/byte_io.h"

namespace rc2d::valuefn {

/// Options of a batch fit. Grids and case bases ignore what they do not use.
struct FitOptions {
    int epochs = 300;            ///< MLP: RPROP epochs over the whole batch
    double target_mse = 0.0;     ///< MLP: stop early below this mean squared error
    int threads = 1;             ///< MLP: gradient threads (fixed chunks, summed in order)
    double rate = 0.0;           ///< grid/case base: step size; <= 0 means sample averaging
    /// MLP: checked before every epoch; when it returns true the fit stops there (the value is
    /// then a partial fit, for a caller that abandons it, e.g. on Ctrl-C).
    std::function<bool()> stop{};
};

/// What a batch fit achieved (mean squared error in target units).
struct FitReport {
    double initial_mse = 0.0;
    double final_mse = 0.0;
    int epochs = 0;
};

/// A value function over a normalised state x in [0,1]^d (components outside are clamped by
/// the approximators that need a bounded domain). All learners (grid, case base, MLP) sit
/// behind this one interface so TD(1), fitted value iteration and the policy never care which.
class ValueFunction {
public:
    virtual ~ValueFunction() = default;
    /// "grid", "casebase" or "mlp": the key the file format stores.
    virtual std::string kind() const = 0;
    /// Dimension d of the state.
    virtual int inputDim() const = 0;
    /// V(x); x.size() == inputDim(). Thread-safe for concurrent const calls.
    virtual double evaluate(std::span<const double> x) const = 0;
    /// V at n = out.size() states at once: xs holds n rows of inputDim() values (row i starts
    /// at xs[i * inputDim()]), out[i] gets exactly the double evaluate(row i) returns, whatever
    /// n is and wherever the row sits in the batch. The greedy lookahead values all successors
    /// of a decision in one call; an approximator with a faster batch path (the MLP: one
    /// matrix product per layer for several states) overrides it; the default loops evaluate().
    /// No allocation; thread-safe for concurrent const calls.
    virtual void evaluateBatch(std::span<const double> xs, std::span<double> out) const;
    /// Batch fit to targets y (X: one sample per row). Returns the error before/after.
    virtual FitReport fit(const Eigen::MatrixXd& X, const Eigen::VectorXd& y,
                          const FitOptions& opt) = 0;
    /// One online step of V(x) towards target (TD(1) / Monte Carlo update); rate <= 0 means
    /// sample averaging where the approximator keeps counts.
    virtual void update(std::span<const double> x, double target, double rate) = 0;
    /// Writes the approximator's own parameters (the file header is written by saveValue).
    virtual void savePayload(ByteWriter& w) const = 0;
    /// Number of adjustable parameters (cells, cases*(d+1), weights).
    virtual std::size_t parameterCount() const = 0;
    /// A one-line human description, e.g. "grid 4x4x4x4x4x5 multilinear (5120 nodes)".
    virtual std::string describe() const = 0;
    virtual std::unique_ptr<ValueFunction> clone() const = 0;
};

/// Mean squared error of f on (X, y).
double meanSquaredError(const ValueFunction& f, const Eigen::MatrixXd& X, const Eigen::VectorXd& y);

}  // namespace rc2d::valuefn
