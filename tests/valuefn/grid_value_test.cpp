// SPDX-License-Identifier: MIT
#include "valuefn/grid_value.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

namespace rc2d::valuefn {
namespace {

double eval(const ValueFunction& f, std::initializer_list<double> x) {
    std::vector<double> v(x);
    return f.evaluate(v);
}

TEST(GridValue, MultilinearReproducesALinearFunctionExactly) {
    // A multilinear interpolant is exact for f(x,y) = 1 + 2x + 3y: fit the nodes, probe between.
    GridValue g({3, 5}, GridValue::Mode::Multilinear, 0.0);
    Eigen::MatrixXd X(15, 2);
    Eigen::VectorXd y(15);
    int k = 0;
    for (int j = 0; j < 5; ++j)
        for (int i = 0; i < 3; ++i) {
            X(k, 0) = i / 2.0;
            X(k, 1) = j / 4.0;
            y(k) = 1 + 2 * X(k, 0) + 3 * X(k, 1);
            ++k;
        }
    const auto rep = g.fit(X, y, {});
    EXPECT_NEAR(rep.final_mse, 0.0, 1e-20);
    EXPECT_NEAR(eval(g, {0.3, 0.7}), 1 + 0.6 + 2.1, 1e-12);
    EXPECT_NEAR(eval(g, {0.9, 0.05}), 1 + 1.8 + 0.15, 1e-12);
    // Bilinear corner weights by hand at (0.25, 0.125): between nodes (0,0),(1,0),(0,1),(1,1)
    // with fractions 0.5 and 0.5 -> mean of the four node values.
    const double v00 = 1, v10 = 2, v01 = 1.75, v11 = 2.75;
    EXPECT_NEAR(eval(g, {0.25, 0.125}), (v00 + v10 + v01 + v11) / 4, 1e-12);
}

TEST(GridValue, CellModeAveragesTargetsInTheCell) {
    GridValue g({2, 2}, GridValue::Mode::Cell, 7.0);
    g.update(std::array{0.1, 0.1}, 4.0, 0.0);
    g.update(std::array{0.2, 0.0}, 6.0, 0.0);
    EXPECT_DOUBLE_EQ(eval(g, {0.0, 0.0}), 5.0);   // mean of 4 and 6
    EXPECT_DOUBLE_EQ(eval(g, {0.9, 0.9}), 7.0);   // untouched: the initial value
    g.update(std::array{0.9, 0.8}, 1.0, 0.5);    // fixed rate: 7 + 0.5*(1-7)
    EXPECT_DOUBLE_EQ(eval(g, {1.0, 1.0}), 4.0);
}

TEST(GridValue, SixDimensionalSizesFromTheConfig) {
    GridValue g({4, 4, 4, 4, 4, 5}, GridValue::Mode::Multilinear, 0.0);
    EXPECT_EQ(g.parameterCount(), 5120U);
    // Clamping: out-of-range states evaluate like the boundary.
    g.update(std::array{1.0, 1.0, 1.0, 1.0, 1.0, 1.0}, 3.0, 0.0);
    EXPECT_DOUBLE_EQ(eval(g, {2.0, 5.0, 1.0, 1.0, 3.0, 1.0}), 3.0);
}

TEST(GridValue, CellModeRoundsToTheNearestNodeLikeLround) {
    // Node i holds value i; a probe at u = x * (nodes - 1) must land on node lround(u), also at
    // the half-way points and just below them (0.49999999999999994 rounds down).
    GridValue g({5}, GridValue::Mode::Cell, 0.0);
    for (int i = 0; i < 5; ++i) g.update(std::array{i / 4.0}, double(i), 1.0);
    for (double u : {0.0, 0.5, 1.5, 2.5, 3.5, 4.0, 0.49999999999999994, std::nextafter(2.5, 0.0),
                     std::nextafter(1.5, 2.0), 3.2, 0.7}) {
        const double x = u / 4.0;  // exact: a power of two
        EXPECT_EQ(eval(g, {x}), double(std::lround(u))) << "u = " << u;
    }
}

}  // namespace
}  // namespace rc2d::valuefn
