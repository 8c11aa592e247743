// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <variant>

#include "team/formation.h"

namespace rc2d::team {
namespace {

TEST(Formation, ConfigFileMatchesTheBuiltInDefault) {
    auto loaded = Formation::load(std::string(RC2D_SOURCE_DIR) + "/config/formation.toml");
    ASSERT_TRUE(std::holds_alternative<Formation>(loaded)) << std::get<std::string>(loaded);
    const Formation& f = std::get<Formation>(loaded);
    const Formation d = Formation::defaultFormation();
    for (int u = 1; u <= 11; ++u) {
        for (Vec2 ball : {Vec2{0, 0}, Vec2{40, 20}, Vec2{-45, -30}}) {
            EXPECT_EQ(f.position(u, ball), d.position(u, ball)) << "unum " << u;
        }
        EXPECT_EQ(f.kickoffPosition(u), d.kickoffPosition(u));
        EXPECT_EQ(f.role(u).kind, d.role(u).kind);
    }
}

TEST(Formation, PositionFollowsTheBallAndIsClamped) {
    const Formation f = Formation::defaultFormation();
    // Unum 3: home (-27,-6), attraction (0.5,0.2), x in [-48, 5].
    EXPECT_EQ(f.position(3, {0, 0}), (Vec2{-27, -6}));
    EXPECT_EQ(f.position(3, {20, 10}), (Vec2{-17, -4}));
    EXPECT_EQ(f.position(3, {-52, 0}).x, -48.0);
    EXPECT_EQ(f.position(3, {52, 0}).x, -1.0);
    // Every kick-off position is in our half.
    for (int u = 1; u <= 11; ++u) EXPECT_LT(f.kickoffPosition(u).x, 0.0);
    EXPECT_EQ(f.role(1).kind, RoleKind::Goalie);
}

TEST(Formation, BadFilesGiveAnError) {
    auto r = Formation::fromToml("name = \"x\"\n[[role]]\nkind = \"goalie\"\n");
    ASSERT_TRUE(std::holds_alternative<std::string>(r));
    EXPECT_NE(std::get<std::string>(r).find("11"), std::string::npos);
    auto bad = Formation::fromToml("name = [");
    ASSERT_TRUE(std::holds_alternative<std::string>(bad));
    EXPECT_NE(std::get<std::string>(bad).find("line"), std::string::npos);
    auto missing = Formation::load("/nonexistent/formation.toml");
    ASSERT_TRUE(std::holds_alternative<std::string>(missing));
}

}  // namespace
}  // namespace rc2d::team
