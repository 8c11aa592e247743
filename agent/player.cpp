// SPDX-License-Identifier: MIT
#include "agent/player.h"

#include <algorithm>
#include <variant>

#include "net/protocol/commands.h"
#include "net/protocol/parser.h"
#include "net/udp/udp_client.h"
#include "sim/result/overloaded.h"

namespace rc2d::agent {

namespace {

using Clock = std::chrono::steady_clock;


double msSince(Clock::time_point t) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

}  // namespace

Player::Player(PlayerOptions options, std::shared_ptr<spdlog::logger> log)
    : opt_(std::move(options)), log_(std::move(log)) {
    synch_active_ = opt_.synch;
    team_ = std::make_unique<TeamPlay>(opt_.brain);
    if (!opt_.record_path.empty()) {
        record_.open(opt_.record_path);
        if (!record_) throw std::runtime_error("cannot write " + opt_.record_path);
    }
}

Player::~Player() = default;

void Player::record(char dir, std::string_view text) {
    if (!record_.is_open()) return;
    record_ << dir << ' ';
    for (char ch : text) record_ << (ch == '\n' ? ' ' : ch);
    record_ << '\n';
}

void Player::send(const std::string& text) {
    record('S', text);
    std::string wire = text;
    wire.push_back('\0');  // the server warns about datagrams without the C string's NUL
    if (!udp_->send(wire)) log_->warn("send failed: {}", text);
}

int Player::run() {
    udp_ = std::make_unique<net::UdpClient>(opt_.host, opt_.port);
    udp_->enableSignalStop();
    send(net::toString(net::Init{opt_.team, 19, opt_.goalie}));
    log_->info("sent init to {}:{} as team {}{}", opt_.host, opt_.port, opt_.team,
               opt_.goalie ? " (goalie)" : "");
    auto last_msg = Clock::now();
    const auto timeout = std::chrono::duration<double>(opt_.timeout_s);
    for (;;) {
        auto wait = std::chrono::milliseconds(100);
        if (pending_ && !synch_active_) {
            const double left = opt_.see_wait_ms - msSince(cycle_start_);
            wait = std::chrono::milliseconds(static_cast<int>(std::max(0.0, left)) + 1);
        }
        const auto r = udp_->receive(wait);
        stats_.foreign_datagrams = udp_->droppedForeign();
        if (r.status == net::RecvStatus::Interrupted) {
            send(net::toString(net::Bye{}));
            logSummary(udp_->stopSignal() == 2 ? "stopped by SIGINT" : "stopped by signal");
            return static_cast<int>(PlayerExit::Ok);
        }
        if (r.status == net::RecvStatus::Error) {
            log_->error("socket error: {}", r.error);
            logSummary("socket error");
            return static_cast<int>(PlayerExit::SocketError);
        }
        if (r.status == net::RecvStatus::Ok) {
            last_msg = Clock::now();
            handle(r.data);
            if (init_refused_) {
                logSummary("init refused");
                return static_cast<int>(PlayerExit::InitRefused);
            }
        } else if (Clock::now() - last_msg > timeout) {
            log_->error("no message from the server at {}:{} for {:.1f} s; giving up",
                        opt_.host, udp_->peerPort(), opt_.timeout_s);
            logSummary("server silent");
            return static_cast<int>(PlayerExit::ServerSilent);
        }
        if (pending_ && !synch_active_ && msSince(cycle_start_) >= opt_.see_wait_ms) act();
        if (finished_) {
            send(net::toString(net::Bye{}));
            logSummary("time over");
            return static_cast<int>(PlayerExit::Ok);
        }
    }
}

void Player::checkCounters(const net::SenseBody& sb) {
    if (!last_sb_ || !acted_last_cycle_) return;
    const auto& p = *last_sb_;
    auto miss = [&](const char* what) {
        ++stats_.missed_commands;
        log_->warn("cycle {}: the {} sent last cycle is not in sense_body's counters", sb.time, what);
    };
    if (std::holds_alternative<physics::Dash>(sent_last_.body) && sb.dash_count == p.dash_count)
        miss("dash");
    if (std::holds_alternative<physics::Turn>(sent_last_.body) && sb.turn_count == p.turn_count)
        miss("turn");
    if (std::holds_alternative<physics::Move>(sent_last_.body) && sb.move_count == p.move_count)
        miss("move");
    if (sent_last_.turn_neck_deg && sb.turn_neck_count == p.turn_neck_count) miss("turn_neck");
    if (sent_view_ && sb.change_view_count == p.change_view_count) miss("change_view");
}

void Player::handle(std::string_view raw) {
    const std::string_view text = net::datagramText(raw);
    record('R', text);
    auto parsed = net::parseServerMessage(text);
    if (!parsed) {
        ++stats_.parse_failures;
        log_->warn("unparsable message ({}): {:.120}", parsed.error().describe(), text);
        return;
    }
    std::visit(
        Overloaded{
            [&](net::InitReply& m) {
                wm_.onInit(m, opt_.team, opt_.goalie);
                initialised_ = true;
                if (opt_.slot <= 0) opt_.slot = m.unum;
                log_->info("connected: side {} unum {} mode {} (server port {})",
                           m.side == net::Side::Right ? "r" : "l", m.unum, m.play_mode_name,
                           udp_->peerPort());
            },
            [&](net::ServerParamMsg& m) {
                wm_.onServerParam(m.params);
                if (m.params.synch_mode && !synch_active_) {
                    synch_active_ = true;
                    log_->info("the server runs in synch mode: acting on (think)");
                }
            },
            [&](net::PlayerParamMsg&) {},
            [&](net::PlayerTypeMsg& m) { wm_.onPlayerType(m.type); },
            [&](net::SenseBody& m) {
                if (pending_) ++stats_.skipped_cycles;
                checkCounters(m);
                wm_.onSenseBody(m);
                last_sb_ = m;
                acted_last_cycle_ = false;
                ++stats_.cycles;
                stats_.last_time = m.time;
                pending_ = true;
                cycle_start_ = Clock::now();
            },
            [&](net::See& m) {
                ++stats_.sees;
                wm_.onSee(m);
                // Synch see comes right after sense_body: act as soon as the picture is in.
                if (pending_ && !synch_active_ && m.time == wm_.time()) act();
            },
            [&](net::Fullstate& m) {
                if (!opt_.use_fullstate) return;
                wm_.onFullstate(m);
                // The server sends fullstate right after sense_body (Stadium::sendSenseBody),
                // before the see: with the truth in, there is nothing left to wait for.
                if (pending_ && !synch_active_ && wm_.fullstateThisCycle()) act();
            },
            [&](net::Hear& m) {
                wm_.onHear(m);
                if (m.referee) log_->debug("referee: {}", m.referee->text);
                if (wm_.playMode() == net::PlayMode::TimeOver) finished_ = true;
            },
            [&](net::Think&) {
                synch_active_ = true;
                if (pending_) act();
                send(net::toString(net::Done{}));
            },
            [&](net::Ok& m) { log_->debug("ok {} {}", m.what, m.args); },
            [&](net::Error& m) {
                ++stats_.server_errors;
                log_->warn("server error: (error {})", m.what);
                if (!initialised_) {
                    log_->error("the server refused the init: {}", m.what);
                    init_refused_ = true;
                }
            },
            [&](net::Warning& m) {
                ++stats_.server_warnings;
                log_->warn("server warning: (warning {})", m.what);
            },
            [&](net::ChangePlayerType& m) {
                const int before = wm_.self().type;
                wm_.onChangePlayerType(m);
                if (wm_.self().type != before)
                    log_->info("cycle {}: now player type {} (was {})", wm_.time(), wm_.self().type, before);
            },
            [&](net::Score&) {},
        },
        *parsed);
}

void Player::act() {
    pending_ = false;
    if (!initialised_) return;
    const Decision d = team_->decide(wm_, opt_.slot);
    std::string out = net::serializeCommands(d.commands);
    if (d.view) net::appendCommand(out, *d.view);
    if (!out.empty()) send(out);
    wm_.onCommandsSent(d.commands);
    sent_last_ = d.commands;
    sent_view_ = d.view.has_value();
    acted_last_cycle_ = true;
    ++stats_.decisions;
    const double ms = msSince(cycle_start_);
    if (!synch_active_ && ms > 80.0) {
        ++stats_.late_decisions;
        log_->warn("cycle {}: commands sent {:.0f} ms after sense_body", wm_.time(), ms);
    }
    log_->trace("cycle {} {}/{} pos ({:.2f},{:.2f}) body {:.0f} ball ({:.2f},{:.2f}) seen {} ago: {}",
                wm_.time(), d.intent, d.look, wm_.self().pos.x, wm_.self().pos.y,
                geom::radToDeg(wm_.self().body_rad), wm_.ball().pos.x, wm_.ball().pos.y,
                wm_.ball().cycles_since_seen, out);
}

void Player::logSummary(const char* why) const {
    log_->info(
        "summary ({}): last_time {} cycles {} sees {} decisions {} server_errors {} "
        "server_warnings {} parse_failures {} missed_commands {} late_decisions {} "
        "skipped_cycles {} foreign_datagrams {} player_type {}",
        why, stats_.last_time, stats_.cycles, stats_.sees, stats_.decisions, stats_.server_errors,
        stats_.server_warnings, stats_.parse_failures, stats_.missed_commands,
        stats_.late_decisions, stats_.skipped_cycles, stats_.foreign_datagrams, wm_.self().type);
}

}  // namespace rc2d::agent
