// SPDX-License-Identifier: MIT
#include "replay/skill_report.h"

#include <cmath>
#include <map>

#include <fmt/format.h>
#include <fmt/ostream.h>

namespace rc2d::replay {

namespace {

char sideChar(physics::Side s) { return s == physics::Side::Left ? 'l' : 'r'; }

std::string playerName(const PlayerId& id) {
    return fmt::format("{}{}", sideChar(id.side), id.unum);
}

struct Acc {
    std::vector<double> recorded, policy;
    int failures = 0;
    void add(int rec, const PlayerAttempt& a) {
        recorded.push_back(rec);
        policy.push_back(a.cycles);
        if (!a.success) ++failures;
    }
    SkillSummaryRow row(std::string group) const {
        SkillSummaryRow r;
        r.group = std::move(group);
        r.n = static_cast<int>(recorded.size());
        r.failures = failures;
        if (r.n == 0) return r;
        double sr = 0, sp = 0, sd = 0, sd2 = 0;
        for (int i = 0; i < r.n; ++i) {
            const double d = policy[static_cast<std::size_t>(i)] - recorded[static_cast<std::size_t>(i)];
            sr += recorded[static_cast<std::size_t>(i)];
            sp += policy[static_cast<std::size_t>(i)];
            sd += d;
            sd2 += d * d;
            if (d < 0) ++r.faster;
            else if (d == 0) ++r.equal;
            else ++r.slower;
        }
        r.recorded_mean = sr / r.n;
        r.policy_mean = sp / r.n;
        r.diff_mean = sd / r.n;
        if (r.n > 1) {
            const double var = (sd2 - sd * sd / r.n) / (r.n - 1);
            r.diff_se = std::sqrt(std::max(var, 0.0) / r.n);
        }
        return r;
    }
};

void writeRows(std::ostream& os, const char* first_col, const std::vector<SkillSummaryRow>& rows) {
    fmt::print(os, "{:<8} {:>5} {:>9} {:>9} {:>9} {:>7} {:>7} {:>7} {:>7} {:>7}\n", first_col, "n",
               "recorded", "policy", "diff", "se", "faster", "equal", "slower", "failed");
    for (const auto& r : rows) {
        fmt::print(os, "{:<8} {:>5} {:>9.3f} {:>9.3f} {:>+9.3f} {:>7.3f} {:>7} {:>7} {:>7} {:>7}\n",
                   r.group, r.n, r.recorded_mean, r.policy_mean, r.diff_mean, r.diff_se, r.faster,
                   r.equal, r.slower, r.failures);
    }
}

}  // namespace

SkillSummary summarizeSkill(const std::vector<LooseBallSituation>& situations,
                            const std::vector<SituationResult>& results) {
    SkillSummary out;
    std::map<int, Acc> by_side, by_type;
    Acc all;
    struct Best {
        int n = 0;
        double best = 0, rec = 0;
        int no_later = 0;
        bool seen = false;
    } best[2];
    for (std::size_t i = 0; i < situations.size() && i < results.size(); ++i) {
        const auto& s = situations[i];
        const auto& r = results[i];
        if (s.end != PhaseEnd::Reached) continue;
        if (r.reacher) {
            by_side[s.first->side == physics::Side::Left ? 0 : 1].add(s.cycles, *r.reacher);
            by_type[r.reacher->type].add(s.cycles, *r.reacher);
            all.add(s.cycles, *r.reacher);
        }
        for (int k = 0; k < 2; ++k) {
            if (!r.best[k]) continue;
            best[k].seen = true;
            ++best[k].n;
            best[k].best += r.best[k]->cycles;
            best[k].rec += s.cycles;
            if (r.best[k]->cycles <= s.cycles) ++best[k].no_later;
        }
    }
    for (const auto& [side, acc] : by_side) out.by_team.push_back(acc.row(side == 0 ? "l" : "r"));
    for (const auto& [type, acc] : by_type) {
        out.by_type.push_back(acc.row(fmt::format("type {}", type)));
    }
    out.all = all.row("all");
    for (int k = 0; k < 2; ++k) {
        if (!best[k].seen) continue;
        TeamBestRow t;
        t.team = k == 0 ? "l" : "r";
        t.n = best[k].n;
        t.best_mean = best[k].best / best[k].n;
        t.recorded_mean = best[k].rec / best[k].n;
        t.no_later_share = static_cast<double>(best[k].no_later) / best[k].n;
        out.team_best.push_back(t);
    }
    return out;
}

void writeSkillSection(std::ostream& os, const GameLog& log,
                       const std::vector<LooseBallSituation>& situations,
                       const std::vector<SituationResult>& results,
                       const SkillReplayOptions& opts, double seconds) {
    std::size_t episodes = 0, failed = 0, skipped = 0;
    for (const auto& r : results) {
        episodes += r.attempts.size();
        skipped += static_cast<std::size_t>(r.skipped);
        for (const auto& a : r.attempts) failed += a.success || a.censored ? 0 : 1;
    }
    fmt::print(os, "\n## skill intercept, policy {}\n", opts.policy);
    fmt::print(os,
               "settings    action set {}, environment {}, seed {}, at most {} cycles, team {}, "
               "each player alone with the ball from its recorded start state\n",
               opts.action_set == skills::ActionSet::Classic ? "classic" : "modern",
               opts.noise_free ? "noise-free" : "noisy (the match's parameters)", opts.seed,
               opts.max_cycles,
               !opts.team ? std::string("both")
                          : (*opts.team == physics::Side::Left ? log.team_l + " (l)"
                                                                : log.team_r + " (r)"));
    fmt::print(os,
               "episodes    {} ({} failed) in {:.2f} s; {} players skipped (a lower bound shows "
               "they cannot beat their team's best), the rest stopped at the best so far\n",
               episodes, failed, seconds, skipped);

    fmt::print(os, "\n### per situation\n");
    fmt::print(os, "{:>4} {:>5} {:<12} {:>6} {:>6} {:>4} {:>7} {:>7} {:>6} {:>7} {:>7} {:>7}\n",
               "id", "time", "kind", "first", "cycles", "type", "ball_x", "ball_y", "speed",
               "ours", "best_l", "best_r");
    for (std::size_t i = 0; i < situations.size() && i < results.size(); ++i) {
        const auto& s = situations[i];
        const auto& r = results[i];
        auto best = [&](int k) {
            return r.best[k] ? fmt::format("{}:{}", r.best[k]->cycles, r.best[k]->id.unum)
                             : std::string("-");
        };
        fmt::print(os, "{:>4} {:>5} {:<12} {:>6} {:>6} {:>4} {:>7.2f} {:>7.2f} {:>6.2f} {:>7} {:>7} {:>7}\n",
                   s.id, s.start_time, situationKind(s), s.first ? playerName(*s.first) : "-",
                   s.end == PhaseEnd::Reached ? std::to_string(s.cycles) : "-",
                   r.reacher ? std::to_string(r.reacher->type) : "-", s.start.ball.pos.x,
                   s.start.ball.pos.y, s.start.ball.vel.norm(),
                   r.reacher ? std::to_string(r.reacher->cycles) : "-", best(0), best(1));
    }
    const SkillSummary sum = summarizeSkill(situations, results);
    fmt::print(os,
               "\n### per team: the recorded first reacher vs our policy from the same player's "
               "start state\n");
    std::vector<SkillSummaryRow> team_rows = sum.by_team;
    team_rows.push_back(sum.all);
    writeRows(os, "team", team_rows);
    fmt::print(os, "\n### per player type (of the first reacher)\n");
    writeRows(os, "type", sum.by_type);
    fmt::print(os, "\n### team best: the team's fastest player under our policy vs the recorded first reach\n");
    fmt::print(os, "{:<8} {:>5} {:>9} {:>9} {:>9}\n", "team", "n", "best", "recorded", "no later");
    for (const auto& t : sum.team_best) {
        fmt::print(os, "{:<8} {:>5} {:>9.3f} {:>9.3f} {:>8.1f}%\n", t.team, t.n, t.best_mean,
                   t.recorded_mean, 100.0 * t.no_later_share);
    }
}

}  // namespace rc2d::replay
