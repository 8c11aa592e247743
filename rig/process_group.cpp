// SPDX-License-Identifier: MIT
#include "rig/process_group.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace rc2d::rig {

namespace {

std::string describeStatus(int st) {
    if (WIFEXITED(st)) return "exit status " + std::to_string(WEXITSTATUS(st));
    if (WIFSIGNALED(st)) return "killed by signal " + std::to_string(WTERMSIG(st));
    return "wait status " + std::to_string(st);
}

}  // namespace

ProcessGroup ProcessGroup::spawn(const SpawnSpec& spec) {
    if (spec.argv.empty()) throw std::runtime_error("spawn: empty command");
    // Everything the child needs is built before fork: after fork only async-signal-safe calls.
    std::vector<std::string> env_strings;
    for (char** e = environ; e && *e; ++e) {
        std::string kv(*e);
        const std::string key = kv.substr(0, kv.find('='));
        bool overridden = false;
        for (const auto& [k, v] : spec.env) overridden = overridden || k == key;
        if (!overridden) env_strings.push_back(std::move(kv));
    }
    for (const auto& [k, v] : spec.env) env_strings.push_back(k + "=" + v);
    std::vector<char*> envp;
    for (auto& s : env_strings) envp.push_back(s.data());
    envp.push_back(nullptr);
    std::vector<std::string> args = spec.argv;
    std::vector<char*> argv;
    for (auto& s : args) argv.push_back(s.data());
    argv.push_back(nullptr);

    const int out_fd = spec.output_path.empty()
                           ? ::open("/dev/null", O_WRONLY | O_CLOEXEC)
                           : ::open(spec.output_path.c_str(),
                                    O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (out_fd < 0)
        throw std::runtime_error("cannot open " + spec.output_path + ": " + std::strerror(errno));
    const int in_fd = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
    const pid_t parent = ::getpid();

    const pid_t pid = ::fork();
    if (pid < 0) {
        ::close(out_fd);
        if (in_fd >= 0) ::close(in_fd);
        throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
    }
    if (pid == 0) {
        ::setpgid(0, 0);
        // Ending with the benchmark even if it is killed without a chance to clean up.
        ::prctl(PR_SET_PDEATHSIG, SIGTERM);
        if (::getppid() != parent) ::_exit(127);
        // Signals the parent blocked or ignored (e.g. through a signal_set) must not carry over.
        sigset_t none;
        sigemptyset(&none);
        ::sigprocmask(SIG_SETMASK, &none, nullptr);
        ::signal(SIGINT, SIG_DFL);
        ::signal(SIGTERM, SIG_DFL);
        ::signal(SIGPIPE, SIG_DFL);
        if (in_fd >= 0) ::dup2(in_fd, 0);
        ::dup2(out_fd, 1);
        ::dup2(out_fd, 2);
        if (!spec.cwd.empty() && ::chdir(spec.cwd.c_str()) != 0) ::_exit(127);
        ::execve(argv[0], argv.data(), envp.data());
        ::_exit(127);
    }
    ::setpgid(pid, pid);  // also in the parent: no race with an early signalGroup()
    ::close(out_fd);
    if (in_fd >= 0) ::close(in_fd);
    return ProcessGroup(pid);
}

ProcessGroup::ProcessGroup(ProcessGroup&& o) noexcept
    : pid_(std::exchange(o.pid_, -1)), reaped_(o.reaped_), wait_status_(o.wait_status_) {}

ProcessGroup& ProcessGroup::operator=(ProcessGroup&& o) noexcept {
    if (this != &o) {
        if (pid_ > 0) stop(SIGTERM, std::chrono::milliseconds(2000));
        pid_ = std::exchange(o.pid_, -1);
        reaped_ = o.reaped_;
        wait_status_ = o.wait_status_;
    }
    return *this;
}

ProcessGroup::~ProcessGroup() {
    if (pid_ > 0) stop(SIGTERM, std::chrono::milliseconds(2000));
}

bool ProcessGroup::running() {
    if (pid_ <= 0 || reaped_) return false;
    int st = 0;
    const pid_t r = ::waitpid(pid_, &st, WNOHANG);
    if (r == pid_ || (r < 0 && errno == ECHILD)) {
        reaped_ = true;
        wait_status_ = r == pid_ ? st : 0;
        return false;
    }
    return true;
}

std::optional<std::string> ProcessGroup::exitDescription() const {
    if (!reaped_) return std::nullopt;
    return describeStatus(wait_status_);
}

void ProcessGroup::signalGroup(int sig) const {
    if (pid_ > 0) ::killpg(pid_, sig);
}

bool ProcessGroup::groupAlive() const {
    // A zombie leader still counts until reaped; running() reaps it.
    return pid_ > 0 && ::killpg(pid_, 0) == 0;
}

bool ProcessGroup::waitExit(std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (running()) {
        if (std::chrono::steady_clock::now() >= deadline) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return true;
}

void ProcessGroup::stop(int first_signal, std::chrono::milliseconds grace) {
    if (pid_ <= 0) return;
    signalGroup(first_signal);
    const auto deadline = std::chrono::steady_clock::now() + grace;
    for (;;) {
        running();  // reap the leader as soon as it ends
        if (!groupAlive()) break;
        if (std::chrono::steady_clock::now() >= deadline) {
            signalGroup(SIGKILL);
            if (!reaped_) {
                int st = 0;
                if (::waitpid(pid_, &st, 0) == pid_) wait_status_ = st;
                reaped_ = true;
            }
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    pid_ = -1;
}

}  // namespace rc2d::rig
