// SPDX-License-Identifier: MIT
#include "agent/cli.h"

#include <cctype>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <sstream>

namespace rc2d::agent {

std::string printable(std::string_view text, std::size_t max_bytes) {
    std::string out;
    const bool cut = text.size() > max_bytes;
    if (cut) text = text.substr(0, max_bytes);
    out.reserve(text.size());
    for (const char ch : text) {
        const auto c = static_cast<unsigned char>(ch);
        if (c >= 0x20 && c < 0x7f) {
            out += ch;
        } else if (c == '\t') {
            out += "\\t";
        } else if (c == '\r') {
            out += "\\r";
        } else if (c == '\n') {
            out += "\\n";
        } else {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\x%02x", c);
            out += buf;
        }
    }
    if (cut) out += "...";
    return out;
}

namespace {

std::string prefix(std::string_view subcommand) {
    return subcommand.empty() ? std::string("rc2d: ") : "rc2d " + std::string(subcommand) + ": ";
}

}  // namespace

int fail(std::string_view subcommand, std::string_view message, int status) {
    std::cerr << prefix(subcommand) << printable(message, 2000) << '\n';
    return status;
}

void warn(std::string_view subcommand, std::string_view message) {
    std::cerr << prefix(subcommand) << "warning: " << printable(message, 2000) << '\n';
}

namespace {

std::string bounds(std::int64_t lo, std::int64_t hi) {
    if (hi == std::numeric_limits<std::int64_t>::max()) return "an integer >= " + std::to_string(lo);
    return "an integer in " + std::to_string(lo) + ".." + std::to_string(hi);
}

}  // namespace

CLI::Validator integerIn(std::int64_t lo, std::int64_t hi) {
    return CLI::Validator(
        [lo, hi](std::string& s) -> std::string {
            std::int64_t v = 0;
            const char* first = s.data();
            const char* last = s.data() + s.size();
            if (first != last && *first == '+') ++first;
            const auto [ptr, ec] = std::from_chars(first, last, v);
            if (s.empty() || ec != std::errc() || ptr != last || v < lo || v > hi)
                return "must be " + bounds(lo, hi) + ", got '" + printable(s, 40) + "'";
            return {};
        },
        bounds(lo, hi));
}

CLI::Validator integerAtLeast(std::int64_t lo) {
    return integerIn(lo, std::numeric_limits<std::int64_t>::max());
}

CLI::Validator numberIn(double lo, double hi) {
    std::ostringstream d;
    d << "a number in " << lo << ".." << hi;
    const std::string desc = d.str();
    return CLI::Validator(
        [lo, hi, desc](std::string& s) -> std::string {
            double v = 0.0;
            const char* first = s.data();
            const char* last = s.data() + s.size();
            if (first != last && *first == '+') ++first;
            const auto [ptr, ec] = std::from_chars(first, last, v);
            if (s.empty() || ec != std::errc() || ptr != last || !std::isfinite(v) || v < lo || v > hi)
                return "must be " + desc + ", got '" + printable(s, 40) + "'";
            return {};
        },
        desc);
}

CLI::Validator teamName() {
    return CLI::Validator(
        [](std::string& s) -> std::string {
            if (s.empty() || s.size() > 15) return "team name must be 1-15 characters";
            for (char c : s)
                if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_'))
                    return "team name may only hold letters, digits, - and _";
            return {};
        },
        "NAME");
}

CLI::Validator nonEmptyFile() {
    return CLI::Validator(
        [](std::string& s) -> std::string {
            namespace fs = std::filesystem;
            std::error_code ec;
            const auto st = fs::status(s, ec);
            if (!fs::exists(st)) return "no such file: " + printable(s, 200);
            if (fs::is_directory(st)) return printable(s, 200) + " is a directory, not a file";
            if (fs::is_regular_file(st) && fs::file_size(s, ec) == 0)
                return printable(s, 200) + " is empty";
            return {};
        },
        "FILE");
}

}  // namespace rc2d::agent
