// SPDX-License-Identifier: MIT
#include "valuefn/baselined_value.h"

#include <gtest/gtest.h>

#include <array>
#include <random>
#include <stdexcept>

#include "valuefn/mlp_value.h"
#include "valuefn/value_file.h"

namespace rc2d::valuefn {
namespace {

std::unique_ptr<BaselinedValue> make(std::uint64_t seed = 3) {
    return std::make_unique<BaselinedValue>(
        KinematicParams{}, std::make_unique<MlpValue>(MlpValue::Config{.layers = {9, 8, 1}, .seed = seed}));
}

std::array<double, 6> randomState(std::mt19937_64& g) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    return {u(g), u(g), u(g), u(g), 0.3 + 0.5 * u(g), u(g)};
}

TEST(BaselinedValue, IsTheKinematicEstimatePlusTheResidualOverStateAndFeatures) {
    auto v = make();
    const auto& residual = v->residual();
    std::mt19937_64 g(1);
    for (int i = 0; i < 20; ++i) {
        const auto x = randomState(g);
        const auto s = denormaliseInterceptState(x);
        const auto e = kinematicEstimate(s, KinematicParams{});
        const auto f = kinematicFeatures(s, kinematicEstimates(s, KinematicParams{}, 1), 3);
        const std::array<double, 9> in{x[0], x[1], x[2], x[3], x[4], x[5], f[0], f[1], f[2]};
        EXPECT_DOUBLE_EQ(v->evaluate(x), e.cycles + residual.evaluate(in));
        EXPECT_DOUBLE_EQ(v->baseline(x), e.cycles);
        for (double fi : f) {
            EXPECT_GE(fi, 0.0);
            EXPECT_LE(fi, 1.0);
        }
    }
}

TEST(BaselinedValue, ElevenInputResidualsGetTheDelayedEstimatesToo) {
    BaselinedValue v(KinematicParams{}, std::make_unique<MlpValue>(MlpValue::Config{.layers = {11, 5, 1}, .seed = 2}));
    std::mt19937_64 g(4);
    for (int i = 0; i < 10; ++i) {
        const auto x = randomState(g);
        const auto s = denormaliseInterceptState(x);
        const auto in = v.residualInput(x);
        EXPECT_DOUBLE_EQ(in[9], std::min(kinematicEstimate(s, KinematicParams{}, 1).cycles, 60.0) / 60.0);
        EXPECT_DOUBLE_EQ(in[10], std::min(kinematicEstimate(s, KinematicParams{}, 2).cycles, 60.0) / 60.0);
        EXPECT_GE(in[10], in[9]);  // a later first dash never catches earlier
        EXPECT_GE(in[9], in[6]);
        EXPECT_DOUBLE_EQ(v.evaluate(x), kinematicCycles(s, KinematicParams{}) +
                                            v.residual().evaluate(std::span<const double>(in.data(), 11)));
    }
    auto back = decodeValue(encodeValue(v, ""));
    ASSERT_TRUE(back.ok()) << back.message();
    const std::array<double, 6> x{0.3, 0.5, 0.5, 0.5, 0.4, 0.7};
    EXPECT_EQ(back.value().value->evaluate(x), v.evaluate(x));
}

TEST(BaselinedValue, BatchGivesExactlyTheSingleStateValuesAlsoWhenStatesShareAllButTheBody) {
    // Rows that differ only in the body angle x[5] (the lookahead's turn successors) share their
    // kinematic estimates inside evaluateBatch; every value must still be evaluate()'s double.
    for (int dim : {9, 11}) {
        BaselinedValue v(KinematicParams{}, std::make_unique<MlpValue>(MlpValue::Config{
                                                .layers = {dim, 40, 40, 1}, .output_scale = 3.0, .seed = 5}));
        std::mt19937_64 g(7);
        std::vector<double> xs;
        for (int group = 0; group < 30; ++group) {  // 30 groups of 1..5 rows, 100+ rows in all
            const auto base = randomState(g);
            const int rows = 1 + group % 5;
            for (int r = 0; r < rows; ++r) {
                auto x = base;
                x[5] = std::uniform_real_distribution<double>(0.0, 1.0)(g);
                xs.insert(xs.end(), x.begin(), x.end());
            }
        }
        const std::size_t n = xs.size() / 6;
        ASSERT_GT(n, 64U);  // more than one internal chunk
        std::vector<double> out(n);
        v.evaluateBatch(xs, out);
        for (std::size_t i = 0; i < n; ++i)
            EXPECT_EQ(out[i], v.evaluate(std::span<const double>(xs.data() + 6 * i, 6))) << "row " << i;
    }
}

TEST(BaselinedValue, FitLearnsOnlyWhatTheBaselineMisses) {
    // Targets = baseline + 1 + 2 * alpha/pi: the residual has to learn a plane in one input.
    auto v = make();
    std::mt19937_64 g(2);
    const int n = 400;
    Eigen::MatrixXd X(n, 6);
    Eigen::VectorXd y(n);
    for (int i = 0; i < n; ++i) {
        const auto x = randomState(g);
        for (int c = 0; c < 6; ++c) X(i, c) = x[static_cast<std::size_t>(c)];
        y(i) = v->baseline(x) + 1.0 + 2.0 * x[5];
    }
    FitOptions fo;
    fo.epochs = 400;
    const auto rep = v->fit(X, y, fo);
    EXPECT_LT(rep.final_mse, 0.01);
    EXPECT_LT(rep.final_mse, rep.initial_mse / 20.0);
    for (int i = 0; i < 5; ++i) {
        const auto x = randomState(g);
        EXPECT_NEAR(v->evaluate(x), v->baseline(x) + 1.0 + 2.0 * x[5], 0.3);
    }
}

TEST(BaselinedValue, RoundTripsThroughTheFileFormatAndRejectsDamage) {
    auto v = make(7);
    const auto bytes = encodeValue(*v, "meta");
    auto r = decodeValue(bytes);
    ASSERT_TRUE(r.ok()) << r.message();
    EXPECT_EQ(r.value().value->kind(), "baselined");
    const std::array<double, 6> x{0.2, 0.6, 0.5, 0.4, 0.5, 0.3};
    EXPECT_EQ(r.value().value->evaluate(x), v->evaluate(x));
    EXPECT_EQ(encodeValue(*r.value().value, "meta"), bytes);
    for (std::size_t n = 0; n < bytes.size(); n += 7) {
        std::vector<std::uint8_t> cut(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(n));
        EXPECT_FALSE(decodeValue(cut).ok()) << "accepted a file cut at " << n;
    }
}

TEST(BaselinedValue, PayloadErrorsAreNamed) {
    auto v = make();
    ByteWriter w;
    v->savePayload(w);
    auto bytes = w.bytes();
    // The nested residual announces more bytes than there are.
    {
        auto cut = bytes;
        cut.resize(cut.size() - 4);
        ByteReader r(cut.data(), cut.size());
        auto res = BaselinedValue::fromPayload(r);
        ASSERT_FALSE(res.ok());
        EXPECT_NE(res.message().find("truncated"), std::string::npos) << res.message();
    }
    // A residual of the wrong width is refused at construction and at load.
    EXPECT_THROW(BaselinedValue(KinematicParams{}, std::make_unique<MlpValue>(MlpValue::Config{.layers = {6, 4, 1}})),
                 std::invalid_argument);
    ByteWriter bad;
    bad.bytes().reserve(1024);  // (GCC 12 warns falsely about growing an empty vector here)
    for (int i = 0; i < 5; ++i) bad.put<double>(1.0);
    bad.putString("mlp");
    ByteWriter inner;
    MlpValue(MlpValue::Config{.layers = {6, 4, 1}}).savePayload(inner);
    bad.put<std::uint64_t>(inner.bytes().size());
    for (std::uint8_t b : inner.bytes()) bad.put<std::uint8_t>(b);
    ByteReader r(bad.bytes().data(), bad.bytes().size());
    auto res = BaselinedValue::fromPayload(r);
    ASSERT_FALSE(res.ok());
    EXPECT_NE(res.message().find("expected 9 or 11"), std::string::npos) << res.message();
}

}  // namespace
}  // namespace rc2d::valuefn
