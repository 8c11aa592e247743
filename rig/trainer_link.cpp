// SPDX-License-Identifier: MIT
#include "rig/trainer_link.h"

#include <algorithm>
#include <type_traits>
#include <variant>

#include "net/protocol/trainer_parser.h"

namespace rc2d::rig {

namespace {
constexpr auto kPoll = std::chrono::milliseconds(200);
constexpr std::size_t kMaxErrors = 50;
}  // namespace

TrainerLink::TrainerLink(const std::string& host, std::uint16_t port) : udp_(host, port) {}

void TrainerLink::send(const net::trainer::Command& command) {
    std::string text = net::trainer::toString(command);
    if (log_) log_('S', text);
    text.push_back('\0');
    udp_.send(text);
}

const params::PlayerType* TrainerLink::playerType(int id) const {
    const auto it = types_.find(id);
    return it == types_.end() ? nullptr : &it->second;
}

void TrainerLink::noteError(std::string text) {
    if (errors_.size() < kMaxErrors) errors_.push_back(std::move(text));
}

bool TrainerLink::connect(std::chrono::milliseconds timeout) {
    using Clock = std::chrono::steady_clock;
    const auto deadline = Clock::now() + timeout;
    while (Clock::now() < deadline) {
        send(net::trainer::Init{19});
        // The server answers from a per-client port; UdpClient locks onto it.
        const auto until = std::min(deadline, Clock::now() + std::chrono::milliseconds(500));
        while (Clock::now() < until) {
            const auto left =
                std::chrono::duration_cast<std::chrono::milliseconds>(until - Clock::now());
            net::RecvResult r = udp_.receive(std::max(left, std::chrono::milliseconds(1)));
            if (r.status == net::RecvStatus::Interrupted) {
                abort_reason_ = "interrupted while connecting the trainer";
                return false;
            }
            if (r.status == net::RecvStatus::Error) {
                abort_reason_ = "trainer socket error: " + r.error;
                return false;
            }
            if (r.status != net::RecvStatus::Ok) break;
            const std::string_view text = net::datagramText(r.data);
            if (log_) log_('R', text);
            const auto msg = net::parseTrainerMessage(text);
            if (msg.ok() && std::holds_alternative<net::InitReply>(*msg) &&
                std::get<net::InitReply>(*msg).ok_form)
                return true;
            if (msg.ok() && std::holds_alternative<net::Error>(*msg)) {
                abort_reason_ = "the server refused the trainer: (error " +
                                std::get<net::Error>(*msg).what + ")";
                return false;
            }
            handle(text);
        }
        if (health_) {
            if (auto why = health_()) {
                abort_reason_ = *why;
                return false;
            }
        }
    }
    abort_reason_ = "no (init ok) from the coach port within " +
                    std::to_string(timeout.count() / 1000) +
                    " s (is a server running there, with coach_w_referee or coach on?)";
    return false;
}

WaitResult TrainerLink::waitThink(std::chrono::milliseconds timeout) {
    using Clock = std::chrono::steady_clock;
    const auto deadline = Clock::now() + timeout;
    for (;;) {
        const auto now = Clock::now();
        if (now >= deadline) return WaitResult::Timeout;
        // Due across calls: a server that cycles fast returns every wait well within kPoll.
        if (health_ && now >= next_health_) {
            next_health_ = now + kPoll;
            if (auto why = health_()) {
                abort_reason_ = *why;
                return WaitResult::Aborted;
            }
        }
        const auto slice = std::min(deadline, next_health_) - now;
        net::RecvResult r = udp_.receive(std::max(
            std::chrono::duration_cast<std::chrono::milliseconds>(slice), std::chrono::milliseconds(1)));
        switch (r.status) {
            case net::RecvStatus::Interrupted: return WaitResult::Interrupted;
            case net::RecvStatus::Error: abort_reason_ = r.error; return WaitResult::Error;
            case net::RecvStatus::Timeout: continue;
            case net::RecvStatus::Ok: break;
        }
        const std::string_view text = net::datagramText(r.data);
        if (text == "(think)") {
            ++thinks_;
            if (log_) log_('R', text);
            return WaitResult::Think;
        }
        handle(text);
    }
}

void TrainerLink::handle(std::string_view text) {
    if (text.rfind("(see_global ", 0) == 0) {
        // Hot path: one per cycle, parsed into the kept struct.
        if (const auto st = net::parseSeeGlobalInto(text, see_); !st) {
            has_see_ = false;
            noteError("unparsed see_global: " + st.error().describe());
        } else {
            has_see_ = true;
        }
        return;
    }
    if (log_) log_('R', text);
    auto msg = net::parseTrainerMessage(text);
    if (!msg.ok()) {
        noteError("unparsed: " + std::string(text.substr(0, 200)) + " (" + msg.error().describe() +
                  ")");
        return;
    }
    std::visit(
        [&](auto& m) {
            using T = std::decay_t<decltype(m)>;
            if constexpr (std::is_same_v<T, net::ServerParamMsg>) {
                server_ = m.params;
                have_server_ = true;
            } else if constexpr (std::is_same_v<T, net::PlayerTypeMsg>) {
                types_[m.type.id] = m.type;
            } else if constexpr (std::is_same_v<T, net::TrainerHear>) {
                if (m.referee) referee_ = m.message;
            } else if constexpr (std::is_same_v<T, net::Error>) {
                noteError("(error " + m.what + ")");
            } else if constexpr (std::is_same_v<T, net::Warning>) {
                noteError("(warning " + m.what + ")");
            } else if constexpr (std::is_same_v<T, net::SeeGlobal>) {
                see_ = std::move(m);
                has_see_ = true;
            }
        },
        *msg);
}

}  // namespace rc2d::rig
