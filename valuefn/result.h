// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <utility>
#include <variant>

namespace rc2d::valuefn {

/// A value or an error message (an expected-like result; no exceptions on load paths).
template <class T>
class Result {
public:
    Result(T value) : v_(std::move(value)) {}  // NOLINT(google-explicit-constructor)
    /// An error result carrying a human-readable message.
    static Result error(std::string message) { return Result(Error{std::move(message)}); }

    bool ok() const { return std::holds_alternative<T>(v_); }
    explicit operator bool() const { return ok(); }
    T& value() { return std::get<T>(v_); }
    const T& value() const { return std::get<T>(v_); }
    const std::string& message() const { return std::get<Error>(v_).message; }

private:
    struct Error {
        std::string message;
    };
    explicit Result(Error e) : v_(std::move(e)) {}
    std::variant<T, Error> v_;
};

}  // namespace rc2d::valuefn
