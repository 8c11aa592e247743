// SPDX-License-Identifier: MIT
// deriveType checked against the real server: its own type-acceptance rule on the 18 captured
// player_type lines, and the kickable area and top speed seen in the noise-free physics trace.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "sim/params/param_io.h"
#include "sim/params/player_type.h"

namespace rc2d::params {
namespace {

struct Handshake {
    ServerParams sp;
    std::map<int, PlayerType> types;
};

Handshake loadHandshake(const std::string& rel) {
    Handshake h;
    std::ifstream in(std::filesystem::path(RC2D_TEST_DATA_DIR) / rel);
    std::string line;
    while (std::getline(in, line)) {
        if (line.rfind("(server_param ", 0) == 0) {
            EXPECT_TRUE(parseServerParamMessage(line, h.sp).ok());
        } else if (line.rfind("(player_type ", 0) == 0) {
            PlayerType t;
            EXPECT_TRUE(parsePlayerTypeMessage(line, t).ok());
            h.types[t.id] = t;
        }
    }
    return h;
}

TEST(DerivedTypeReal, EveryCapturedTypePassesTheServersAcceptanceRule) {
    const auto h = loadHandshake("handshake/player_v19.txt");
    ASSERT_EQ(h.types.size(), 18u);
    for (const auto& [id, t] : h.types) {
        const auto d = deriveType(h.sp, t);
        // Printed with 6 significant digits: allow 1e-5 relative slack on the inputs.
        const double slack = 3e-5 * d.speed_max_reached;
        EXPECT_GT(d.speed_max_reached, h.sp.player_speed_max_min - slack) << "type " << id;
        EXPECT_LT(d.speed_max_reached, t.player_speed_max + slack) << "type " << id;
        EXPECT_LE(d.real_speed_max, t.player_speed_max);
        // Generation rules of HeteroPlayer (one delta drives each pair of fields).
        EXPECT_NEAR(t.stamina_inc_max - 45.0, -6000.0 * (t.dash_power_rate - 0.006), 2e-3)
            << id;
        EXPECT_NEAR(t.inertia_moment - 5.0, 25.0 * (t.player_decay - 0.4), 1e-4) << id;
        EXPECT_NEAR(t.kick_rand - 0.1, t.kickable_margin - 0.7, 1e-5) << id;
        EXPECT_NEAR(t.effort_max - t.effort_min, 0.4, 1e-5) << id;
        EXPECT_NEAR(d.kickable_area, t.player_size + t.kickable_margin + 0.085, 1e-12);
        EXPECT_NEAR(d.catchable_area_l_max, 1.2 * t.catchable_area_l_stretch, 1e-12);
    }
}

std::vector<nlohmann::json> traceRecords(const std::string& rel) {
    std::vector<nlohmann::json> out;
    std::ifstream in(std::filesystem::path(RC2D_TEST_DATA_DIR) / rel);
    std::string line;
    while (std::getline(in, line))
        if (!line.empty()) out.push_back(nlohmann::json::parse(line));
    return out;
}

TEST(DerivedTypeReal, KickableAreaDecidesWhetherTheServerKicked) {
    const auto h = loadHandshake("physics/noisefree_player_handshake.txt");
    int kicked = 0, not_kicked = 0;
    for (const auto& r : traceRecords("physics/noisefree.jsonl")) {
        if (r["scenario"] != "kick") continue;
        const auto& b = r["before"]["ball"];
        const auto& p = r["before"]["player"];
        if (b["vx"].get<double>() != 0.0 || b["vy"].get<double>() != 0.0) continue;
        const double dist = std::hypot(b["x"].get<double>() - p["x"].get<double>(),
                                       b["y"].get<double>() - p["y"].get<double>());
        const auto& a = r["after"]["ball"];
        const bool moved = a["vx"].get<double>() != 0.0 || a["vy"].get<double>() != 0.0;
        const auto d = deriveType(h.sp, h.types.at(p["type"].get<int>()));
        EXPECT_EQ(moved, dist <= d.kickable_area)
            << "type " << p["type"] << " dist " << dist << " area " << d.kickable_area;
        (moved ? kicked : not_kicked)++;
    }
    EXPECT_GT(kicked, 50);
    EXPECT_GT(not_kicked, 10);
}

TEST(DerivedTypeReal, RealSpeedMaxIsTheSteadyDashStepOfTheServer) {
    const auto h = loadHandshake("physics/noisefree_player_handshake.txt");
    int checked = 0;
    for (const auto& r : traceRecords("physics/noisefree.jsonl")) {
        // Cycles 25-34 of the first forward run: long past the acceleration phase.
        if (r["scenario"] != "stamina" || r["step"] < 25 || r["step"] > 34) continue;
        const auto& b = r["before"]["player"];
        const auto& a = r["after"]["player"];
        const double step = std::hypot(a["x"].get<double>() - b["x"].get<double>(),
                                       a["y"].get<double>() - b["y"].get<double>());
        const auto d = deriveType(h.sp, h.types.at(b["type"].get<int>()));
        // Positions print with 6 significant digits (1e-4 m here): two of them per step.
        EXPECT_NEAR(step, d.real_speed_max, 2.5e-4) << "type " << b["type"];
        ++checked;
    }
    EXPECT_EQ(checked, 20);
}

}  // namespace
}  // namespace rc2d::params
