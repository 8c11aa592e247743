// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <variant>

#include "team/delaunay.h"
#include "team/formation.h"

namespace rc2d::team {
namespace {

TEST(Delaunay, WeightsReproduceTheSamplePointsAndInterpolateLinearly) {
    const Delaunay d({{0, 0}, {10, 0}, {0, 10}, {10, 10}, {5, 4}});
    ASSERT_TRUE(d.valid());
    EXPECT_EQ(d.triangles().size(), 4u);  // the inner point splits the square into four
    // A linear function is reproduced exactly anywhere inside the hull.
    auto f = [](Vec2 p) { return 3.0 * p.x - 2.0 * p.y + 1.0; };
    for (Vec2 q : {Vec2{1, 1}, Vec2{5, 4}, Vec2{9.5, 0.2}, Vec2{2, 8}, Vec2{10, 10}}) {
        const auto w = d.weights(q);
        double s = 0.0, sw = 0.0;
        for (int k = 0; k < 3; ++k) {
            EXPECT_GE(w.weight[static_cast<size_t>(k)], 0.0);
            s += w.weight[static_cast<size_t>(k)] * f(d.points()[static_cast<size_t>(w.index[static_cast<size_t>(k)])]);
            sw += w.weight[static_cast<size_t>(k)];
        }
        EXPECT_NEAR(sw, 1.0, 1e-12);
        EXPECT_NEAR(s, f(q), 1e-9) << q.x << "," << q.y;
    }
    // Outside the hull: the nearest hull point, here (10, 5) on the right edge.
    const auto w = d.weights({20, 5});
    Vec2 p{};
    for (int k = 0; k < 3; ++k) {
        p += d.points()[static_cast<size_t>(w.index[static_cast<size_t>(k)])] * w.weight[static_cast<size_t>(k)];
    }
    EXPECT_NEAR(p.x, 10.0, 1e-9);
    EXPECT_NEAR(p.y, 5.0, 1e-9);
    // Collinear or duplicate points cannot be triangulated.
    EXPECT_FALSE(Delaunay({{0, 0}, {1, 1}, {2, 2}}).valid());
    EXPECT_FALSE(Delaunay({{0, 0}, {1, 0}, {0, 1}, {1, 0}}).valid());
}

TEST(Formation, TheShippedFileIsTheBuiltInDefault) {
    auto loaded = Formation::load(std::string(RC2D_SOURCE_DIR) + "/config/formation.toml");
    ASSERT_TRUE(loaded) << loaded.message();
    const Formation& f = *loaded;
    const Formation& d = Formation::defaultFormation();
    EXPECT_EQ(f.samples().size(), d.samples().size());
    for (int u = 1; u <= 11; ++u) {
        for (Vec2 ball : {Vec2{0, 0}, Vec2{40, 20}, Vec2{-45, -30}, Vec2{7, -3}}) {
            EXPECT_EQ(f.position(u, ball), d.position(u, ball)) << "unum " << u;
        }
        EXPECT_EQ(f.kickoffPosition(u), d.kickoffPosition(u));
        EXPECT_EQ(f.role(u).kind, d.role(u).kind);
    }
}

TEST(Formation, TheBackFourClosesUpOnTheBallsLineToGoalNearOurGoal) {
    // With the ball 20-30 m from our goal (defence set), every one of the back four stands
    // within 10 m (sideways) of the line from the ball to our goal centre, at his own depth.
    const Formation& f = Formation::defaultFormation();
    for (const Vec2 ball : {Vec2{-42.0, 0.0}, Vec2{-36.0, 10.0}, Vec2{-30.0, -12.0}, Vec2{-33.0, 4.0}}) {
        for (int u = 2; u <= 5; ++u) {
            const Vec2 p = f.position(u, ball, Situation::Defence);
            const double line_y = ball.y * (p.x + 52.5) / (ball.x + 52.5);
            EXPECT_LE(std::abs(p.y - line_y), 10.0)
                << "unum " << u << " at (" << p.x << "," << p.y << ") for ball (" << ball.x << "," << ball.y << ")";
        }
    }
}

TEST(Formation, SamplesAreReproducedAndMirrored) {
    const Formation& f = Formation::defaultFormation();
    ASSERT_FALSE(f.samples().empty());
    for (const auto& s : f.samples()) {
        const auto p = f.positions(s.ball);
        for (size_t i = 0; i < 11; ++i) {
            EXPECT_NEAR(p[i].x, s.slots[i].x, 1e-9);
            EXPECT_NEAR(p[i].y, s.slots[i].y, 1e-9);
        }
    }
    // The mirror image of a ball position gives the mirrored slots of the paired roles.
    for (Vec2 ball : {Vec2{-20, 13}, Vec2{33, 5}, Vec2{-48, 27}}) {
        const auto a = f.positions(ball);
        const auto b = f.positions({ball.x, -ball.y});
        for (int u = 1; u <= 11; ++u) {
            const int pair = f.role(u).pair;
            EXPECT_NEAR(a[static_cast<size_t>(u - 1)].x, b[static_cast<size_t>(pair - 1)].x, 1e-9);
            EXPECT_NEAR(a[static_cast<size_t>(u - 1)].y, -b[static_cast<size_t>(pair - 1)].y, 1e-9);
        }
    }
}

TEST(Formation, TheBackLineDropsWithTheBallAndShiftsToItsSide) {
    const Formation& f = Formation::defaultFormation();
    // Centre backs (3, 4) stay between the ball and our goal and retreat as it comes closer.
    double last_x = 100.0;
    for (double bx : {40.0, 10.0, -10.0, -30.0, -45.0}) {
        const Vec2 cb = f.position(3, {bx, 0.0});
        EXPECT_LT(cb.x, bx) << bx;
        EXPECT_LT(cb.x, last_x);
        last_x = cb.x;
    }
    // A ball on the right wing pulls the whole back line to the right.
    for (int u = 2; u <= 5; ++u) EXPECT_GT(f.position(u, {-20, 25}).y, f.position(u, {-20, 0}).y);
    for (int u = 1; u <= 11; ++u) EXPECT_LT(f.kickoffPosition(u).x, 0.0);
    EXPECT_EQ(f.role(1).kind, RoleKind::Goalie);
}

TEST(Formation, OurBallSpreadsTheTeamAndPushesItUp) {
    const Formation& f = Formation::defaultFormation();
    ASSERT_FALSE(f.samples(Situation::Attack).empty());
    for (Vec2 ball : {Vec2{-30, 0}, Vec2{0, 10}, Vec2{25, -15}}) {
        const auto d = f.positions(ball, Situation::Defence);
        const auto a = f.positions(ball, Situation::Attack);
        // Forwards further up, full backs wider when we have the ball.
        for (int u : {9, 10, 11}) EXPECT_GT(a[static_cast<size_t>(u - 1)].x, d[static_cast<size_t>(u - 1)].x);
        EXPECT_GT(std::abs(a[4].y - a[1].y), std::abs(d[4].y - d[1].y));
    }
}

TEST(Formation, BadFilesGiveAnError) {
    auto r = Formation::fromToml("name = \"x\"\n[[role]]\nkind = \"goalie\"\n");
    ASSERT_FALSE(r);
    EXPECT_NE(r.message().find("11"), std::string::npos);
    auto bad = Formation::fromToml("name = [");
    ASSERT_FALSE(bad);
    EXPECT_NE(bad.message().find("line"), std::string::npos);
    auto missing = Formation::load("/nonexistent/formation.toml");
    ASSERT_FALSE(missing);
    EXPECT_NE(missing.message().find("/nonexistent/formation.toml"), std::string::npos);
}

}  // namespace
}  // namespace rc2d::team
