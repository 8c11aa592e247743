// SPDX-License-Identifier: MIT
#pragma once

// What every `rc2d` subcommand shares on its command line: one error format
// ("rc2d SUBCOMMAND: message" on stderr), text from input files made safe for a terminal, and
// option validators with plain messages.

#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>
#include <string_view>

namespace rc2d::agent {

/// Exit status of a usage or input error (bad option, unreadable, empty or garbage input).
inline constexpr int kExitUsage = 2;
/// Exit status after Ctrl-C (128 + SIGINT, as a shell reports it).
inline constexpr int kExitInterrupted = 130;

/// `text` as it may go to a terminal: printable ASCII is kept, every other byte (control
/// characters, binary data, UTF-8) becomes \xNN (tab, CR and LF \t \r \n), and text longer than
/// max_bytes is cut with "...".
std::string printable(std::string_view text, std::size_t max_bytes = 400);

/// Prints "rc2d SUBCOMMAND: message" (message through printable(); "rc2d: message" for an empty
/// subcommand) on stderr; returns `status`.
int fail(std::string_view subcommand, std::string_view message, int status = kExitUsage);
/// Prints "rc2d SUBCOMMAND: warning: message" on stderr.
void warn(std::string_view subcommand, std::string_view message);

/// Validator: an integer in [lo, hi], "must be an integer in LO..HI, got TEXT" otherwise (also
/// for "-1" given to an unsigned option, which would otherwise wrap around).
CLI::Validator integerIn(std::int64_t lo, std::int64_t hi);
/// Validator: an integer >= lo.
CLI::Validator integerAtLeast(std::int64_t lo);
/// Validator: a finite number in [lo, hi], "must be a number in LO..HI, got TEXT" otherwise.
CLI::Validator numberIn(double lo, double hi);
/// Validator: an existing regular file (not a directory) that is not empty.
CLI::Validator nonEmptyFile();
/// Validator: a team name the server accepts ([-_a-zA-Z0-9]{1,15}).
CLI::Validator teamName();

}  // namespace rc2d::agent
