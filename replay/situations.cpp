// SPDX-License-Identifier: MIT
#include "replay/situations.h"

#include <algorithm>

namespace rc2d::replay {

double kickableArea(const GameLog& log, int type) {
    const auto& sp = log.server;
    if (type >= 0 && static_cast<std::size_t>(type) < log.types.size()) {
        const auto& t = log.types[static_cast<std::size_t>(type)];
        return t.player_size + t.kickable_margin + sp.ball_size;
    }
    return sp.player_size + sp.kickable_margin + sp.ball_size;
}

physics::Model modelFromLog(const GameLog& log) {
    if (log.types.empty()) return physics::Model::withDefaultType(log.server);
    return physics::Model::withTypes(log.server, log.types);
}

physics::PlayerState toPlayerState(const PlayerFrame& p) {
    physics::PlayerState s;
    s.pos = p.pos;
    s.vel = p.vel;
    s.body_rad = geom::degToRad(p.body_deg);
    s.neck_rad = geom::degToRad(p.neck_deg);
    s.pending_body_rad = s.body_rad;
    s.pending_neck_rad = s.neck_rad;
    s.stamina = p.stamina;
    s.effort = p.effort;
    s.recovery = p.recovery;
    if (p.capacity) s.capacity = *p.capacity;
    s.type_index = p.type;
    s.side = p.side;
    s.goalie = p.goalie();
    return s;
}

physics::BallState toBallState(const BallFrame& b) {
    physics::BallState s;
    s.pos = b.pos;
    s.vel = b.vel;
    return s;
}

namespace {

// The kickable players of a frame, closest first, and the closest one.
std::vector<PlayerId> kickablePlayers(const GameLog& log, const Frame& f) {
    std::vector<std::pair<double, PlayerId>> found;
    for (const auto& p : f.players) {
        if (!p.enabled()) continue;
        const double d = (p.pos - f.ball.pos).norm();
        // The edge counts (Player::isKickable uses <=).
        if (d <= kickableArea(log, p.type)) found.push_back({d, {p.side, p.unum}});
    }
    std::sort(found.begin(), found.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<PlayerId> ids;
    for (const auto& [d, id] : found) ids.push_back(id);
    return ids;
}

}  // namespace

std::vector<LooseBallSituation> extractSituations(const GameLog& log,
                                                  const ExtractionOptions& opts) {
    std::vector<LooseBallSituation> out;
    const auto& frames = log.frames;
    std::optional<PlayerId> last_kicker;
    bool prev_loose = false;  // was the previous frame inside a loose phase (or a discarded one)
    std::optional<LooseBallSituation> open;
    for (std::size_t i = 0; i < frames.size(); ++i) {
        const Frame& f = frames[i];
        const auto kickers = kickablePlayers(log, f);
        const bool play_on = f.mode == PlayMode::PlayOn;
        // A phase must also be contiguous in time: a gap (missing frames) closes it.
        const bool contiguous = i > 0 && f.time == frames[i - 1].time + 1;
        if (open && (!kickers.empty() || !play_on || !contiguous)) {
            open->end_frame = i;
            open->end_time = f.time;
            open->end_mode = f.mode;
            if (!kickers.empty() && contiguous) {
                open->end = PhaseEnd::Reached;
                open->reachers = kickers;
                open->first = kickers.front();
                open->cycles = f.time - open->start_time;
            } else {
                open->end = PhaseEnd::ModeChange;
                open->cycles = f.time - open->start_time;
            }
            out.push_back(std::move(*open));
            open.reset();
        }
        const bool loose = play_on && kickers.empty();
        if (loose && !prev_loose && !open && f.ball.vel.norm() >= opts.min_ball_speed) {
            LooseBallSituation s;
            s.id = static_cast<int>(out.size());
            s.start_frame = i;
            s.start_time = f.time;
            s.start = f;
            s.last_kicker = last_kicker;
            open = std::move(s);
        }
        prev_loose = loose;
        if (!kickers.empty()) last_kicker = kickers.front();
        if (!play_on && kickers.empty()) last_kicker.reset();
    }
    if (open) {
        open->end = PhaseEnd::LogEnd;
        open->end_frame = frames.size() - 1;
        open->end_time = frames.back().time;
        open->end_mode = frames.back().mode;
        open->cycles = open->end_time - open->start_time;
        out.push_back(std::move(*open));
    }
    return out;
}

}  // namespace rc2d::replay
