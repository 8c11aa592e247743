// SPDX-License-Identifier: MIT
#include "valuefn/mlp_value.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <span>
#include <vector>

namespace rc2d::valuefn {
namespace {

TEST(MlpValue, ForwardPassMatchesAHandComputedNet) {
    // 2-1-1 net: h = sigmoid(w1*x1 + w2*x2 + b), out = offset + scale*(v*h + c).
    MlpValue m({.layers = {2, 1, 1}, .output_offset = 1.0, .output_scale = 2.0});
    auto& p = m.parameters();
    ASSERT_EQ(p.size(), 5U);  // layer 0: W(1x2), b(1); layer 1: W(1x1), b(1)
    p = {0.5, -1.0, 0.25, 3.0, -0.5};
    const double h = 1.0 / (1.0 + std::exp(-(0.5 * 0.2 - 1.0 * 0.4 + 0.25)));
    EXPECT_NEAR(m.evaluate(std::array{0.2, 0.4}), 1.0 + 2.0 * (3.0 * h - 0.5), 1e-14);
}

TEST(MlpValue, SigmoidIsWithinAFewUlpOfTheLibraryExpAndSaturates) {
    // The truth: 1 / (1 + std::exp(-z)) in long double (the library's exp, more precision).
    double worst = 0.0;
    for (double z = -60.0; z <= 60.0; z += 0.0137) {
        const long double e = std::exp(-static_cast<long double>(z));
        const double truth = static_cast<double>(1.0L / (1.0L + e));
        worst = std::max(worst, std::abs(mlpSigmoid(z) - truth) / truth);
    }
    EXPECT_LT(worst, 8e-16);  // a few ulp
    EXPECT_EQ(mlpSigmoid(0.0), 0.5);
    EXPECT_EQ(mlpSigmoid(800.0), 1.0);   // beyond the clamp: still the right limit
    EXPECT_LT(mlpSigmoid(-800.0), 1e-300);
    EXPECT_GE(mlpSigmoid(-800.0), 0.0);
}

TEST(MlpValue, BatchGivesExactlyTheSingleStateValuesForAnyBatchSizeAndPosition) {
    // 11-40-40-1 (the shipped residual's shape) and a narrow odd one: every batch size 1..21 and
    // every position in it (the last, partial pass pads) gives evaluate()'s double, bit for bit.
    for (const std::vector<int>& layers : {std::vector<int>{11, 40, 40, 1}, std::vector<int>{3, 5, 1}}) {
        MlpValue m({.layers = layers, .output_offset = 0.5, .output_scale = 7.0, .seed = 4});
        const auto d = static_cast<std::size_t>(layers[0]);
        std::mt19937_64 g(2);
        std::uniform_real_distribution<double> u(-0.5, 1.5);
        std::vector<double> xs(21 * d);
        for (double& x : xs) x = u(g);
        for (std::size_t n = 1; n <= 21; ++n) {
            std::vector<double> out(n, -1.0);
            m.evaluateBatch(std::span<const double>(xs.data(), n * d), out);
            for (std::size_t i = 0; i < n; ++i)
                EXPECT_EQ(out[i], m.evaluate(std::span<const double>(xs.data() + i * d, d)))
                    << "batch " << n << " row " << i;
        }
    }
}

TEST(MlpValue, GradientMatchesFiniteDifferences) {
    MlpValue m({.layers = {3, 5, 4, 1}, .output_offset = 0.5, .output_scale = 3.0, .seed = 9});
    Eigen::MatrixXd X = Eigen::MatrixXd::Random(40, 3).cwiseAbs();
    Eigen::VectorXd y = Eigen::VectorXd::Random(40);
    std::vector<double> g;
    const double loss = m.lossAndGradient(X, y, g, 1);
    EXPECT_NEAR(loss, meanSquaredError(m, X, y), 1e-12);
    for (std::size_t i = 0; i < g.size(); i += 3) {
        const double keep = m.parameters()[i];
        std::vector<double> dummy;
        m.parameters()[i] = keep + 1e-6;
        const double lp = m.lossAndGradient(X, y, dummy, 1);
        m.parameters()[i] = keep - 1e-6;
        const double lm = m.lossAndGradient(X, y, dummy, 1);
        m.parameters()[i] = keep;
        EXPECT_NEAR(g[i], (lp - lm) / 2e-6, 1e-6) << "parameter " << i;
    }
    // Two threads: the same gradient up to summation order.
    std::vector<double> g2;
    Eigen::MatrixXd Xb = Eigen::MatrixXd::Random(2000, 3).cwiseAbs();
    Eigen::VectorXd yb = Eigen::VectorXd::Random(2000);
    m.lossAndGradient(Xb, yb, g, 1);
    m.lossAndGradient(Xb, yb, g2, 2);
    for (std::size_t i = 0; i < g.size(); ++i) EXPECT_NEAR(g[i], g2[i], 1e-12);
}

TEST(MlpValue, RpropFitsASmoothFunctionAndDecreasesTheLoss) {
    // f(x) = 10 + 5 sin(3 x0) + 4 x1^2 on [0,1]^2, the kind of smooth bowl a value looks like.
    std::mt19937_64 gen(1);
    std::uniform_real_distribution<double> u(0, 1);
    Eigen::MatrixXd X(400, 2);
    Eigen::VectorXd y(400);
    for (int i = 0; i < 400; ++i) {
        X(i, 0) = u(gen);
        X(i, 1) = u(gen);
        y(i) = 10 + 5 * std::sin(3 * X(i, 0)) + 4 * X(i, 1) * X(i, 1);
    }
    MlpValue m({.layers = {2, 12, 1}, .output_offset = 10.0, .output_scale = 5.0});
    const auto r1 = m.fit(X, y, {.epochs = 50});
    const auto r2 = m.fit(X, y, {.epochs = 1950});
    EXPECT_LT(r1.final_mse, r1.initial_mse);
    EXPECT_LT(r2.final_mse, r1.final_mse);
    EXPECT_LT(r2.final_mse, 0.01);  // variance of y is about 4; RMS error < 0.1 cycles
    EXPECT_NEAR(m.evaluate(std::array{0.5, 0.5}), 10 + 5 * std::sin(1.5) + 1.0, 0.3);
}

TEST(MlpValue, OnlineUpdateMovesTowardsTheTarget) {
    MlpValue m({.layers = {2, 4, 1}});
    const std::array x{0.3, 0.8};
    const double before = m.evaluate(x);
    for (int i = 0; i < 200; ++i) m.update(x, before + 1.0, 0.05);
    EXPECT_NEAR(m.evaluate(x), before + 1.0, 0.05);
}

}  // namespace
}  // namespace rc2d::valuefn
