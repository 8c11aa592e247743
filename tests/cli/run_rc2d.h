// SPDX-License-Identifier: MIT
#pragma once

// Runs the built rc2d binary (RC2D_EXE) as a child process and captures what a user would see.

#include <chrono>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace rc2d::cli_test {

/// What one run of rc2d left behind.
struct Outcome {
    bool exited = false;  ///< ended by exit() (false: killed by a signal, i.e. crashed or timed out)
    int status = -1;      ///< exit status when exited
    int signal = 0;       ///< the signal that ended it otherwise
    std::string out;      ///< stdout
    std::string err;      ///< stderr
    /// "exit 2, stderr: ..." for assertion messages.
    std::string describe() const;
};

/// How to start the child.
struct RunOptions {
    std::chrono::milliseconds timeout{60000};  ///< SIGKILL after this (then exited is false)
    bool ignore_sigint = false;  ///< start it with SIGINT ignored, as a shell starts a background job
    std::filesystem::path cwd{};  ///< working directory (default: the source tree)
    /// Started through this program and its arguments (say, mpirun -n 2), rc2d's path after
    /// them; empty: rc2d itself.
    std::vector<std::string> launcher{};
};

/// Runs rc2d with args and waits for it.
Outcome runRc2d(const std::vector<std::string>& args, const RunOptions& opt = {});

/// A running rc2d child whose stderr can be watched while it runs.
class Child {
public:
    Child(const std::vector<std::string>& args, const RunOptions& opt = {});
    ~Child();
    Child(const Child&) = delete;
    Child& operator=(const Child&) = delete;
    /// Waits until stderr contains `text` (true) or the child ended / the timeout passed.
    bool waitForStderr(const std::string& text, std::chrono::milliseconds timeout);
    /// Waits until pred() holds (polled), or the timeout passed.
    bool waitFor(const std::function<bool()>& pred, std::chrono::milliseconds timeout);
    /// Sends a signal to the child.
    void signal(int sig);
    /// Waits for the end (SIGKILL after the timeout) and returns the outcome.
    Outcome wait(std::chrono::milliseconds timeout);
    /// The stderr read so far.
    const std::string& stderrSoFar();

private:
    void pump(int timeout_ms);
    int pid_ = -1;
    int out_fd_ = -1, err_fd_ = -1;
    std::string out_, err_;
    bool done_ = false;
    int wait_status_ = 0;
};

/// True if text holds a byte a terminal would interpret (control characters other than
/// newline, or bytes >= 0x7f).
bool hasRawBytes(const std::string& text);

/// The repository root (for bundled data).
std::filesystem::path sourceDir();

}  // namespace rc2d::cli_test
