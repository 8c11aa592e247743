// SPDX-License-Identifier: MIT
#pragma once

#include <memory>
#include <string>

#include <spdlog/logger.h>

namespace rc2d::agent {

/// A named logger writing to stderr (so stdout stays clean for --json output). Components take
/// a logger as a parameter; this is only called at the composition root.
/// level: "trace", "debug", "info", "warn", "error", "off".
std::shared_ptr<spdlog::logger> makeLogger(const std::string& name, const std::string& level);

/// The logger of a long-running process (player, coach): stderr, and with a non-empty
/// `log_file` that file too (appended), which then gets everything at `level` while the
/// terminal only gets warnings and worse. Flushed at every info line.
std::shared_ptr<spdlog::logger> makeProcessLogger(const std::string& name, const std::string& level,
                                                  const std::string& log_file);

}  // namespace rc2d::agent
