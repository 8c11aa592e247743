// SPDX-License-Identifier: MIT
#include "valuefn/value_file.h"

#include <gtest/gtest.h>

#include <array>
#include <filesystem>

#include "valuefn/case_base_value.h"
#include "valuefn/grid_value.h"
#include "valuefn/mlp_value.h"

namespace rc2d::valuefn {
namespace {

std::vector<std::unique_ptr<ValueFunction>> samples() {
    std::vector<std::unique_ptr<ValueFunction>> v;
    auto g = std::make_unique<GridValue>(std::vector<int>{3, 4}, GridValue::Mode::Multilinear, 2.0);
    g->update(std::array{0.4, 0.7}, 9.0, 0.0);
    v.push_back(std::move(g));
    auto c = std::make_unique<CaseBaseValue>(CaseBaseValue::Config{.dim = 2, .capacity = 5});
    c->update(std::array{0.1, 0.2}, 3.0, 0.0);
    c->update(std::array{0.9, 0.2}, 6.0, 0.0);
    v.push_back(std::move(c));
    v.push_back(std::make_unique<MlpValue>(MlpValue::Config{.layers = {2, 7, 3, 1}, .seed = 4}));
    return v;
}

TEST(ValueFile, RoundTripPreservesEveryKindExactly) {
    for (const auto& f : samples()) {
        const auto bytes = encodeValue(*f, R"({"note":"x"})");
        auto r = decodeValue(bytes);
        ASSERT_TRUE(r.ok()) << f->kind() << ": " << r.message();
        EXPECT_EQ(r.value().metadata, R"({"note":"x"})");
        EXPECT_EQ(r.value().value->kind(), f->kind());
        for (double a : {0.0, 0.33, 0.9})
            EXPECT_EQ(r.value().value->evaluate(std::array{a, 1 - a}), f->evaluate(std::array{a, 1 - a}));
        EXPECT_EQ(encodeValue(*r.value().value, R"({"note":"x"})"), bytes);
    }
}

TEST(ValueFile, EveryTruncationIsRejected) {
    const auto f = samples();
    const auto bytes = encodeValue(*f[2], "{}");
    for (std::size_t n = 0; n < bytes.size(); ++n) {
        std::vector<std::uint8_t> cut(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(n));
        EXPECT_FALSE(decodeValue(cut).ok()) << "accepted a file cut at " << n;
    }
}

TEST(ValueFile, AFlippedByteAnywhereIsRejected) {
    const auto f = samples();
    const auto bytes = encodeValue(*f[0], "{}");
    for (std::size_t i = 0; i < bytes.size(); ++i) {
        auto bad = bytes;
        bad[i] ^= 0x10;
        EXPECT_FALSE(decodeValue(bad).ok()) << "accepted a flip at byte " << i;
    }
    auto bad = bytes;
    bad[bytes.size() / 2] ^= 0x01;
    EXPECT_NE(decodeValue(bad).message().find("checksum"), std::string::npos);
}

TEST(ValueFile, SaveIsAtomicAndLoadNamesTheFile) {
    const auto dir = std::filesystem::temp_directory_path() / "rc2d_value_file_test";
    std::filesystem::create_directories(dir);
    const std::string path = (dir / "v.rc2dv").string();
    const auto f = samples();
    ASSERT_TRUE(saveValue(path, *f[1], "m").ok());
    EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
    auto r = loadValue(path);
    ASSERT_TRUE(r.ok()) << r.message();
    EXPECT_EQ(r.value().value->kind(), "casebase");
    std::filesystem::resize_file(path, std::filesystem::file_size(path) - 3);
    auto t = loadValue(path);
    ASSERT_FALSE(t.ok());
    EXPECT_NE(t.message().find(path), std::string::npos);
    EXPECT_NE(t.message().find("truncated"), std::string::npos) << t.message();
    EXPECT_FALSE(loadValue((dir / "missing").string()).ok());
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace rc2d::valuefn
