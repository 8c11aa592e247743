// SPDX-License-Identifier: MIT
#include "valuefn/case_base_value.h"

#include <gtest/gtest.h>

#include <array>
#include <random>

namespace rc2d::valuefn {
namespace {

TEST(CaseBaseValue, ExactOnStoredPointsAndInverseDistanceBetween) {
    CaseBaseValue cb({.dim = 2, .capacity = 10, .k = 2, .merge_radius = 0.01, .initial_value = 0});
    cb.update(std::array{0.0, 0.0}, 10.0, 0.0);
    cb.update(std::array{1.0, 0.0}, 20.0, 0.0);
    cb.update(std::array{0.0, 1.0}, 40.0, 0.0);
    EXPECT_EQ(cb.size(), 3U);
    EXPECT_DOUBLE_EQ(cb.evaluate(std::array{1.0, 0.0}), 20.0);
    EXPECT_DOUBLE_EQ(cb.evaluate(std::array{0.0, 1.0}), 40.0);
    // At (0.25, 0): neighbours (0,0) at 0.25 and (1,0) at 0.75; weights 4 and 4/3.
    EXPECT_NEAR(cb.evaluate(std::array{0.25, 0.0}), (4 * 10.0 + 4.0 / 3 * 20.0) / (4 + 4.0 / 3), 1e-12);
}

TEST(CaseBaseValue, UpdatesNearACaseRefineItInsteadOfAdding) {
    CaseBaseValue cb({.dim = 2, .capacity = 10, .k = 1, .merge_radius = 0.1, .initial_value = 0});
    cb.update(std::array{0.5, 0.5}, 2.0, 0.0);
    cb.update(std::array{0.52, 0.5}, 4.0, 0.0);  // within the radius: running mean
    EXPECT_EQ(cb.size(), 1U);
    EXPECT_DOUBLE_EQ(cb.evaluate(std::array{0.5, 0.5}), 3.0);
}

TEST(CaseBaseValue, ManagementKeepsTheCapacityAndTheMeanValue) {
    CaseBaseValue cb({.dim = 2, .capacity = 50, .k = 3, .merge_radius = 0.001, .initial_value = 0});
    std::mt19937_64 gen(3);
    std::uniform_real_distribution<double> u(0, 1);
    for (int i = 0; i < 2000; ++i) {
        const double x = u(gen), y = u(gen);
        cb.update(std::array{x, y}, 5.0, 0.0);
    }
    EXPECT_LE(cb.size(), 50U);
    EXPECT_GT(cb.size(), 10U);
    EXPECT_GT(cb.mergeRadius(), 0.001);
    // Every target was 5, so merging must keep every case at 5.
    EXPECT_NEAR(cb.evaluate(std::array{0.3, 0.6}), 5.0, 1e-9);
}

}  // namespace
}  // namespace rc2d::valuefn
