// SPDX-License-Identifier: MIT
#include "rig/trial.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace rc2d::rig {

namespace tc = net::trainer;

std::string_view statusName(TrialStatus status) {
    switch (status) {
        case TrialStatus::Ok: return "ok";
        case TrialStatus::Timeout: return "timeout";
        case TrialStatus::Playmode: return "playmode";
        case TrialStatus::SetupFailed: return "setup_failed";
        case TrialStatus::PlayerLost: return "player_lost";
    }
    return "unknown";
}

bool TrialResult::measured() const {
    return status == TrialStatus::Ok || status == TrialStatus::Timeout ||
           status == TrialStatus::Playmode;
}

namespace {

StartState observedStart(const Observation& o) {
    StartState s;
    s.ball_x = o.ball_x;
    s.ball_y = o.ball_y;
    s.ball_vx = o.ball_vx;
    s.ball_vy = o.ball_vy;
    s.player_x = o.me->x;
    s.player_y = o.me->y;
    s.player_vx = o.me->vx;
    s.player_vy = o.me->vy;
    s.player_body_dir = o.me->body_deg;
    return s;
}

double ballDistance(const Observation& o) {
    return std::hypot(o.ball_x - o.me->x, o.ball_y - o.me->y);
}

}  // namespace

Trial::Trial(const learn::Situation& situation, TrialConfig config)
    : s_(situation), cfg_(std::move(config)) {
    cfg_.park_cycles = std::max(1, cfg_.park_cycles);
    result_.id = s_.id;
    result_.kickable_area = cfg_.kickable_area;
    result_.player_type = cfg_.player_type;
}

TrialStep Trial::onThink(const Observation& obs) {
    switch (phase_) {
        case Phase::Start: return park();
        case Phase::Parked: {
            if (++parked_thinks_ < cfg_.park_cycles) return {};
            if (!obs.me) return finish(TrialStatus::PlayerLost);
            // A tackling or foul-charged player cannot be moved reliably: park again and wait.
            if ((obs.me->tackling || obs.me->fouled) && frozen_waits_ < cfg_.max_frozen_waits) {
                ++frozen_waits_;
                TrialStep step = park();
                parked_thinks_ = cfg_.park_cycles - 1;
                return step;
            }
            return launch(obs);
        }
        case Phase::Launched: return check(obs);
        case Phase::Running:
            if (!obs.me) return finish(TrialStatus::PlayerLost);
            return run(obs);
        case Phase::Finished: break;
    }
    return {{}, false, true};
}

TrialStep Trial::park() {
    // before_kick_off: the next step moves nothing, zeroes velocities and keeps the clock, so
    // whatever the player decided for this cycle is undone.
    TrialStep step;
    if (cfg_.change_type && !type_sent_) {
        step.commands.emplace_back(tc::ChangePlayerType{cfg_.team, cfg_.unum, *cfg_.change_type});
        type_sent_ = true;
    }
    step.commands.emplace_back(tc::ChangeMode{"before_kick_off"});
    step.commands.emplace_back(tc::MoveBall{s_.ball_x, s_.ball_y, std::nullopt, std::nullopt});
    step.commands.emplace_back(tc::MovePlayer{cfg_.team, cfg_.unum, s_.player_x, s_.player_y,
                                              normalizeDeg180(s_.player_body_dir), 0.0, 0.0});
    phase_ = Phase::Parked;
    parked_thinks_ = 0;
    return step;
}

TrialStep Trial::launch(const Observation& obs) {
    // play_on first: a (move) the player still sends for before_kick_off is then either run
    // before the trainer's move (and overwritten) or rejected.
    const StartState pre = preStepState(s_, cfg_.launch);
    TrialStep step;
    step.commands.emplace_back(tc::ChangeMode{"play_on"});
    step.commands.emplace_back(tc::MoveBall{pre.ball_x, pre.ball_y, pre.ball_vx, pre.ball_vy});
    step.commands.emplace_back(tc::MovePlayer{cfg_.team, cfg_.unum, pre.player_x, pre.player_y,
                                              pre.player_body_dir, pre.player_vx, pre.player_vy});
    step.commands.emplace_back(tc::Recover{});
    step.reset_referee = true;
    t_launch_ = obs.time;
    phase_ = Phase::Launched;
    return step;
}

TrialStep Trial::check(const Observation& obs) {
    if (!obs.me) return finish(TrialStatus::PlayerLost);
    const StartState seen = observedStart(obs);
    const StartDeviation err = startError(s_, seen);
    bool ok = obs.time == t_launch_ + 1;
    StartConsistency cons;
    StartDeviation bound;
    if (cfg_.noisy) {
        bound = noisyStartBound(s_, cfg_.launch, cfg_.tolerance);
        cons = startConsistency(s_, seen, cfg_.launch);
        ok = ok && noisyStartOk(err, bound, cons, cfg_.tolerance);
    } else {
        ok = ok && exactStartOk(err, cfg_.tolerance);
    }
    if (ok) {
        phase_ = Phase::Running;
        result_.t_start = obs.time;
        result_.start_error = err;
        if (cfg_.noisy) {
            result_.start_bound = bound;
            result_.start_consistency = cons;
            result_.start_state = seen;
        }
        result_.min_dist = ballDistance(obs);
        return run(obs);
    }
    RetryRecord r{obs.time, t_launch_, err, std::nullopt};
    if (cfg_.noisy) r.consistency = cons;
    result_.retry_errors.push_back(r);
    ++result_.setup_retries;
    if (result_.setup_retries > cfg_.max_retries) {
        result_.t_start = obs.time;
        return finish(TrialStatus::SetupFailed);
    }
    return park();
}

TrialStep Trial::run(const Observation& obs) {
    const int n = obs.time - *result_.t_start;
    const double d = ballDistance(obs);
    result_.min_dist = std::min(result_.min_dist, d);
    if (obs.me->kicking && !result_.kicked_at) result_.kicked_at = n;
    // The intercept environment's episode rule (kickable first, also at the limit; then the
    // limit), with the referee's end of play_on in between.
    const skills::EpisodeEnd rule = skills::episodeEnd(n, d <= cfg_.kickable_area, cfg_.horizon);
    std::optional<TrialStatus> end;
    if (rule == skills::EpisodeEnd::Kickable) {
        end = TrialStatus::Ok;
        result_.cycles = n;
    } else if (obs.referee && *obs.referee != "play_on") {
        end = TrialStatus::Playmode;
        result_.playmode = *obs.referee;
    } else if (rule == skills::EpisodeEnd::Limit) {
        end = TrialStatus::Timeout;
    }
    if (!end) return {};
    result_.t_end = obs.time;
    result_.final_dist = d;
    return finish(*end);
}

TrialStep Trial::finish(TrialStatus status) {
    result_.status = status;
    if (status == TrialStatus::PlayerLost) {
        // Nothing about the start is known for a lost player; keep only id/type fields.
        result_.t_start.reset();
        result_.t_end.reset();
        result_.start_error.reset();
        result_.start_bound.reset();
        result_.start_consistency.reset();
        result_.start_state.reset();
        result_.retry_errors.clear();
        result_.setup_retries = 0;
        result_.cycles.reset();
        result_.kicked_at.reset();
    }
    phase_ = Phase::Finished;
    TrialStep step;
    step.finished = true;
    return step;
}

}  // namespace rc2d::rig
