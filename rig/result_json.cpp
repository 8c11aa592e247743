// SPDX-License-Identifier: MIT
#include "rig/result_json.h"

#include <charconv>
#include <cmath>
#include <system_error>

#include <fmt/format.h>

#include "learning/situations.h"

namespace rc2d::rig {

using nlohmann::ordered_json;

double roundDecimals(double value, int decimals) {
    if (!std::isfinite(value)) return value;
    // Through the exact decimal text, like Python's round(): no x*10^k/10^k double rounding.
    char buf[400];
    const auto res = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::fixed, decimals);
    if (res.ec != std::errc()) return value;
    double out = value;
    std::from_chars(buf, res.ptr, out);
    return out == 0.0 ? 0.0 : out;
}

namespace {

ordered_json deviationJson(const StartDeviation& d) {
    ordered_json j;
    j["ball_pos"] = roundDecimals(d.ball_pos, 6);
    j["ball_vel"] = roundDecimals(d.ball_vel, 6);
    j["player_pos"] = roundDecimals(d.player_pos, 6);
    j["player_vel"] = roundDecimals(d.player_vel, 6);
    j["body"] = roundDecimals(d.body, 6);
    return j;
}

ordered_json consistencyJson(const StartConsistency& c) {
    ordered_json j;
    j["ball"] = roundDecimals(c.ball, 6);
    j["player"] = roundDecimals(c.player, 6);
    return j;
}

ordered_json stateJson(const StartState& s) {
    ordered_json j;
    learn::putSituationState(j, s);  // the situation's keys, in its order
    return j;
}

ordered_json retriesJson(const std::vector<RetryRecord>& rs) {
    ordered_json a = ordered_json::array();
    for (const auto& r : rs) {
        ordered_json j;
        j["t"] = r.t;
        j["t_launch"] = r.t_launch;
        const ordered_json dev = deviationJson(r.error);
        for (const auto& [k, v] : dev.items()) j[k] = v;
        if (r.consistency) {
            j["cons_ball"] = roundDecimals(r.consistency->ball, 6);
            j["cons_player"] = roundDecimals(r.consistency->player, 6);
        }
        a.push_back(std::move(j));
    }
    return a;
}

template <typename T>
ordered_json orNull(const std::optional<T>& v) {
    return v ? ordered_json(*v) : ordered_json(nullptr);
}

}  // namespace

ordered_json trialToJson(const TrialResult& r) {
    ordered_json j;
    j["id"] = r.id;
    j["status"] = std::string(statusName(r.status));
    if (r.status == TrialStatus::SetupFailed) {
        j["setup_retries"] = r.setup_retries;
        j["retry_errors"] = retriesJson(r.retry_errors);
        j["t_start"] = orNull(r.t_start);
    } else if (r.status != TrialStatus::PlayerLost) {
        j["cycles"] = orNull(r.cycles);
        if (r.playmode) j["playmode"] = *r.playmode;
        j["t_start"] = orNull(r.t_start);
        j["t_end"] = orNull(r.t_end);
        j["final_dist"] = roundDecimals(r.final_dist, 5);
        j["min_dist"] = roundDecimals(r.min_dist, 5);
        j["setup_retries"] = r.setup_retries;
        if (r.start_error) j["start_error"] = deviationJson(*r.start_error);
        if (r.start_bound) j["start_bound"] = deviationJson(*r.start_bound);
        if (r.start_consistency) j["start_consistency"] = consistencyJson(*r.start_consistency);
        if (r.start_state) j["start_state"] = stateJson(*r.start_state);
        if (!r.retry_errors.empty()) j["retry_errors"] = retriesJson(r.retry_errors);
        if (r.kicked_at) j["kicked_at"] = *r.kicked_at;
    }
    j["kickable_area"] = roundDecimals(r.kickable_area, 6);
    j["player_type"] = r.player_type;
    return j;
}

std::string pythonFloatText(double v) {
    if (std::isnan(v)) return "NaN";
    if (std::isinf(v)) return v > 0 ? "Infinity" : "-Infinity";
    if (v == 0.0) return std::signbit(v) ? "-0.0" : "0.0";
    // The shortest round-trip digits, then Python's layout: fixed for -4 < decpt <= 16.
    char buf[64];
    const auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific);
    const std::string sci(buf, res.ptr);
    const auto e_at = sci.find('e');
    std::string digits;
    for (std::size_t i = 0; i < e_at; ++i)
        if (sci[i] >= '0' && sci[i] <= '9') digits += sci[i];
    const int exp10 = std::stoi(sci.substr(e_at + 1));
    const int decpt = exp10 + 1;
    const int n = static_cast<int>(digits.size());
    std::string out;
    if (v < 0) out.push_back('-');
    const auto zeros = [&](int k) { out.append(static_cast<std::size_t>(k), '0'); };
    if (decpt > -4 && decpt <= 16) {
        if (decpt <= 0) {
            out.append("0.");
            zeros(-decpt);
            out.append(digits);
        } else if (decpt >= n) {
            out.append(digits);
            zeros(decpt - n);
            out.append(".0");
        } else {
            out.append(digits, 0, static_cast<std::size_t>(decpt));
            out.push_back('.');
            out.append(digits, static_cast<std::size_t>(decpt));
        }
    } else {
        out.push_back(digits[0]);
        if (n > 1) {
            out.push_back('.');
            out.append(digits, 1);
        }
        out.append(fmt::format("e{}{:02}", exp10 < 0 ? '-' : '+', exp10 < 0 ? -exp10 : exp10));
    }
    return out;
}

std::string dumpCompact(const ordered_json& j) {
    switch (j.type()) {
        case ordered_json::value_t::object: {
            std::string out = "{";
            bool first = true;
            for (const auto& [k, v] : j.items()) {
                if (!first) out += ',';
                first = false;
                out += ordered_json(k).dump();
                out += ':';
                out += dumpCompact(v);
            }
            return out + "}";
        }
        case ordered_json::value_t::array: {
            std::string out = "[";
            for (std::size_t i = 0; i < j.size(); ++i) {
                if (i) out += ',';
                out += dumpCompact(j[i]);
            }
            return out + "]";
        }
        case ordered_json::value_t::number_float: return pythonFloatText(j.get<double>());
        default: return j.dump();
    }
}

std::string trialToJsonLine(const TrialResult& r) { return dumpCompact(trialToJson(r)); }

ordered_json summaryToJson(const CycleSummary& s) {
    ordered_json j;
    j["n"] = s.n;
    j["n_ok"] = s.n_ok;
    j["n_failed"] = s.n_failed;
    j["mean_cycles"] = orNull(s.mean);
    j["std_cycles"] = orNull(s.stddev);
    j["sem_cycles"] = orNull(s.sem);
    j["mean_cycles_failures_as_limit"] = orNull(s.mean_failures_as_limit);
    j["median_cycles"] = orNull(s.median);
    j["min_cycles"] = orNull(s.min);
    j["max_cycles"] = orNull(s.max);
    ordered_json counts = ordered_json::object();
    for (const auto& [name, n] : s.status_counts) counts[name] = n;
    j["status_counts"] = counts;
    j["setup_retries_total"] = s.setup_retries_total;
    j["n_playmode"] = s.n_playmode;
    j["mean_cycles_playmode_excluded"] = orNull(s.mean_playmode_excluded);
    j["cycle_limit"] = s.limit;
    return j;
}

ordered_json startStatsToJson(const StartStats& s) {
    ordered_json j;
    j["n"] = s.n;
    j["n_setup_failed"] = s.n_setup_failed;
    j["n_with_retries"] = s.n_with_retries;
    if (s.n == 0) return j;
    auto comp = [](const StartStats::Component& c) {
        ordered_json o;
        o["mean"] = c.mean;
        o["max"] = c.max;
        o["max_frac_of_bound"] = c.max_frac_of_bound;
        return o;
    };
    j["ball_pos"] = comp(s.ball_pos);
    j["ball_vel"] = comp(s.ball_vel);
    j["player_pos"] = comp(s.player_pos);
    j["player_vel"] = comp(s.player_vel);
    j["body"] = comp(s.body);
    j["consistency_max_ball"] = s.consistency_max_ball;
    j["consistency_max_player"] = s.consistency_max_player;
    return j;
}

}  // namespace rc2d::rig
