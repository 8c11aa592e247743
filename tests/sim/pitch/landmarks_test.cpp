// SPDX-License-Identifier: MIT
#include "sim/pitch/landmarks.h"

#include <gtest/gtest.h>

#include "tests/sim/pitch/landmark_names.h"

namespace {

using rc2d::geom::Vec2;
using rc2d::wm::Landmarks;
using rc2d::wm::Line;
using rc2d::wm::worldLandmarkPosition;

void expectAt(const char* name, Vec2 want) {
    const auto p = worldLandmarkPosition(name);
    ASSERT_TRUE(p.has_value()) << name;
    EXPECT_DOUBLE_EQ(p->x, want.x) << name;
    EXPECT_DOUBLE_EQ(p->y, want.y) << name;
}

// Hand-checked against rcssserver-model.md §8.3 (positions of the default landmark file).
TEST(Landmarks, DefaultPositions) {
    expectAt("f c", {0, 0});
    expectAt("f c t", {0, -34});
    expectAt("f c b", {0, 34});
    expectAt("f l t", {-52.5, -34});
    expectAt("f r b", {52.5, 34});
    expectAt("g l", {-52.5, 0});
    expectAt("g r", {52.5, 0});
    expectAt("f g l t", {-52.5, -7.01});
    expectAt("f g r b", {52.5, 7.01});
    expectAt("f p l c", {-36, 0});
    expectAt("f p r t", {36, -20.16});
    expectAt("f t 0", {0, -39});
    expectAt("f t l 30", {-30, -39});
    expectAt("f b r 50", {50, 39});
    expectAt("f l 0", {-57.5, 0});
    expectAt("f r t 30", {57.5, -30});
    expectAt("f l b 10", {-57.5, 10});
}

TEST(Landmarks, EveryNameOfTheDefaultFileResolvesAndNothingElse) {
    const auto names = rc2d::wm::test::allLandmarkNames();
    EXPECT_EQ(names.size(), 55u);  // 53 flags and 2 goals
    for (const auto& n : names) EXPECT_TRUE(worldLandmarkPosition(n).has_value()) << n;
    for (const char* bad : {"F", "G", "f", "f x", "f t l 60", "f l t 40", "f g c t", "g c",
                            "f p l x", "f t l", "f c t t", "b", "f r t 15"})
        EXPECT_FALSE(worldLandmarkPosition(bad).has_value()) << bad;
}

TEST(Landmarks, RightSideMirrorsPositionsAndLines) {
    const Landmarks right(true);
    const auto p = right.position("f r t 30");
    ASSERT_TRUE(p);
    EXPECT_DOUBLE_EQ(p->x, -57.5);
    EXPECT_DOUBLE_EQ(p->y, 30.0);
    EXPECT_EQ(right.ownFrame(Line::Left), Line::Right);
    EXPECT_EQ(right.ownFrame(Line::Top), Line::Bottom);
    const Landmarks left(false);
    EXPECT_EQ(left.ownFrame(Line::Left), Line::Left);
    EXPECT_DOUBLE_EQ(left.position("g r")->x, 52.5);
}

}  // namespace
