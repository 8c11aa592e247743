// SPDX-License-Identifier: MIT
#include "agent/logging.h"

#include <vector>

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

namespace rc2d::agent {

std::shared_ptr<spdlog::logger> makeLogger(const std::string& name, const std::string& level) {
    auto sink = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
    auto logger = std::make_shared<spdlog::logger>(name, sink);
    logger->set_level(spdlog::level::from_str(level));
    logger->set_pattern("[%H:%M:%S.%e] [%n] [%^%l%$] %v");
    return logger;
}

std::shared_ptr<spdlog::logger> makeProcessLogger(const std::string& name, const std::string& level,
                                                  const std::string& log_file) {
    std::vector<spdlog::sink_ptr> sinks;
    auto err = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
    sinks.push_back(err);
    if (!log_file.empty()) {
        err->set_level(spdlog::level::warn);
        sinks.push_back(std::make_shared<spdlog::sinks::basic_file_sink_mt>(log_file, true));
    }
    auto log = std::make_shared<spdlog::logger>(name, sinks.begin(), sinks.end());
    log->set_level(spdlog::level::from_str(level));
    log->set_pattern("[%H:%M:%S.%e] [%n] [%l] %v");
    log->flush_on(spdlog::level::info);
    return log;
}

}  // namespace rc2d::agent
