// SPDX-License-Identifier: MIT
#pragma once

// A child process in its own process group (POSIX), so that it and everything it starts can
// be stopped together, and a terminal Ctrl-C reaches only the benchmark (which then stops it).

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace rc2d::rig {

struct SpawnSpec {
    std::vector<std::string> argv;  ///< argv[0] is the program (a path; no PATH search)
    std::string cwd;                ///< empty: inherit
    std::vector<std::pair<std::string, std::string>> env;  ///< set/override in the child
    std::string output_path;        ///< stdout+stderr go here (appended); empty: /dev/null
};

class ProcessGroup {
public:
    /// Starts the process as the leader of a new process group; it gets SIGTERM if this
    /// process dies first. Throws std::runtime_error if fork/exec setup fails (start-up only).
    static ProcessGroup spawn(const SpawnSpec& spec);

    ProcessGroup() = default;
    ProcessGroup(ProcessGroup&& other) noexcept;
    ProcessGroup& operator=(ProcessGroup&& other) noexcept;
    ProcessGroup(const ProcessGroup&) = delete;
    ProcessGroup& operator=(const ProcessGroup&) = delete;
    /// Stops the group (SIGTERM, then SIGKILL) if it is still owned.
    ~ProcessGroup();

    pid_t pid() const { return pid_; }
    /// true while the leader has not exited (reaps it when it has).
    bool running();
    /// The leader's wait status text once it exited ("exit status 1", "killed by signal 9").
    std::optional<std::string> exitDescription() const;
    /// Sends `sig` to the whole group.
    void signalGroup(int sig) const;
    /// Sends `first_signal` to the group, waits up to `grace` for the leader and every other
    /// member to end, then SIGKILLs whatever is left and reaps the leader.
    void stop(int first_signal, std::chrono::milliseconds grace);
    /// Waits up to `timeout` for the leader to exit by itself.
    bool waitExit(std::chrono::milliseconds timeout);

private:
    explicit ProcessGroup(pid_t pid) : pid_(pid) {}
    bool groupAlive() const;

    pid_t pid_ = -1;
    bool reaped_ = false;
    int wait_status_ = 0;
};

}  // namespace rc2d::rig
