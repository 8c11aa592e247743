// SPDX-License-Identifier: MIT
#include "rig/bench_summary.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace rc2d::rig {

CycleSummary summarizeTrials(const std::vector<TrialResult>& results, int limit) {
    CycleSummary s;
    s.limit = limit;
    s.n = static_cast<int>(results.size());
    std::vector<int> ok;
    double all_sum = 0.0, kept_sum = 0.0;
    int kept = 0;
    for (const auto& r : results) {
        const std::string name(statusName(r.status));
        auto it = std::find_if(s.status_counts.begin(), s.status_counts.end(),
                               [&](const auto& p) { return p.first == name; });
        if (it == s.status_counts.end()) s.status_counts.emplace_back(name, 1);
        else ++it->second;
        s.setup_retries_total += r.setup_retries;
        const double c = r.status == TrialStatus::Ok ? *r.cycles : limit;
        if (r.status == TrialStatus::Ok) ok.push_back(*r.cycles);
        all_sum += c;
        if (r.status == TrialStatus::Playmode) {
            ++s.n_playmode;
        } else {
            kept_sum += c;
            ++kept;
        }
    }
    s.n_ok = static_cast<int>(ok.size());
    s.n_failed = s.n - s.n_ok;
    if (s.n > 0) s.mean_failures_as_limit = all_sum / s.n;
    if (kept > 0) s.mean_playmode_excluded = kept_sum / kept;
    if (!ok.empty()) {
        double sum = 0.0;
        for (int c : ok) sum += c;
        const double mean = sum / static_cast<double>(ok.size());
        double var = 0.0;
        for (int c : ok) var += (c - mean) * (c - mean);
        var /= static_cast<double>(ok.size());
        s.mean = mean;
        s.stddev = std::sqrt(var);
        if (ok.size() > 1) s.sem = *s.stddev / std::sqrt(static_cast<double>(ok.size()));
        std::sort(ok.begin(), ok.end());
        s.median = ok[ok.size() / 2];
        s.min = ok.front();
        s.max = ok.back();
    }
    return s;
}

StartStats startStats(const std::vector<TrialResult>& results) {
    StartStats st;
    std::vector<const TrialResult*> rs;
    for (const auto& r : results) {
        if (r.status == TrialStatus::SetupFailed) ++st.n_setup_failed;
        if (r.start_bound && r.start_error) rs.push_back(&r);
    }
    st.n = static_cast<int>(rs.size());
    for (const auto* r : rs)
        if (r->setup_retries > 0) ++st.n_with_retries;
    if (rs.empty()) return st;
    auto component = [&](double StartDeviation::*m) {
        StartStats::Component c;
        double sum = 0.0;
        for (const auto* r : rs) {
            const double e = (*r->start_error).*m;
            const double b = (*r->start_bound).*m;
            sum += e;
            c.max = std::max(c.max, e);
            if (b > 0) c.max_frac_of_bound = std::max(c.max_frac_of_bound, e / b);
        }
        c.mean = sum / static_cast<double>(rs.size());
        return c;
    };
    st.ball_pos = component(&StartDeviation::ball_pos);
    st.ball_vel = component(&StartDeviation::ball_vel);
    st.player_pos = component(&StartDeviation::player_pos);
    st.player_vel = component(&StartDeviation::player_vel);
    st.body = component(&StartDeviation::body);
    for (const auto* r : rs) {
        if (!r->start_consistency) continue;
        st.consistency_max_ball = std::max(st.consistency_max_ball, r->start_consistency->ball);
        st.consistency_max_player =
            std::max(st.consistency_max_player, r->start_consistency->player);
    }
    return st;
}

std::string summaryLine(const CycleSummary& s) {
    auto num = [](const std::optional<double>& v) {
        return v ? fmt::format("{:.3f}", *v) : std::string("n/a");
    };
    std::string counts;
    for (const auto& [name, n] : s.status_counts)
        counts += fmt::format("{}{}={}", counts.empty() ? "" : " ", name, n);
    return fmt::format("ok={}/{} mean={} sem={} median={} failed={} (mean, failures as {}: {}) [{}]",
                       s.n_ok, s.n, num(s.mean), num(s.sem),
                       s.median ? std::to_string(*s.median) : std::string("n/a"), s.n_failed,
                       s.limit, num(s.mean_failures_as_limit), counts);
}

}  // namespace rc2d::rig
