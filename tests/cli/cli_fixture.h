// SPDX-License-Identifier: MIT
#pragma once

// Shared by the CLI tests: a scratch directory with bad input files, and checks on what rc2d
// printed.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "run_rc2d.h"

namespace rc2d::cli_test {

namespace fs = std::filesystem;

class CliTest : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = fs::temp_directory_path() /
               ("rc2d_cli_" + std::to_string(::getpid()) + "_" + info->test_suite_name() + "_" + info->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    /// Writes `bytes` to dir/name and returns the path.
    std::string file(const std::string& name, const std::string& bytes) const {
        const fs::path p = dir_ / name;
        std::ofstream(p, std::ios::binary) << bytes;
        return p.string();
    }
    /// An empty file.
    std::string emptyFile(const std::string& name = "empty") const { return file(name, ""); }
    /// Bytes that are no text: NUL, ESC sequences, a bell, high bytes.
    std::string binaryFile(const std::string& name = "binary.bin") const {
        std::string b = "\x1b[2J\x1b]0;owned\x07";
        for (int i = 0; i < 512; ++i) b += static_cast<char>((i * 37 + 11) & 0xff);
        return file(name, b);
    }
    /// The first `bytes` bytes of a bundled file (a copy cut short).
    std::string truncatedCopy(const fs::path& source, std::size_t bytes, const std::string& name) const {
        std::ifstream in(source, std::ios::binary);
        std::string all{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
        return file(name, all.substr(0, bytes));
    }
    /// A directory where a file is expected.
    std::string directory(const std::string& name = "a_dir") const {
        fs::create_directories(dir_ / name);
        return (dir_ / name).string();
    }
    static fs::path data(const std::string& rel) { return sourceDir() / "tests" / "data" / rel; }
    static std::string repo(const std::string& rel) { return (sourceDir() / rel).string(); }

    fs::path dir_;
};

/// The canonical situation set (a valid eval input), relative to the source tree.
inline const std::string kCanonical = "config/benchmark/intercept_1000.jsonl";

/// A bundled replay test log.
inline std::string replayData(const std::string& name) {
    return (sourceDir() / "tests/data/replay" / name).string();
}

/// The run ended by itself (no crash, no timeout) with a non-zero status and one error line
/// "rc2d SUB: ..." holding `needle`; nothing raw from the input reached the terminal.
inline void expectError(const Outcome& o, const std::string& sub, const std::string& needle, int status = 2) {
    ASSERT_TRUE(o.exited) << o.describe();
    EXPECT_EQ(o.status, status) << o.describe();
    const std::string prefix = sub.empty() ? "rc2d: " : "rc2d " + sub + ": ";
    EXPECT_EQ(o.err.rfind(prefix, 0), 0u) << "error not in the form '" << prefix << "message': " << o.describe();
    EXPECT_NE(o.err.find(needle), std::string::npos) << "missing '" << needle << "': " << o.describe();
    EXPECT_FALSE(hasRawBytes(o.err)) << o.describe();
    EXPECT_FALSE(hasRawBytes(o.out)) << o.describe();
}

}  // namespace rc2d::cli_test
