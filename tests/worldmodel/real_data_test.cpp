// SPDX-License-Identifier: MIT
// The world model against real rcssserver 19 data: the v19 stream capture (tests/data/stream)
// with the trainer's see_global as ground truth.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <regex>

#include "net/protocol/commands.h"
#include "net/protocol/parser.h"
#include "worldmodel/accuracy_replay.h"
#include "worldmodel/self_localizer.h"
#include "worldmodel/world_model.h"

namespace {

using rc2d::geom::degToRad;
using rc2d::geom::normalizeRad;
using rc2d::geom::radToDeg;
using rc2d::geom::Vec2;
using rc2d::wm::Landmarks;
using rc2d::wm::SelfLocalizer;
using rc2d::wm::WorldModel;
namespace net = rc2d::net;
namespace physics = rc2d::physics;

// The one pitch table (sim/pitch) against the real server: the distances A1 saw to every flag,
// goal and line versus A1's true position from the trainer's see_global of the same cycle.
TEST(LandmarksGolden, SeenDistancesMatchTheTablesPositions) {
    using rc2d::wm::Line;
    EXPECT_EQ(*rc2d::wm::worldLandmarkPosition("f t l 30"), Vec2(-30, -39));
    EXPECT_EQ(*rc2d::wm::worldLandmarkPosition("f r b 20"), Vec2(57.5, 20));
    EXPECT_EQ(*rc2d::wm::worldLandmarkPosition("f g l b"), Vec2(-52.5, 7.01));
    EXPECT_EQ(*rc2d::wm::worldLandmarkPosition("f p r t"), Vec2(36, -20.16));
    EXPECT_FALSE(rc2d::wm::worldLandmarkPosition("F").has_value());
    std::ifstream truth_in(RC2D_TEST_DATA_DIR "/stream/v19_trainer_see_global.txt");
    ASSERT_TRUE(truth_in);
    std::map<int, Vec2> truth;  // the last see_global of each cycle
    const std::regex re(R"(^\(see_global (\d+) .*\(\(p "TeamA" 1\) ([-0-9.e]+) ([-0-9.e]+) )");
    std::string line;
    while (std::getline(truth_in, line)) {
        std::smatch m;
        if (std::regex_search(line, m, re)) truth[std::stoi(m[1])] = {std::stod(m[2]), std::stod(m[3])};
    }
    std::ifstream in(RC2D_TEST_DATA_DIR "/stream/v19_recv.txt");
    ASSERT_TRUE(in);
    int checked = 0, lines_checked = 0;
    while (std::getline(in, line)) {
        if (line.rfind("(see ", 0) != 0) continue;
        const auto r = net::parseServerMessage(line);
        ASSERT_TRUE(r);
        const auto& s = std::get<net::See>(*r);
        // Cycle 0 has sees from before the move; from 339 on, distances are Gaussian.
        if (s.time == 0 || s.time >= 339 || !truth.count(s.time)) continue;
        const Vec2 self = truth[s.time];
        for (const auto& lm : s.landmarks) {
            if (lm.close || !lm.obs.dist) continue;
            const auto pos = rc2d::wm::worldLandmarkPosition(lm.name);
            ASSERT_TRUE(pos.has_value()) << lm.name;
            const double d = (*pos - self).norm();
            // Q(exp(Q(ln d, 0.01)), 0.1): at most 0.5 % plus 0.05 m, plus 6-digit truth.
            EXPECT_NEAR(*lm.obs.dist, d, 0.0051 * d + 0.051) << lm.name << " at " << s.time;
            ++checked;
        }
        for (const auto& l : s.lines) {
            // The reported distance is along the head ray, so at least the perpendicular one.
            const double perp = -Landmarks::beyond(static_cast<Line>(l.which), self);
            EXPECT_GE(*l.obs.dist, perp * 0.994 - 0.06) << l.which << " at " << s.time;
            ++lines_checked;
        }
    }
    EXPECT_GT(checked, 2000);
    EXPECT_GT(lines_checked, 100);
}

// Real data: the v19 stream player A1 (TeamA 1, left) against the trainer's see_global of the
// same cycle (ground truth; angles in whole degrees). Every see that has at least 3 flags.
TEST(SelfLocalizerGolden, RealSeesAgainstTrainerGroundTruth) {
    std::ifstream truth_in(RC2D_TEST_DATA_DIR "/stream/v19_trainer_see_global.txt");
    ASSERT_TRUE(truth_in);
    const std::regex head_re(R"(^\(see_global (\d+) )");
    const std::regex a1_re(R"(\(\(p "TeamA" 1\) (\S+) (\S+) \S+ \S+ (\S+) (\S+)[^)]*\))");
    struct Truth { Vec2 pos; double head_deg; };
    std::map<int, Truth> truth;
    std::string line;
    while (std::getline(truth_in, line)) {
        std::smatch h, m;
        if (!std::regex_search(line, h, head_re) || !std::regex_search(line, m, a1_re)) continue;
        const int t = std::stoi(h[1]);
        if (truth.count(t)) continue;  // the first see_global of a cycle
        truth[t] = {{std::stod(m[1]), std::stod(m[2])}, std::stod(m[3]) + std::stod(m[4])};
    }
    ASSERT_GT(truth.size(), 200u);

    std::ifstream in(RC2D_TEST_DATA_DIR "/stream/v19_recv.txt");
    ASSERT_TRUE(in);
    const SelfLocalizer loc(Landmarks(false));
    int n = 0;
    std::vector<double> errs;
    while (std::getline(in, line)) {
        if (line.rfind("(see ", 0) != 0) continue;
        auto msg = rc2d::net::parseServerMessage(line);
        ASSERT_TRUE(msg) << msg.error().describe();
        const auto& see = std::get<rc2d::net::See>(*msg);
        const auto it = truth.find(see.time);
        if (it == truth.end() || see.landmarks.size() < 3) continue;
        const auto est = loc.localize(see, std::nullopt);
        ASSERT_TRUE(est) << see.time;
        errs.push_back((est->pos - it->second.pos).norm());
        // Truth angles are rounded to whole degrees: allow that on top of the fit's own error.
        EXPECT_LT(std::abs(radToDeg(normalizeRad(est->head_rad - degToRad(it->second.head_deg)))), 2.0)
            << "cycle " << see.time;
        ++n;
    }
    ASSERT_GT(n, 100);
    std::sort(errs.begin(), errs.end());
    std::printf("localisation vs truth over %d sees: median %.3f m, p95 %.3f m\n", n,
                errs[errs.size() / 2], errs[errs.size() * 95 / 100]);
    EXPECT_LT(errs[errs.size() / 2], 0.1);
    EXPECT_LT(errs[errs.size() * 95 / 100], 0.35);
}

// Real data: the v19 stream (player A1, TeamA 1) replayed through the world model with the
// commands it sent, against the trainer's see_global of the same cycle, for the 300 normal
// play cycles (the malformed-command part after them is left out).
TEST(WorldModelGolden, V19StreamAgainstTrainerGroundTruth) {
    std::ifstream truth_in(RC2D_TEST_DATA_DIR "/stream/v19_trainer_see_global.txt");
    const std::regex head_re(R"(^\(see_global (\d+) )");
    const std::regex a1_re(R"(\(\(p "TeamA" 1\) (\S+) (\S+) \S+ \S+ (\S+) \S+[^)]*\))");
    const std::regex ball_re(R"(\(\(b\) (\S+) (\S+) \S+ \S+\))");
    struct Truth { Vec2 pos; double body_deg; Vec2 ball; };
    std::map<int, Truth> truth;
    std::string line;
    while (std::getline(truth_in, line)) {
        std::smatch h, m, b;
        if (!std::regex_search(line, h, head_re) || !std::regex_search(line, m, a1_re) ||
            !std::regex_search(line, b, ball_re))
            continue;
        const int t = std::stoi(h[1]);
        if (!truth.count(t))
            truth[t] = {{std::stod(m[1]), std::stod(m[2])}, std::stod(m[3]),
                        {std::stod(b[1]), std::stod(b[2])}};
    }
    std::ifstream msgs(RC2D_TEST_DATA_DIR "/stream/v19_merged.txt");
    std::ifstream dirs(RC2D_TEST_DATA_DIR "/stream/v19_merged.dir.txt");
    ASSERT_TRUE(msgs && dirs);
    WorldModel wm;
    physics::PlayerCommands cycle;
    bool have_body = false;
    std::vector<double> pos_err, body_err, ball_err;
    std::string dir;
    auto sample = [&] {
        const auto it = truth.find(wm.time());
        if (it == truth.end() || wm.time() < 2 || !wm.self().localized || !wm.ball().known) return;
        pos_err.push_back((wm.self().pos - it->second.pos).norm());
        body_err.push_back(std::abs(radToDeg(
            normalizeRad(wm.self().body_rad - degToRad(it->second.body_deg)))));
        ball_err.push_back((wm.ball().pos - it->second.ball).norm());
    };
    while (std::getline(msgs, line) && std::getline(dirs, dir)) {
        if (dir == "S") {
            for (const auto& c : rc2d::wm::splitCommands(line)) {
                auto cmd = net::parseCommand(c);
                if (!cmd) continue;
                if (const auto* n = std::get_if<net::TurnNeck>(&*cmd)) cycle.turn_neck_deg = n->moment_deg;
                std::visit([&](const auto& v) {
                    using T = std::decay_t<decltype(v)>;
                    if constexpr (std::is_same_v<T, physics::Dash> || std::is_same_v<T, physics::Turn> ||
                                  std::is_same_v<T, physics::Kick> || std::is_same_v<T, physics::Move> ||
                                  std::is_same_v<T, physics::Tackle> || std::is_same_v<T, physics::Catch>) {
                        if (!have_body) cycle.body = v;  // the first body command of a cycle wins
                        have_body = true;
                    }
                }, *cmd);
            }
            wm.onCommandsSent(cycle);
            continue;
        }
        auto msg = net::parseServerMessage(line);
        ASSERT_TRUE(msg) << line.substr(0, 80);
        if (auto* i = std::get_if<net::InitReply>(&*msg)) wm.onInit(*i, "TeamA", false);
        if (auto* s = std::get_if<net::ServerParamMsg>(&*msg)) wm.onServerParam(s->params);
        if (auto* p = std::get_if<net::PlayerTypeMsg>(&*msg)) wm.onPlayerType(p->type);
        if (auto* h = std::get_if<net::Hear>(&*msg)) wm.onHear(*h);
        if (auto* s = std::get_if<net::See>(&*msg)) wm.onSee(*s);
        if (auto* sb = std::get_if<net::SenseBody>(&*msg)) {
            if (sb->time > 300) break;
            sample();
            wm.onSenseBody(*sb);
            cycle = {};
            have_body = false;
        }
    }
    ASSERT_GT(pos_err.size(), 250u);
    auto median = [](std::vector<double> v) { std::sort(v.begin(), v.end()); return v[v.size() / 2]; };
    std::printf("v19 stream: self pos median %.3f m, body median %.2f deg, ball median %.3f m\n",
                median(pos_err), median(body_err), median(ball_err));
    // Bounds: flags quantised to ~0.5 % + 0.05 m give a few cm; the truth body is whole degrees.
    EXPECT_LT(median(pos_err), 0.08);
    EXPECT_LT(median(body_err), 1.0);
    // The ball is quantised to ~5 % of its distance (a few metres away here) and the trainer
    // moves it every 60 cycles.
    EXPECT_LT(median(ball_err), 0.3);
}

}  // namespace
