// SPDX-License-Identifier: MIT
#include "fake_coach_server.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace rc2d::rig::testing {

namespace {

int boundSocket(std::uint16_t& port) {
    const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = 0;
    if (fd < 0 || ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0)
        throw std::runtime_error("fake server: cannot bind");
    socklen_t len = sizeof a;
    ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
    port = ntohs(a.sin_port);
    return fd;
}

bool sameEndpoint(const sockaddr_in& a, const sockaddr_in& b) {
    return a.sin_addr.s_addr == b.sin_addr.s_addr && a.sin_port == b.sin_port;
}

std::vector<std::string> tokens(std::string s) {
    for (char& c : s)
        if (c == '(' || c == ')' || c == '\0') c = ' ';
    std::istringstream in(s);
    std::vector<std::string> out;
    for (std::string t; in >> t;) out.push_back(t);
    return out;
}

}  // namespace

struct FakeCoachServer::Impl {
    int coach_init = -1, coach_conn = -1, player = -1;
    sockaddr_in trainer{};
    bool have_trainer = false;
    bool eye = false;
    std::string mode = "before_kick_off";
    int time = 0;
    double bx = 0, by = 0, bvx = 0, bvy = 0;
    std::vector<FakeBody> bodies;
    std::vector<sockaddr_in> body_endpoints;  // for players that connected (empty entry: none)
    std::vector<std::string> hears;
    int launches = 0;
    bool hook_pending = false;

    void sendTo(int fd, const sockaddr_in& to, const std::string& s) const {
        std::string wire = s;
        wire.push_back('\0');
        ::sendto(fd, wire.data(), wire.size(), 0, reinterpret_cast<const sockaddr*>(&to), sizeof to);
    }
    void reply(const std::string& s) const { sendTo(coach_conn, trainer, s); }

    std::string seeGlobal() const {
        std::ostringstream o;  // default stream precision: 6 significant digits, as the server
        o << "(see_global " << time << " ((g r) 52.5 0) ((g l) -52.5 0) ((b) " << bx << ' ' << by
          << ' ' << bvx << ' ' << bvy << ')';
        for (const auto& p : bodies)
            o << " ((p \"" << p.team << "\" " << p.unum << ") " << p.x << ' ' << p.y << ' ' << p.vx
              << ' ' << p.vy << ' ' << static_cast<int>(std::lround(p.body)) << " 0)";
        o << ')';
        return o.str();
    }

    void step() {
        if (mode == "before_kick_off") {
            bvx = bvy = 0;
            for (auto& p : bodies) p.vx = p.vy = 0;
            return;
        }
        if (mode != "play_on") return;
        bx += bvx;
        by += bvy;
        bvx *= 0.94;
        bvy *= 0.94;
        for (auto& p : bodies) {
            p.x += p.vx;
            p.y += p.vy;
            p.vx *= 0.4;
            p.vy *= 0.4;
        }
        ++time;
        const char* out = std::fabs(by) > 34.0 ? "kick_in_l" : std::fabs(bx) > 52.5 ? "goal_kick_l" : nullptr;
        if (out) {
            mode = out;
            hears.push_back("(hear referee " + std::to_string(time) + " " + out + ")");
        }
    }
};

FakeCoachServer::FakeCoachServer(std::vector<FakeBody> initial) : impl_(new Impl) {
    std::uint16_t conn_port = 0;
    impl_->coach_init = boundSocket(coach_port_);
    impl_->coach_conn = boundSocket(conn_port);
    impl_->player = boundSocket(player_port_);
    impl_->bodies = std::move(initial);
    impl_->body_endpoints.resize(impl_->bodies.size());
    thread_ = std::thread([this] { run(); });
}

FakeCoachServer::~FakeCoachServer() {
    stop();
    ::close(impl_->coach_init);
    ::close(impl_->coach_conn);
    ::close(impl_->player);
    delete impl_;
}

void FakeCoachServer::stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
}

std::vector<std::string> FakeCoachServer::received() const {
    std::lock_guard<std::mutex> lock(mu_);
    return received_;
}

void FakeCoachServer::run() {
    Impl& m = *impl_;
    char buf[65536];
    // Returns true on a (done) from the trainer.
    auto handleTrainer = [&](const std::string& text) -> bool {
        {
            std::lock_guard<std::mutex> lock(mu_);
            received_.push_back(text);
        }
        const auto t = tokens(text);
        if (t.empty()) return false;
        if (t[0] == "done") return true;
        if (t[0] == "eye" && t.size() == 2) {
            m.eye = t[1] == "on";
            m.reply("(ok eye " + t[1] + ")");
        } else if (t[0] == "ear" && t.size() == 2) {
            m.reply("(ok ear " + t[1] + ")");
        } else if (t[0] == "change_mode" && t.size() == 2) {
            m.mode = t[1];
            if (m.mode == "play_on") m.hook_pending = true;
            m.reply("(ok change_mode)");
            m.hears.push_back("(hear referee " + std::to_string(m.time) + " " + m.mode + ")");
        } else if (t[0] == "move" && t.size() >= 4 && t[1] == "ball") {
            m.bx = std::stod(t[2]);
            m.by = std::stod(t[3]);
            m.bvx = m.bvy = 0;
            if (t.size() == 7) {
                m.bvx = std::stod(t[5]);
                m.bvy = std::stod(t[6]);
            }
            if (m.hook_pending && hook_) hook_(m.launches, m.bx, m.by, m.bvx, m.bvy);
            if (m.hook_pending) ++m.launches;
            m.hook_pending = false;
            m.reply("(ok move)");
        } else if (t[0] == "move" && t.size() >= 6 && t[1] == "player") {
            bool found = false;
            for (auto& p : m.bodies) {
                if (p.team != t[2] || p.unum != std::stoi(t[3])) continue;
                found = true;
                p.x = std::stod(t[4]);
                p.y = std::stod(t[5]);
                if (t.size() > 6) p.body = std::stod(t[6]);
                p.vx = t.size() > 8 ? std::stod(t[7]) : 0.0;
                p.vy = t.size() > 8 ? std::stod(t[8]) : 0.0;
            }
            m.reply(found ? "(ok move)" : "(warning no_such_player)");
        } else if (t[0] == "recover") {
            m.reply("(ok recover)");
        } else if (t[0] == "change_player_type" && t.size() == 4) {
            m.reply("(ok change_player_type " + t[1] + " " + t[2] + " " + t[3] + ")");
        } else {
            m.reply("(error unknown_command)");
        }
        return false;
    };
    auto handlePlayer = [&](const std::string& text, const sockaddr_in& from) {
        if (text.rfind("(init ", 0) == 0) {
            const auto t = tokens(text);
            int unum = 1;
            for (const auto& p : m.bodies)
                if (p.team == t[1]) unum = std::max(unum, p.unum + 1);
            m.bodies.push_back({t[1], unum, -10.0, 3.0 * unum, 0.0, 0.0, 0.0});
            m.body_endpoints.push_back(from);
        } else if (text.rfind("(bye)", 0) == 0) {
            ++byes_;
            for (std::size_t i = 0; i < m.bodies.size(); ++i) {
                if (sameEndpoint(m.body_endpoints[i], from)) {
                    m.bodies.erase(m.bodies.begin() + static_cast<long>(i));
                    m.body_endpoints.erase(m.body_endpoints.begin() + static_cast<long>(i));
                    break;
                }
            }
        }
    };
    // Reads whatever arrives within `wait_ms`; returns true if the trainer sent (done).
    auto pump = [&](int wait_ms) -> bool {
        pollfd fds[3] = {{m.coach_init, POLLIN, 0}, {m.coach_conn, POLLIN, 0}, {m.player, POLLIN, 0}};
        if (::poll(fds, 3, wait_ms) <= 0) return false;
        bool done = false;
        for (int i = 0; i < 3; ++i) {
            if (!(fds[i].revents & POLLIN)) continue;
            sockaddr_in from{};
            socklen_t len = sizeof from;
            const auto n = ::recvfrom(fds[i].fd, buf, sizeof buf, 0,
                                      reinterpret_cast<sockaddr*>(&from), &len);
            if (n <= 0) continue;
            std::string text(buf, static_cast<std::size_t>(n));
            while (!text.empty() && text.back() == '\0') text.pop_back();
            if (i == 0 && text.rfind("(init", 0) == 0) {
                // The real server answers from a per-client port: so does the fake.
                m.trainer = from;
                m.have_trainer = true;
                for (const auto& l : [] {
                         std::vector<std::string> v;
                         std::ifstream in(RC2D_TEST_DATA_DIR "/handshake/trainer_v19.txt");
                         for (std::string s; std::getline(in, s);) v.push_back(s);
                         return v;
                     }())
                    m.reply(l);
            } else if (i == 1) {
                done = handleTrainer(text) || done;
            } else if (i == 2) {
                handlePlayer(text, from);
            }
        }
        return done;
    };
    while (!stop_ && !(m.have_trainer && m.eye)) pump(20);
    while (!stop_) {
        m.step();
        m.reply(m.seeGlobal());
        for (const auto& h : m.hears) m.reply(h);
        m.hears.clear();
        m.reply("(think)");
        ++cycles_;
        const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(3);
        bool done = false;
        while (!stop_ && !done && std::chrono::steady_clock::now() < give_up) done = pump(20);
        if (!done) break;  // the trainer has gone
    }
}

}  // namespace rc2d::rig::testing
