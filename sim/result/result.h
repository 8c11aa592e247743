// SPDX-License-Identifier: MIT
#pragma once

// The one error vocabulary of rc2d: every parser, reader and loader returns a Result<T> (a value
// or an Error), and every check that has no value to give returns a Status (Result<void>).
// No exceptions on these paths; the command line turns an Error into one line (agent/cli.h).

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <variant>

namespace rc2d {

/// What went wrong and where: a message plus, when known, the byte offset in the text read,
/// the 1-based line of a file and the file itself.
struct Error {
    std::string message;
    std::optional<std::size_t> pos;   ///< 0-based byte offset into the text that was read
    std::optional<std::size_t> line;  ///< 1-based line of the file (none: the file as a whole)
    std::string file;                 ///< the file, when the error names one

    Error() = default;
    explicit Error(std::string what) : message(std::move(what)) {}
    /// An error at byte `offset` of the text.
    static Error at(std::size_t offset, std::string what) {
        Error e(std::move(what));
        e.pos = offset;
        return e;
    }
    /// An error on 1-based line `number` of a file.
    static Error atLine(std::size_t number, std::string what) {
        Error e(std::move(what));
        e.line = number;
        return e;
    }
    /// This error, named as coming from `path`.
    Error inFile(std::string path) const {
        Error e = *this;
        e.file = std::move(path);
        return e;
    }
    /// "FILE:LINE: at byte N: message", each part only when known ("line N: " without a file).
    std::string describe() const {
        std::string out;
        if (!file.empty()) out = line ? file + ":" + std::to_string(*line) + ": " : file + ": ";
        else if (line) out = "line " + std::to_string(*line) + ": ";
        if (pos) out += "at byte " + std::to_string(*pos) + ": ";
        return out + message;
    }
};

/// A value or an Error (an expected-like result).
template <class T>
class Result {
public:
    Result(T value) : v_(std::move(value)) {}   // NOLINT(google-explicit-constructor)
    Result(Error error) : v_(std::move(error)) {}  // NOLINT(google-explicit-constructor)
    /// An error result with just a message.
    static Result error(std::string message) { return Result(Error(std::move(message))); }

    bool ok() const { return v_.index() == 0; }
    explicit operator bool() const { return ok(); }
    T& value() { return std::get<0>(v_); }
    const T& value() const { return std::get<0>(v_); }
    T& operator*() { return value(); }
    const T& operator*() const { return value(); }
    T* operator->() { return &value(); }
    const T* operator->() const { return &value(); }
    const Error& error() const { return std::get<1>(v_); }
    /// The error's message (its position not included; see Error::describe).
    const std::string& message() const { return error().message; }

private:
    std::variant<T, Error> v_;
};

/// Success or an Error: the result of an operation that has no value to give.
template <>
class Result<void> {
public:
    Result() = default;
    Result(Error error) : e_(std::move(error)) {}  // NOLINT(google-explicit-constructor)
    static Result error(std::string message) { return Result(Error(std::move(message))); }

    bool ok() const { return !e_.has_value(); }
    explicit operator bool() const { return ok(); }
    const Error& error() const { return *e_; }
    const std::string& message() const { return e_->message; }

private:
    std::optional<Error> e_;
};

using Status = Result<void>;

}  // namespace rc2d
