// SPDX-License-Identifier: MIT
// `rc2d replay MATCH.rcg[.gz] [--rcl MATCH.rcl[.gz]] --skill intercept --policy NAME
//  [--team l|r] [--report OUT]`: extracts the loose-ball situations of a recorded match, replays
// them with one of our intercept policies, and with --rcl checks the physics model's one-step
// prediction against the recorded commands and states (docs/replay.md).
#include <CLI/CLI.hpp>

#include <chrono>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "agent/cli.h"
#include "agent/subcommand.h"
#include "replay/fidelity.h"
#include "replay/report.h"
#include "replay/situations.h"
#include "replay/text_log.h"
#ifdef RC2D_REPLAY_WITH_SKILLS
#include "replay/skill_report.h"
#include "skills/intercept/intercept_factory.h"
#endif

namespace {

struct ReplayArgs {
    std::string rcg;
    std::string rcl;
    std::string skill;
    std::string policy = "mb";
    std::string team;
    std::string report;
    std::string action_set = "classic";
    bool noise_free = false;
    std::uint64_t seed = 1;
    int max_cycles = 50;
    int threads = 2;
    double min_ball_speed = 0.1;
    bool allow_partial = false;
};

using rc2d::agent::fail;
using rc2d::agent::warn;

double secondsSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

int runReplay(const ReplayArgs& a) {
    using namespace rc2d::replay;
    const auto t0 = std::chrono::steady_clock::now();
#ifdef RC2D_REPLAY_WITH_SKILLS
    // A bad policy spec is a usage error: say so before reading a large log.
    if (!a.skill.empty()) (void)rc2d::skills::makeInterceptPolicy(rc2d::skills::parsePolicySpec(a.policy));
#endif
    std::ofstream report;
    if (!a.report.empty()) {
        report.open(a.report);
        if (!report) return fail("replay", "cannot write " + a.report);
    }
    GameLog game;
    if (const auto st = readGameLog(a.rcg, game); !st) {
        // A log cut short (a crash, a copy in progress) is refused unless asked for: a report
        // over part of a match must not pass for the whole.
        if (game.frames.empty()) return fail("replay", st.error().describe());
        if (!a.allow_partial)
            return fail("replay", st.error().describe() + "; only " +
                                      std::to_string(game.frames.size()) +
                                      " frames could be read (--allow-partial to replay them)");
        warn("replay", st.error().describe() + "; --allow-partial: continuing with the " +
                           std::to_string(game.frames.size()) + " frames read before that line");
    } else if (game.frames.empty()) {
        return fail("replay", a.rcg + ": no (show ...) frames in the game log");
    }
    ReportSource src;
    src.rcg_path = a.rcg;
    src.min_ball_speed = a.min_ball_speed;
    TextLog text;
    if (!a.rcl.empty()) {
        if (const auto st = readTextLog(a.rcl, text); !st) {
            if (text.player_lines == 0) return fail("replay", st.error().describe());
            if (!a.allow_partial)
                return fail("replay", st.error().describe() + "; only " +
                                          std::to_string(text.cycles.size()) +
                                          " cycles could be read (--allow-partial to use them)");
            warn("replay", st.error().describe() + "; --allow-partial: continuing with the " +
                               std::to_string(text.cycles.size()) + " cycles read before that line");
        } else if (text.player_lines == 0) {
            return fail("replay", a.rcl + ": no player commands ('TIME,STOPPAGE<TAB>Recv TEAM_UNUM: ...' lines) "
                                  "in the text log");
        }
        src.rcl_path = a.rcl;
        src.rcl_player_lines = text.player_lines;
    }
    const double read_s = secondsSince(t0);
    const rc2d::physics::Model model = modelFromLog(game);
    ExtractionOptions eo;
    eo.min_ball_speed = a.min_ball_speed;
    const auto situations = extractSituations(game, eo);

    std::ostringstream out;
    writeReportHeader(out, game, src, situations);
    if (!a.skill.empty()) {
#ifdef RC2D_REPLAY_WITH_SKILLS
        SkillReplayOptions so;
        so.policy = a.policy;
        if (a.team == "l") so.team = rc2d::physics::Side::Left;
        if (a.team == "r") so.team = rc2d::physics::Side::Right;
        so.action_set = a.action_set == "modern" ? rc2d::skills::ActionSet::Modern
                                                 : rc2d::skills::ActionSet::Classic;
        so.noise_free = a.noise_free;
        so.seed = a.seed;
        so.max_cycles = a.max_cycles;
        so.threads = a.threads;
        const auto ts = std::chrono::steady_clock::now();
        const auto results = replaySkill(game, situations, model, so);
        writeSkillSection(out, game, situations, results, so, secondsSince(ts));
#else
        return fail("replay", "this build has no skills/learning layer, --skill unavailable");
#endif
    }
    if (!a.rcl.empty()) {
        const auto tf = std::chrono::steady_clock::now();
        const FidelityReport fid = measureOneStepFidelity(game, text, model);
        writeFidelitySection(out, fid);
        std::cerr << "rc2d replay: fidelity check " << secondsSince(tf) << " s\n";
    }
    if (report.is_open()) {
        report << out.str();
        if (!report.flush()) return fail("replay", "cannot write " + a.report, 1);
    }
    // The summary tables go to stdout; with --report the per-situation lines only to the file.
    // Names and messages come from the log: never raw bytes on the terminal.
    std::istringstream in(out.str());
    std::string line;
    bool per_situation = false;
    while (std::getline(in, line)) {
        if (line.rfind("### ", 0) == 0) per_situation = line == "### per situation";
        if (!per_situation || a.report.empty()) std::cout << rc2d::agent::printable(line, 1 << 20) << '\n';
    }
    std::cerr << "rc2d replay: " << game.frames.size() << " frames, " << situations.size()
              << " situations; reading " << read_s << " s, total " << secondsSince(t0) << " s\n";
    return 0;
}

std::function<int()> setupReplay(CLI::App& app) {
    auto a = std::make_shared<ReplayArgs>();
    using rc2d::agent::integerIn;
    app.add_option("match", a->rcg, "Game log MATCH.rcg or MATCH.rcg.gz (ULG4, ULG5, ULG6)")
        ->required()
        ->check(rc2d::agent::nonEmptyFile());
    app.add_option("--rcl", a->rcl,
                   "Text log MATCH.rcl[.gz]: adds the one-step physics fidelity check")
        ->check(rc2d::agent::nonEmptyFile());
    app.add_flag("--allow-partial", a->allow_partial,
                 "Replay what could be read from a log that is cut short or corrupt (else an error)");
    auto* skill = app.add_option("--skill", a->skill, "Skill to replay the situations with")
                      ->check(CLI::IsMember({"intercept"}));
    // The options of the skill replay need --skill: given alone they would be ignored.
    app.add_option("--policy", a->policy, "Intercept policy spec (mb, omni, cmu, newton, learnt, ...)")
        ->capture_default_str()
        ->needs(skill);
    app.add_option("--team", a->team, "Replay only this team's players")
        ->check(CLI::IsMember({"l", "r"}))
        ->needs(skill);
    app.add_option("--report", a->report,
                   "Write the full report (with per-situation lines) here; stdout gets the summary");
    app.add_option("--action-set", a->action_set, "classic (turn, forward dash) or modern")
        ->check(CLI::IsMember({"classic", "modern"}))
        ->capture_default_str()
        ->needs(skill);
    app.add_flag("--noise-free", a->noise_free,
                 "Replay episodes without noise (default: the match's noisy parameters)")
        ->needs(skill);
    app.add_option("--seed", a->seed, "Noise seed of the replayed episodes")
        ->capture_default_str()
        ->check(rc2d::agent::integerAtLeast(0))
        ->needs(skill);
    app.add_option("--max-cycles", a->max_cycles,
                   "Episode limit (the benchmark uses 100; recorded phases are far shorter)")
        ->capture_default_str()
        ->check(integerIn(1, 10000))
        ->needs(skill);
    app.add_option("--threads", a->threads, "Worker threads (results do not depend on it)")
        ->capture_default_str()
        ->check(integerIn(1, 256));
    app.add_option("--min-ball-speed", a->min_ball_speed,
                   "A loose-ball phase needs at least this ball speed at its start (m/cycle)")
        ->capture_default_str()
        ->check(rc2d::agent::numberIn(0.0, 10.0));
    return [a] { return runReplay(*a); };
}

const bool kRegistered = rc2d::agent::registerSubcommand(
    {"replay",
     "Replay a recorded match: loose-ball situations with an intercept policy, physics fidelity",
     setupReplay});

}  // namespace
