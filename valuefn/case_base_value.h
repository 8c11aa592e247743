// SPDX-License-Identifier: MIT
#pragma once

#include <vector>

#include "valuefn/case_index.h"
#include "valuefn/result.h"
#include "valuefn/value_function.h"

namespace rc2d::valuefn {

/// A case base: stored (state, value) cases, k-nearest-neighbour regression with inverse
/// distance weights (exact on a stored point), and case-base management: an update within
/// merge_radius of a case refines that case; farther away it adds a case; when the base is
/// full the radius grows by 25% and cases closer than it are merged (count-weighted), so the
/// base covers the visited region with at most `capacity` cases. Neighbours are found through
/// a KD-tree (CaseIndex), exactly as a linear scan finds them: ties go to the older case.
class CaseBaseValue final : public ValueFunction {
public:
    struct Config {
        int dim = 6;
        int capacity = 2000;
        int k = 4;
        double merge_radius = 0.02;  ///< in normalised units
        double initial_value = 0.0;  ///< returned while the base is empty
    };
    explicit CaseBaseValue(Config c);
    static Result<std::unique_ptr<CaseBaseValue>> fromPayload(ByteReader& r);

    std::string kind() const override { return "casebase"; }
    int inputDim() const override { return cfg_.dim; }
    double evaluate(std::span<const double> x) const override;
    /// evaluate() of every row, bit for bit; rows that agree in all coordinates but the last
    /// (the turn successors of one decision) share one kNN pass (CaseIndex::nearestSharedPrefix).
    void evaluateBatch(std::span<const double> xs, std::span<double> out) const override;
    /// Batch: update() for every sample, in order.
    FitReport fit(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const FitOptions& opt) override;
    void update(std::span<const double> x, double target, double rate) override;
    void savePayload(ByteWriter& w) const override;
    std::size_t parameterCount() const override { return size() * (cfg_.dim + 1); }
    std::string describe() const override;
    std::unique_ptr<ValueFunction> clone() const override {
        return std::make_unique<CaseBaseValue>(*this);
    }

    std::size_t size() const { return values_.size(); }
    double mergeRadius() const { return radius_; }
    const Config& config() const { return cfg_; }

private:
    void compact();
    /// The inverse-distance-weighted value of `have` neighbours in (distance², index) order.
    double weighted(const double* d2, const std::size_t* idx, int have) const;

    Config cfg_;
    double radius_;
    CaseIndex index_;             ///< the case positions and their kNN search
    std::vector<double> values_;
    std::vector<double> counts_;  ///< how many targets each case has absorbed
};

}  // namespace rc2d::valuefn
