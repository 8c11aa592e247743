// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <vector>

#include "valuefn/result.h"
#include "valuefn/value_function.h"

namespace rc2d::valuefn {

/// A regular grid over [0,1]^d with one value per node. Multilinear mode interpolates the
/// 2^d surrounding nodes (and spreads updates over them by the same weights); cell mode uses
/// the nearest node only (a lookup table, the paper's grid). Each node keeps a visit weight so
/// rate <= 0 updates are exact sample averages.
class GridValue final : public ValueFunction {
public:
    enum class Mode : std::uint8_t { Cell = 0, Multilinear = 1 };

    /// nodes[i] >= 1 nodes along dimension i (1 means the dimension is ignored).
    GridValue(std::vector<int> nodes, Mode mode, double initial_value);
    /// Reads a payload written by savePayload.
    static Result<std::unique_ptr<GridValue>> fromPayload(ByteReader& r);

    std::string kind() const override { return "grid"; }
    int inputDim() const override { return static_cast<int>(nodes_.size()); }
    double evaluate(std::span<const double> x) const override;
    /// Batch: each node gets the weighted mean of the targets that touch it (others unchanged).
    FitReport fit(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const FitOptions& opt) override;
    void update(std::span<const double> x, double target, double rate) override;
    void savePayload(ByteWriter& w) const override;
    std::size_t parameterCount() const override { return values_.size(); }
    std::string describe() const override;
    std::unique_ptr<ValueFunction> clone() const override {
        return std::make_unique<GridValue>(*this);
    }

    const std::vector<int>& nodes() const { return nodes_; }
    Mode mode() const { return mode_; }
    /// Value stored at a node (flat index, dimension 0 fastest).
    double nodeValue(std::size_t flat) const { return values_[flat]; }

private:
    /// Calls fn(flat_index, weight) for each node that x touches.
    template <class Fn>
    void forEachNode(std::span<const double> x, Fn&& fn) const;

    std::vector<int> nodes_;
    std::vector<std::size_t> stride_;
    Mode mode_;
    std::vector<double> values_;
    std::vector<double> weights_;  ///< accumulated visit weight per node
};

}  // namespace rc2d::valuefn
