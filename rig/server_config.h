// SPDX-License-Identifier: MIT
#pragma once

// Pure helpers of a benchmark session: the rcssserver command line, finding a program on a
// PATH, and filling in player command templates.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rc2d::rig {

struct ServerSettings {
    int port = 6000;          ///< player port; coach (trainer) port+1, online coach port+2
    bool fullstate = false;   ///< server::fullstate_l (the tested team is the left team)
    bool noisy = false;       ///< keep the server's default noise; else all noise off
    std::string log_dir;      ///< empty: game and text logs off
    std::vector<std::string> extra;  ///< more server::key=value arguments, appended last
};

/// The server's arguments (without the program): synch mode, coach_w_referee (trainer allowed,
/// referee kept), no halves or time over, the ports, logs, fullstate and the noise settings.
std::vector<std::string> serverArguments(const ServerSettings& s);

/// The first executable `name` in the ':'-separated `path_list`; `name` with a '/' is taken as
/// is (if executable). nullopt if none.
std::optional<std::string> findExecutable(std::string_view name, std::string_view path_list);

/// `templ` with every "{port}" and "{team}" replaced.
std::string fillPlaceholders(std::string_view templ, int port, std::string_view team);

}  // namespace rc2d::rig
