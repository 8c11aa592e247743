// SPDX-License-Identifier: MIT
#include "run_rc2d.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <thread>

namespace rc2d::cli_test {

std::filesystem::path sourceDir() { return RC2D_SOURCE_DIR; }

std::string Outcome::describe() const {
    std::string s = exited ? "exit " + std::to_string(status) : "killed by signal " + std::to_string(signal);
    return s + "\n--- stderr:\n" + err + "\n--- stdout:\n" + out.substr(0, 2000);
}

bool hasRawBytes(const std::string& text) {
    for (const char ch : text) {
        const auto c = static_cast<unsigned char>(ch);
        if ((c < 0x20 && c != '\n') || c >= 0x7f) return true;
    }
    return false;
}

Child::Child(const std::vector<std::string>& args, const RunOptions& opt) {
    int out[2], err[2];
    if (pipe(out) != 0 || pipe(err) != 0) throw std::runtime_error("pipe failed");
    std::vector<std::string> argv_s = opt.launcher;
    argv_s.push_back(RC2D_EXE);
    argv_s.insert(argv_s.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : argv_s) argv.push_back(a.data());
    argv.push_back(nullptr);
    const std::string cwd = opt.cwd.empty() ? sourceDir().string() : opt.cwd.string();
    pid_ = fork();
    if (pid_ < 0) throw std::runtime_error("fork failed");
    if (pid_ == 0) {
        // The child: only async-signal-safe calls until exec.
        dup2(out[1], 1);
        dup2(err[1], 2);
        close(out[0]);
        close(err[0]);
        close(out[1]);
        close(err[1]);
        const int devnull = open("/dev/null", O_RDONLY);
        if (devnull >= 0) dup2(devnull, 0);
        ::signal(SIGINT, opt.ignore_sigint ? SIG_IGN : SIG_DFL);
        if (chdir(cwd.c_str()) != 0) _exit(126);
        execvp(argv[0], argv.data());
        _exit(127);
    }
    close(out[1]);
    close(err[1]);
    out_fd_ = out[0];
    err_fd_ = err[0];
}

Child::~Child() {
    if (!done_ && pid_ > 0) {
        kill(pid_, SIGKILL);
        waitpid(pid_, nullptr, 0);
    }
    if (out_fd_ >= 0) close(out_fd_);
    if (err_fd_ >= 0) close(err_fd_);
}

void Child::pump(int timeout_ms) {
    pollfd fds[2] = {{out_fd_, POLLIN, 0}, {err_fd_, POLLIN, 0}};
    const int n = poll(fds, 2, timeout_ms);
    if (n <= 0) return;
    char buf[65536];
    for (int i = 0; i < 2; ++i) {
        if (fds[i].fd < 0 || (fds[i].revents & (POLLIN | POLLHUP | POLLERR)) == 0) continue;
        const ssize_t r = read(fds[i].fd, buf, sizeof buf);
        if (r > 0) {
            (i == 0 ? out_ : err_).append(buf, static_cast<std::size_t>(r));
        } else if (r == 0 || (r < 0 && errno != EINTR && errno != EAGAIN)) {
            close(fds[i].fd);
            (i == 0 ? out_fd_ : err_fd_) = -1;
        }
    }
}

bool Child::waitFor(const std::function<bool()>& pred, std::chrono::milliseconds timeout) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < end) {
        if (pred()) return true;
        if (out_fd_ < 0 && err_fd_ < 0) return pred();
        pump(20);
    }
    return pred();
}

bool Child::waitForStderr(const std::string& text, std::chrono::milliseconds timeout) {
    return waitFor([&] { return err_.find(text) != std::string::npos; }, timeout);
}

const std::string& Child::stderrSoFar() {
    pump(0);
    return err_;
}

void Child::signal(int sig) {
    if (!done_) kill(pid_, sig);
}

Outcome Child::wait(std::chrono::milliseconds timeout) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while ((out_fd_ >= 0 || err_fd_ >= 0) && std::chrono::steady_clock::now() < end) pump(50);
    Outcome o;
    if (!done_) {
        int st = 0;
        while (true) {
            const pid_t r = waitpid(pid_, &st, WNOHANG);
            if (r == pid_) break;
            if (std::chrono::steady_clock::now() >= end) {
                kill(pid_, SIGKILL);
                waitpid(pid_, &st, 0);
                break;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
        done_ = true;
        wait_status_ = st;
    }
    while (out_fd_ >= 0 || err_fd_ >= 0) pump(50);
    o.exited = WIFEXITED(wait_status_);
    o.status = o.exited ? WEXITSTATUS(wait_status_) : -1;
    o.signal = WIFSIGNALED(wait_status_) ? WTERMSIG(wait_status_) : 0;
    o.out = out_;
    o.err = err_;
    return o;
}

Outcome runRc2d(const std::vector<std::string>& args, const RunOptions& opt) {
    Child c(args, opt);
    return c.wait(opt.timeout);
}

}  // namespace rc2d::cli_test
