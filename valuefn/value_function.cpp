// SPDX-License-Identifier: MIT
#include "valuefn/value_function.h"

namespace rc2d::valuefn {

void ValueFunction::evaluateBatch(std::span<const double> xs, std::span<double> out) const {
    const auto d = static_cast<std::size_t>(inputDim());
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = evaluate(xs.subspan(i * d, d));
}

double meanSquaredError(const ValueFunction& f, const Eigen::MatrixXd& X, const Eigen::VectorXd& y) {
    if (X.rows() == 0) return 0.0;
    double sum = 0.0;
    Eigen::VectorXd row(X.cols());
    for (Eigen::Index i = 0; i < X.rows(); ++i) {
        row = X.row(i).transpose();
        const double e = f.evaluate({row.data(), static_cast<std::size_t>(row.size())}) - y(i);
        sum += e * e;
    }
    return sum / static_cast<double>(X.rows());
}

}  // namespace rc2d::valuefn
