// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>

#include "sim/result/result.h"

namespace rc2d::replay {

/// Where a log stopped being readable is the project's Error (sim/result): the 1-based line
/// and what was wrong (no line: the file itself, e.g. cannot open). Readers return it next to
/// everything they read before that line.
using rc2d::Error;
using rc2d::Status;

/// Reads a text file line by line, gzip-compressed or plain (zlib detects which). A gzip
/// stream that ends early is reported as an error after the last complete line, so a
/// truncated .gz file still yields its readable lines.
class LineSource {
public:
    /// Opens path; on failure ok() is false and error() says why.
    explicit LineSource(const std::string& path);
    ~LineSource();
    LineSource(const LineSource&) = delete;
    LineSource& operator=(const LineSource&) = delete;

    bool ok() const { return !error_; }
    /// The next line without its newline; false at the end or on a read error (see error()).
    bool next(std::string& line);
    /// 1-based number of the line last returned by next().
    std::size_t lineNumber() const { return line_no_; }
    /// A read error (open failure, corrupt or truncated gzip stream), if any.
    const std::optional<Error>& error() const { return error_; }

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    std::size_t line_no_ = 0;
    std::optional<Error> error_;
};

}  // namespace rc2d::replay
