// SPDX-License-Identifier: MIT
// The I/O half of the benchmark: processes, the trainer socket, timing. The decisions (what to
// send in a think, when a trial ends, the statistics) are the pure parts in trial.h and
// bench_summary.h.
#include "rig/bench_session.h"

#include <signal.h>
#include <stdlib.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <thread>

#include <fmt/format.h>

#include "rig/process_group.h"
#include "rig/result_json.h"
#include "rig/server_config.h"
#include "rig/trainer_link.h"
#include "sim/params/formulas.h"

namespace rc2d::rig {

namespace {

namespace fs = std::filesystem;
namespace tc = net::trainer;
using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

milliseconds ms(double seconds) { return milliseconds(static_cast<long long>(seconds * 1000.0)); }

/// Thrown inside the session for a stop signal; turns into exit 128+signal.
struct Interrupted {
    int signal = SIGINT;
};
/// Thrown inside the session for a fatal problem with a message for the user.
struct SessionError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// The last `max_lines` lines of a file, for error messages about a child's output.
std::string tail(const fs::path& p, int max_lines = 8) {
    std::ifstream in(p);
    std::vector<std::string> lines;
    std::string l;
    while (std::getline(in, l)) {
        lines.push_back(l);
        if (static_cast<int>(lines.size()) > max_lines) lines.erase(lines.begin());
    }
    std::string out;
    for (const auto& x : lines) out += "\n    | " + x;
    return out;
}

class Session {
public:
    Session(const BenchOptions& o, const std::vector<BenchSituation>& sits, BenchSinks& sinks)
        : o_(o), sits_(sits), sinks_(sinks), log_(*sinks.log) {}

    BenchOutcome run();

private:
    void setUpWorkdir();
    void startServer();
    void startPlayers();
    void releaseFirst();
    void waitForPlayer();
    void setUpType();
    void runTrials();
    void cleanUp();

    /// Waits for the next (think); throws on timeout, signal or a dead server.
    void step(const char* waiting_for);
    void done() { link_->send(tc::Done{}); }
    /// Answers thinks until `until` holds (returns true, think unanswered) or `timeout`.
    bool pumpUntil(const std::function<bool()>& until, milliseconds timeout, const char* what);
    /// Answers every think for `duration`.
    void pumpFor(milliseconds duration);
    int teamCount() const;
    Observation observe() const;
    TrialConfig trialConfig(const BenchSituation& s);
    void applyType(int type);
    nlohmann::ordered_json summaryJson(const std::string& error, bool interrupted) const;

    const BenchOptions& o_;
    const std::vector<BenchSituation>& sits_;
    BenchSinks& sinks_;
    spdlog::logger& log_;

    fs::path work_;
    bool own_work_ = false;
    std::optional<ProcessGroup> server_;
    std::vector<ProcessGroup> players_;
    std::vector<fs::path> player_logs_;
    std::unique_ptr<TrainerLink> link_;
    std::ofstream protocol_log_;
    std::optional<std::size_t> watched_player_;  // also checked by the health check

    int current_type_ = 0;
    double kickable_area_ = 1.085;
    double player_decay_ = 0.4;
    LaunchModel launch_;
    std::vector<TrialResult> results_;
};

void Session::setUpWorkdir() {
    if (!o_.workdir.empty()) {
        work_ = o_.workdir;
        fs::create_directories(work_);
    } else {
        std::string templ = (fs::temp_directory_path() / "rc2d_server_bench_XXXXXX").string();
        if (!::mkdtemp(templ.data())) throw SessionError("cannot create a temporary directory");
        work_ = templ;
        own_work_ = true;
    }
    fs::create_directories(work_ / "home");
    if (!o_.server_logs.empty()) fs::create_directories(o_.server_logs);
}

void Session::startServer() {
    ServerSettings ss;
    ss.port = o_.port;
    ss.fullstate = o_.fullstate;
    ss.noisy = o_.noisy;
    ss.log_dir = o_.server_logs.empty() ? std::string() : fs::absolute(o_.server_logs).string();
    ss.extra = o_.server_args;
    SpawnSpec spec;
    spec.argv.push_back(o_.server_program);
    for (auto& a : serverArguments(ss)) spec.argv.push_back(std::move(a));
    spec.cwd = work_.string();
    // The server writes ~/.rcssserver/*.conf: a private HOME keeps the user's untouched.
    spec.env.emplace_back("HOME", (work_ / "home").string());
    spec.output_path = (work_ / "server.log").string();
    std::string line;
    for (const auto& a : spec.argv) line += fmt::format("{}{}", line.empty() ? "" : " ", a);
    server_ = ProcessGroup::spawn(spec);
    log_.info("server: pid {}: {}", server_->pid(), line);
}

int Session::teamCount() const {
    const auto* see = link_->see();
    if (!see) return 0;
    int n = 0;
    for (const auto& p : see->players) n += p.team == o_.team ? 1 : 0;
    return n;
}

void Session::step(const char* waiting_for) {
    switch (link_->waitThink(ms(o_.think_timeout_s))) {
        case WaitResult::Think: return;
        case WaitResult::Interrupted: throw Interrupted{link_->stopSignal()};
        case WaitResult::Aborted:
        case WaitResult::Error: throw SessionError(link_->abortReason());
        case WaitResult::Timeout: break;
    }
    throw SessionError(fmt::format(
        "no (think) from the server within {:.0f} s while {} (is the server in synch_mode, the "
        "trainer's eye on, and still running?)",
        o_.think_timeout_s, waiting_for));
}

bool Session::pumpUntil(const std::function<bool()>& until, milliseconds timeout,
                        const char* what) {
    const auto deadline = Clock::now() + timeout;
    for (;;) {
        step(what);
        if (until()) return true;
        done();
        if (Clock::now() >= deadline) return false;
    }
}

void Session::pumpFor(milliseconds duration) {
    const auto deadline = Clock::now() + duration;
    for (;;) {
        step("warming up");
        done();
        if (Clock::now() >= deadline) return;
    }
}

void Session::startPlayers() {
    for (std::size_t i = 0; i < o_.player_cmds.size(); ++i) {
        const std::string cmd = fillPlaceholders(o_.player_cmds[i], o_.port, o_.team);
        const int before = teamCount();
        SpawnSpec spec;
        spec.argv = {"/bin/sh", "-c", cmd};
        player_logs_.push_back(work_ / fmt::format("player{}.log", i));
        spec.output_path = player_logs_.back().string();
        players_.push_back(ProcessGroup::spawn(spec));
        log_.info("player {}: pid {}: {}", i, players_.back().pid(), cmd);
        watched_player_ = i;
        const bool ok = pumpUntil([&] { return teamCount() > before; },
                                  ms(o_.player_connect_timeout_s), "waiting for a player");
        watched_player_.reset();
        if (!ok)
            throw SessionError(fmt::format(
                "player {} did not appear on the field as team {} within {:.0f} s (output in {}){}",
                i, o_.team, o_.player_connect_timeout_s, player_logs_.back().string(),
                tail(player_logs_.back())));
        std::string unums;
        for (const auto& p : link_->see()->players)
            if (p.team == o_.team) unums += fmt::format("{}{}", unums.empty() ? "" : " ", p.unum);
        log_.info("player {} connected; {} on the field: {}", i, o_.team, unums);
        done();
    }
}

void Session::releaseFirst() {
    const int n = std::min<int>(o_.release_first, static_cast<int>(players_.size()));
    if (n <= 0) return;
    const int keep = teamCount() - n;
    // SIGTERM: the client says (bye) and the server takes it off the field.
    for (int i = 0; i < n; ++i) players_[static_cast<std::size_t>(i)].signalGroup(SIGTERM);
    if (!pumpUntil([&] { return teamCount() <= keep; }, ms(30.0), "releasing players"))
        throw SessionError("the released player(s) did not leave the field within 30 s");
    done();
    log_.info("released the first {} player(s); {} left on the field", n, teamCount());
}

void Session::waitForPlayer() {
    const auto me = [&] { return link_->see() && link_->see()->find(o_.team, o_.unum); };
    if (!pumpUntil(me, ms(o_.player_connect_timeout_s), "waiting for the tested player"))
        throw SessionError(fmt::format("player {} {} is not on the field", o_.team, o_.unum));
    done();
    step("starting");
}

void Session::applyType(int type) {
    const params::ServerParams& sp = link_->serverParams();
    params::PlayerType pt = params::PlayerType::defaultType(sp);
    if (const auto* t = link_->playerType(type)) pt = *t;
    else if (type != 0) log_.warn("no (player_type (id {})) received; using type 0's values", type);
    current_type_ = type;
    player_decay_ = pt.player_decay;
    kickable_area_ = params::kickableArea(sp, pt);
}

void Session::setUpType() {
    const params::ServerParams& sp = link_->serverParams();
    if (!link_->haveServerParams()) log_.warn("no (server_param ...) received; using v19 defaults");
    int type = 0;
    if (o_.player_type) {
        link_->send(tc::ChangePlayerType{o_.team, o_.unum, *o_.player_type});
        type = *o_.player_type;
    } else {
        log_.warn("--player-type -1: the player's type is not known to the trainer; assuming 0");
    }
    done();
    step("changing the player type");
    applyType(type);
    launch_.ball_decay = sp.ball_decay;
    launch_.ball_rand = sp.ball_rand;
    launch_.player_rand = sp.player_rand;
    if (sp.team_actuator_noise) launch_.player_rand *= std::max(sp.prand_factor_l, sp.prand_factor_r);
    log_.info("server: synch_mode={} fullstate_l={} ball_rand={} player_rand={} kick_rand={} "
              "wind_rand={} ball_decay={}",
              sp.synch_mode, sp.fullstate_l, sp.ball_rand, sp.player_rand, sp.kick_rand,
              sp.wind_rand, sp.ball_decay);
    log_.info("player type {}: decay {} kickable area {:.4f}", type, player_decay_, kickable_area_);
    const bool wind = sp.wind_rand >= 1e-10 && !sp.wind_none;
    if (o_.noisy && wind) log_.warn("wind is on; the noisy start bound does not model wind");
    if (!o_.noisy && (sp.ball_rand > 0 || sp.player_rand > 0 || wind))
        log_.warn("the server has movement noise but the start check is exact: most set-ups "
                  "will fail (use --noisy)");
    if (link_->haveServerParams() && !sp.synch_mode)
        log_.warn("the server is not in synch_mode: the protocol's timing is not exact");
}

TrialConfig Session::trialConfig(const BenchSituation& bs) {
    const int want = bs.has_player_type ? bs.situation.player_type : o_.player_type.value_or(0);
    TrialConfig c;
    if (want != current_type_) {
        c.change_type = want;
        applyType(want);
    }
    c.team = o_.team;
    c.unum = o_.unum;
    c.player_type = current_type_;
    c.horizon = o_.horizon;
    c.park_cycles = o_.park_cycles;
    c.max_retries = o_.max_retries;
    c.noisy = o_.noisy;
    c.launch = launch_;
    c.launch.player_decay = player_decay_;
    c.kickable_area = kickable_area_;
    return c;
}

Observation Session::observe() const {
    Observation obs;
    if (const auto* see = link_->see()) {
        obs.time = see->time;
        obs.ball_x = see->ball_x;
        obs.ball_y = see->ball_y;
        obs.ball_vx = see->ball_vx;
        obs.ball_vy = see->ball_vy;
        if (const auto* p = see->find(o_.team, o_.unum))
            obs.me = PlayerView{p->x, p->y, p->vx, p->vy, p->body_deg, p->tackling, p->kicking,
                                p->fouled};
    }
    obs.referee = link_->referee();
    return obs;
}

void Session::runTrials() {
    const auto t0 = Clock::now();
    const auto delay = milliseconds(static_cast<long long>(o_.cmd_delay_ms));
    int lost_in_a_row = 0;
    for (std::size_t i = 0; i < sits_.size(); ++i) {
        Trial trial(sits_[i].situation, trialConfig(sits_[i]));
        for (;;) {
            TrialStep st = trial.onThink(observe());
            if (!st.commands.empty()) {
                // Let the player's commands for this cycle (decided on the old picture) reach
                // the server before the set-up: 0 retries in thousands of trials with 20 ms.
                if (delay.count() > 0) std::this_thread::sleep_for(delay);
                if (st.reset_referee) link_->resetReferee();
                for (const auto& c : st.commands) link_->send(c);
            }
            if (st.finished) break;  // the next trial starts in this same think
            done();
            step("running a trial");
        }
        results_.push_back(trial.result());
        if (sinks_.results) {
            *sinks_.results << trialToJsonLine(results_.back()) << '\n';
            sinks_.results->flush();
        }
        if (sinks_.progress) {
            const CycleSummary s = summarizeTrials(results_, o_.horizon);
            sinks_.progress({static_cast<int>(i + 1), static_cast<int>(sits_.size()),
                             std::chrono::duration<double>(Clock::now() - t0).count(), &s});
        }
        lost_in_a_row = results_.back().status == TrialStatus::PlayerLost ? lost_in_a_row + 1 : 0;
        if (lost_in_a_row >= 3)
            throw SessionError(fmt::format("player {} {} left the field (3 trials lost in a row)",
                                           o_.team, o_.unum));
    }
    // Leave the field quiet and answer the pending think.
    link_->send(tc::ChangeMode{"before_kick_off"});
    done();
}

void Session::cleanUp() {
    for (auto& p : players_) p.signalGroup(SIGTERM);
    // Keep the server cycling a moment so the players can say (bye) in synch mode; a stop
    // signal or a silent server ends this at once.
    if (link_ && !players_.empty()) {
        const auto deadline = Clock::now() + milliseconds(500);
        while (Clock::now() < deadline) {
            const auto left = std::chrono::duration_cast<milliseconds>(deadline - Clock::now());
            if (link_->waitThink(std::max(left, milliseconds(1))) != WaitResult::Think) break;
            done();
        }
    }
    for (auto& p : players_) p.stop(SIGTERM, milliseconds(5000));
    players_.clear();
    if (server_) {
        server_->stop(SIGINT, milliseconds(5000));  // rcssserver ends cleanly on SIGINT
        server_.reset();
    }
}

nlohmann::ordered_json Session::summaryJson(const std::string& error, bool interrupted) const {
    const CycleSummary s = summarizeTrials(results_, o_.horizon);
    nlohmann::ordered_json j;
    j["tool"] = "rc2d server-bench";
    const nlohmann::ordered_json figures = summaryToJson(s);
    for (const auto& [k, v] : figures.items()) j[k] = v;
    j["team"] = o_.team;
    j["unum"] = o_.unum;
    j["player_type"] = current_type_;
    j["kickable_area"] = kickable_area_;
    j["park_cycles"] = o_.park_cycles;
    j["cmd_delay_ms"] = o_.cmd_delay_ms;
    j["situations"] = o_.situations_name;
    j["n_situations"] = sits_.size();
    j["fullstate"] = o_.fullstate;
    j["noisy"] = o_.noisy;
    j["player_cmds"] = o_.player_cmds;
    j["release_first"] = o_.release_first;
    if (link_ && link_->haveServerParams()) {
        const auto& sp = link_->serverParams();
        nlohmann::ordered_json p;
        p["ball_rand"] = sp.ball_rand;
        p["player_rand"] = sp.player_rand;
        p["kick_rand"] = sp.kick_rand;
        p["wind_force"] = sp.wind_force;
        p["wind_rand"] = sp.wind_rand;
        p["wind_none"] = sp.wind_none;
        p["synch_mode"] = sp.synch_mode;
        p["fullstate_l"] = sp.fullstate_l;
        p["fullstate_r"] = sp.fullstate_r;
        p["ball_decay"] = sp.ball_decay;
        j["server_param"] = p;
    }
    j["server_errors"] = link_ ? link_->serverErrors() : std::vector<std::string>{};
    if (o_.noisy) {
        j["start_check"] = "noisy";
        j["start_bound"] =
            "|ball pos dev| <= ball_rand*|v_ball|/ball_decay + 0.002, |ball vel dev| <= "
            "ball_rand*|v_ball| + 0.002, the same for the player with player_rand and "
            "player_decay; |vel dev - decay*pos dev| <= 0.002; body <= 1.01 deg";
        j["start_rand"] = {{"ball_rand", launch_.ball_rand}, {"player_rand", launch_.player_rand}};
        j["start_stats"] = startStatsToJson(startStats(results_));
    } else {
        j["start_check"] = "exact";
    }
    if (interrupted) j["interrupted"] = true;
    if (!error.empty()) j["error"] = error;
    return j;
}

BenchOutcome Session::run() {
    BenchOutcome out;
    std::string error;
    int signal_no = 0;
    try {
        setUpWorkdir();
        const int tport = o_.trainer_port.value_or(o_.port + 1);
        link_ = std::make_unique<TrainerLink>(o_.host, static_cast<std::uint16_t>(tport));
        // Before any child exists: from here on Ctrl-C ends waits instead of the process.
        link_->enableSignalStop();
        if (!o_.protocol_log.empty()) {
            protocol_log_.open(o_.protocol_log);
            link_->setProtocolLog([this](char dir, std::string_view text) {
                protocol_log_ << dir << ' ' << text << '\n';
            });
        }
        link_->setHealthCheck([this]() -> std::optional<std::string> {
            if (server_ && !server_->running())
                return fmt::format("rcssserver exited ({}); its output ({}):{}",
                                   server_->exitDescription().value_or("?"),
                                   (work_ / "server.log").string(), tail(work_ / "server.log"));
            if (watched_player_ && !players_[*watched_player_].running())
                return fmt::format("player command {} exited ({}) before it connected; its "
                                   "output ({}):{}",
                                   *watched_player_,
                                   players_[*watched_player_].exitDescription().value_or("?"),
                                   player_logs_[*watched_player_].string(),
                                   tail(player_logs_[*watched_player_]));
            return std::nullopt;
        });
        if (o_.start_server) startServer();
        if (!link_->connect(o_.start_server ? milliseconds(30000) : milliseconds(10000))) {
            if (link_->stopSignal()) throw Interrupted{link_->stopSignal()};
            throw SessionError(link_->abortReason());
        }
        log_.info("trainer connected to {}:{}", o_.host, tport);
        link_->send(tc::Eye{true});
        link_->send(tc::Ear{true});
        startPlayers();
        releaseFirst();
        pumpFor(ms(o_.warmup_s));
        waitForPlayer();
        setUpType();
        runTrials();
    } catch (const Interrupted& i) {
        signal_no = i.signal;
    } catch (const std::exception& e) {
        error = e.what();
    }
    cleanUp();
    out.results = results_;
    out.summary = summaryJson(error, signal_no != 0);
    out.error = error;
    int measured = 0;
    for (const auto& r : results_) measured += r.measured() ? 1 : 0;
    if (signal_no != 0) {
        out.exit_code = 128 + signal_no;
    } else if (!error.empty()) {
        out.exit_code = 1;
    } else if (measured == 0) {
        out.exit_code = 3;
        out.error = "no trial could be measured (every start failed or the player was lost)";
    } else {
        out.exit_code = 0;
    }
    if (own_work_ && out.exit_code == 0) {
        std::error_code ec;
        fs::remove_all(work_, ec);
    } else if (!work_.empty()) {
        log_.info("server and player output kept in {}", work_.string());
    }
    return out;
}

}  // namespace

BenchOutcome runServerBench(const BenchOptions& options,
                            const std::vector<BenchSituation>& situations, BenchSinks& sinks) {
    Session s(options, situations, sinks);
    return s.run();
}

}  // namespace rc2d::rig
