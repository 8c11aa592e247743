// SPDX-License-Identifier: MIT
// `rc2d wm-accuracy REC...`: replays `rc2d play --record` files through the world model and
// prints the error distribution against the server's fullstate, per view width.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "agent/cli.h"
#include "agent/subcommand.h"
#include "worldmodel/accuracy_replay.h"

namespace {

struct Args {
    std::vector<std::string> files;
    bool json = false;
    double ball_max_dist = 1e9;
    std::string csv;
    bool allow_partial = false;
};

using rc2d::agent::fail;

double meanOf(const std::vector<double>& v) {
    double s = 0.0;
    for (double x : v) s += x;
    return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

/// Nearest-rank percentile of an unsorted sample (p in [0, 1]).
double percentile(std::vector<double> v, double p) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const auto k = static_cast<std::size_t>(std::ceil(p * static_cast<double>(v.size())));
    return v[std::min(v.size() - 1, k == 0 ? 0 : k - 1)];
}

const char* viewName(rc2d::net::ViewWidth w) {
    switch (w) {
        case rc2d::net::ViewWidth::Narrow: return "narrow";
        case rc2d::net::ViewWidth::Normal: return "normal";
        case rc2d::net::ViewWidth::Wide: return "wide";
    }
    return "?";
}

std::function<int()> setup(CLI::App& app) {
    auto a = std::make_shared<Args>();
    app.add_option("recordings", a->files, "files written by rc2d play --record")
        ->required()
        ->check(rc2d::agent::nonEmptyFile());
    app.add_flag("--json", a->json, "print JSON instead of a table");
    app.add_option("--ball-max-dist", a->ball_max_dist,
                   "ball errors only for cycles with the ball nearer than this (m)")
        ->check(rc2d::agent::numberIn(0.0, 1e9));
    app.add_option("--csv", a->csv, "also write every sample to this CSV file");
    app.add_flag("--allow-partial", a->allow_partial,
                 "skip lines that do not parse (else the first one is an error)");
    return [a] {
        using rc2d::wm::AccuracySample;
        std::map<std::string, std::vector<AccuracySample>> by_view;
        std::vector<rc2d::wm::EpisodeLook> episodes;
        int bad = 0;
        std::ofstream csv;
        if (!a->csv.empty()) {
            csv.open(a->csv);
            if (!csv) return fail("wm-accuracy", "cannot write " + a->csv);
            csv << "file,time,view,saw,self_pos_err,self_vel_err,body_err_deg,ball_known,ball_dist,"
                   "ball_seen_ago,ball_pos_err,ball_vel_err\n";
        }
        for (const auto& f : a->files) {
            std::ifstream in(f);
            if (!in) return fail("wm-accuracy", f + ": cannot open");
            const auto r = rc2d::wm::replayAccuracy(in);
            // A file that is not a recording, or one cut short, must not pass for a result.
            if (r.bad_lines > 0 && !a->allow_partial)
                return fail("wm-accuracy", f + ": " + std::to_string(r.bad_lines) + " of " +
                                               std::to_string(r.lines) + " lines do not parse; the first: " +
                                               r.first_bad.substr(0, 200) + " (--allow-partial to skip them)");
            if (r.samples.empty())
                return fail("wm-accuracy", f + ": no cycle to compare (" + std::to_string(r.lines) + " lines, " +
                                               std::to_string(r.fullstates) +
                                               " fullstates): not a recording of `rc2d play --record` "
                                               "with fullstate on?");
            if (csv.is_open())
                for (const auto& s : r.samples)
                    csv << f << ',' << s.time << ',' << viewName(s.view) << ',' << s.saw_this_cycle
                        << ',' << s.self_pos_err << ',' << s.self_vel_err << ',' << s.body_err_deg
                        << ',' << s.ball_known << ',' << s.ball_dist << ',' << s.ball_seen_ago << ','
                        << s.ball_pos_err << ',' << s.ball_vel_err << '\n';
            bad += r.bad_lines;
            if (r.bad_lines > 0)
                rc2d::agent::warn("wm-accuracy", f + ": skipped " + std::to_string(r.bad_lines) +
                                                     " lines that do not parse; the first: " + r.first_bad.substr(0, 200));
            for (const auto& s : r.samples) by_view[viewName(s.view)].push_back(s);
            episodes.insert(episodes.end(), r.episodes.begin(), r.episodes.end());
        }
        nlohmann::json out = nlohmann::json::object();
        for (const auto& [view, samples] : by_view) {
            std::vector<double> pos, body, vel, bpos, bvel, bpos_seen;
            for (const auto& s : samples) {
                pos.push_back(s.self_pos_err);
                body.push_back(s.body_err_deg);
                vel.push_back(s.self_vel_err);
                if (s.ball_known && s.ball_dist < a->ball_max_dist) {
                    bpos.push_back(s.ball_pos_err);
                    bvel.push_back(s.ball_vel_err);
                    if (s.ball_seen_ago == 0) bpos_seen.push_back(s.ball_pos_err);
                }
            }
            auto stat = [](const std::vector<double>& v) {
                return nlohmann::json{{"n", v.size()}, {"median", percentile(v, 0.5)},
                                      {"p95", percentile(v, 0.95)}};
            };
            out[view] = {{"self_pos_m", stat(pos)},       {"body_dir_deg", stat(body)},
                         {"self_vel_mpc", stat(vel)},     {"ball_pos_m", stat(bpos)},
                         {"ball_vel_mpc", stat(bvel)},    {"ball_pos_seen_now_m", stat(bpos_seen)}};
        }
        // Trainer episodes (intercept benchmark sessions): how soon the ball is found and how
        // fast its velocity settles.
        nlohmann::json eps = nlohmann::json::object();
        if (!episodes.empty()) {
            std::vector<double> all, ahead, behind;
            int never = 0;
            std::array<std::vector<double>, 5> vel;
            for (const auto& e : episodes) {
                if (!e.first_seen) {
                    ++never;
                } else {
                    all.push_back(*e.first_seen);
                    (std::abs(e.ball_dir_deg) > 90.0 ? behind : ahead).push_back(*e.first_seen);
                }
                for (std::size_t k = 0; k < 5; ++k)
                    if (e.vel_err_after_sees[k]) vel[k].push_back(*e.vel_err_after_sees[k]);
            }
            auto stat = [](const std::vector<double>& v) {
                return nlohmann::json{{"n", v.size()}, {"mean", meanOf(v)},
                                      {"median", percentile(v, 0.5)}, {"p95", percentile(v, 0.95)}};
            };
            eps["episodes"] = episodes.size();
            eps["never_seen"] = never;
            eps["first_seen_cycles"] = {{"all", stat(all)}, {"ball_ahead", stat(ahead)},
                                        {"ball_behind", stat(behind)}};
            for (std::size_t k = 0; k < 5; ++k)
                eps["ball_vel_err_after_sees"][std::to_string(k + 1)] = stat(vel[k]);
            out["episodes"] = eps;
        }
        if (a->json) {
            std::cout << out.dump(2) << "\n";
        } else {
            fmt::print("{:<8} {:<20} {:>7} {:>9} {:>9}\n", "view", "quantity", "n", "median", "p95");
            for (const auto& [view, q] : out.items()) {
                if (view == "episodes") continue;
                for (const auto& [name, s] : q.items())
                    fmt::print("{:<8} {:<20} {:>7} {:>9.4f} {:>9.4f}\n", view, name,
                               s["n"].get<std::size_t>(), s["median"].get<double>(),
                               s["p95"].get<double>());
            }
            if (!eps.empty()) {
                fmt::print("\nintercept episodes: {} (ball never seen in {})\n",
                           eps["episodes"].get<std::size_t>(), eps["never_seen"].get<int>());
                fmt::print("{:<28} {:>6} {:>8} {:>8} {:>8}\n", "quantity", "n", "mean", "median", "p95");
                auto row = [](const std::string& name, const nlohmann::json& s) {
                    fmt::print("{:<28} {:>6} {:>8.3f} {:>8.3f} {:>8.3f}\n", name,
                               s["n"].get<std::size_t>(), s["mean"].get<double>(),
                               s["median"].get<double>(), s["p95"].get<double>());
                };
                for (const char* k : {"all", "ball_ahead", "ball_behind"})
                    row(std::string("first seen (cycles), ") + k, eps["first_seen_cycles"][k]);
                for (const char* k : {"1", "2", "3", "4", "5"})
                    row(std::string("ball vel err after ") + k + " sees", eps["ball_vel_err_after_sees"][k]);
            }
        }
        if (bad > 0) rc2d::agent::warn("wm-accuracy", std::to_string(bad) + " lines did not parse (skipped)");
        if (csv.is_open() && !csv.flush()) return fail("wm-accuracy", "cannot write " + a->csv, 1);
        return 0;
    };
}

const bool kRegistered = rc2d::agent::registerSubcommand(
    {"wm-accuracy", "Replay rc2d play --record files and report world-model errors vs fullstate",
     setup});

}  // namespace
