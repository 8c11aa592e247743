// SPDX-License-Identifier: MIT
#include "rig/server_config.h"

#include <unistd.h>

#include <sys/stat.h>

#include <fmt/format.h>

namespace rc2d::rig {

std::vector<std::string> serverArguments(const ServerSettings& s) {
    auto b = [](bool v) { return v ? std::string("true") : std::string("false"); };
    const bool logs = !s.log_dir.empty();
    std::vector<std::string> a = {
        fmt::format("server::port={}", s.port),
        fmt::format("server::coach_port={}", s.port + 1),
        fmt::format("server::olcoach_port={}", s.port + 2),
        // The trainer's eye makes the server wait for its (done) each cycle: exact protocol.
        "server::synch_mode=true",
        "server::auto_mode=false",
        "server::half_time=-1",
        "server::nr_normal_halfs=0",
        "server::nr_extra_halfs=0",
        "server::penalty_shoot_outs=false",
        // Trainer allowed and the referee kept: a ball out or a goal ends a trial.
        "server::coach=false",
        "server::coach_w_referee=true",
        fmt::format("server::game_logging={}", b(logs)),
        fmt::format("server::text_logging={}", b(logs)),
        fmt::format("server::fullstate_l={}", b(s.fullstate)),
        "server::fullstate_r=false",
        "server::connect_wait=100000",
        "server::kick_off_wait=100000",
    };
    if (logs) {
        a.push_back(fmt::format("server::game_log_dir={}", s.log_dir));
        a.push_back(fmt::format("server::text_log_dir={}", s.log_dir));
    }
    if (!s.noisy) {
        for (const char* kv : {"server::ball_rand=0", "server::player_rand=0", "server::kick_rand=0",
                               "server::wind_none=true", "server::wind_force=0",
                               "server::wind_rand=0", "server::tackle_rand_factor=0"})
            a.emplace_back(kv);
    }
    a.insert(a.end(), s.extra.begin(), s.extra.end());
    return a;
}

namespace {
bool isExecutableFile(const std::string& p) {
    struct stat st {};
    return ::stat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(p.c_str(), X_OK) == 0;
}
}  // namespace

std::optional<std::string> findExecutable(std::string_view name, std::string_view path_list) {
    if (name.empty()) return std::nullopt;
    if (name.find('/') != std::string_view::npos) {
        std::string p(name);
        return isExecutableFile(p) ? std::optional<std::string>(p) : std::nullopt;
    }
    std::size_t start = 0;
    while (start <= path_list.size()) {
        std::size_t end = path_list.find(':', start);
        if (end == std::string_view::npos) end = path_list.size();
        std::string_view dir = path_list.substr(start, end - start);
        if (dir.empty()) dir = ".";
        std::string p = fmt::format("{}/{}", dir, name);
        if (isExecutableFile(p)) return p;
        start = end + 1;
    }
    return std::nullopt;
}

std::string fillPlaceholders(std::string_view templ, int port, std::string_view team) {
    std::string out;
    const std::string port_s = std::to_string(port);
    for (std::size_t i = 0; i < templ.size();) {
        if (templ.compare(i, 6, "{port}") == 0) {
            out += port_s;
            i += 6;
        } else if (templ.compare(i, 6, "{team}") == 0) {
            out.append(team);
            i += 6;
        } else {
            out += templ[i++];
        }
    }
    return out;
}

}  // namespace rc2d::rig
