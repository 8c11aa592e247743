// SPDX-License-Identifier: MIT
// Landmark positions checked against the real server: distances A1 saw to every flag, goal and
// line versus A1's true position from the trainer's see_global of the same cycle.
#include "net/protocol/landmarks.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <regex>
#include <set>

#include "net/protocol/parser.h"
#include "transcripts.h"

namespace rc2d::net {
namespace {

TEST(Landmarks, TableHas53FlagsAnd2Goals) {
    std::set<std::string_view> names;
    for (const auto& m : allLandmarks()) names.insert(m.name);
    EXPECT_EQ(names.size(), 55u);
    EXPECT_EQ(*landmarkPosition("f t l 30"), geom::Vec2(-30, -39));
    EXPECT_EQ(*landmarkPosition("f r b 20"), geom::Vec2(57.5, 20));
    EXPECT_EQ(*landmarkPosition("f g l b"), geom::Vec2(-52.5, 7.01));
    EXPECT_EQ(*landmarkPosition("f p r t"), geom::Vec2(36, -20.16));
    EXPECT_FALSE(landmarkPosition("F").has_value());
    EXPECT_EQ(*lineCoordinate('b'), 34.0);
}

TEST(Landmarks, SeenDistancesMatchTheTruePositionsInTheV19Stream) {
    // A1's true position per cycle (last see_global line of each cycle).
    std::map<int, geom::Vec2> truth;
    const std::regex re(R"(^\(see_global (\d+) .*\(\(p "TeamA" 1\) ([-0-9.e]+) ([-0-9.e]+) )");
    for (const auto& l : testing::readLines("stream/v19_trainer_see_global.txt")) {
        std::smatch m;
        if (std::regex_search(l, m, re))
            truth[std::stoi(m[1])] = {std::stod(m[2]), std::stod(m[3])};
    }
    int checked = 0, lines_checked = 0;
    for (const auto& l : testing::readLines("stream/v19_recv.txt")) {
        if (l.rfind("(see ", 0) != 0) continue;
        const auto r = parseServerMessage(l);
        ASSERT_TRUE(r.ok());
        const auto& s = std::get<See>(*r);
        // Cycle 0 has sees from before the move; from 339 on, distances are Gaussian.
        if (s.time == 0 || s.time >= 339 || !truth.count(s.time)) continue;
        const geom::Vec2 self = truth[s.time];
        for (const auto& lm : s.landmarks) {
            if (lm.close || !lm.obs.dist) continue;
            const auto pos = landmarkPosition(lm.name);
            ASSERT_TRUE(pos.has_value()) << lm.name;
            const double d = (*pos - self).norm();
            // Q(exp(Q(ln d, 0.01)), 0.1): at most 0.5 % plus 0.05 m, plus 6-digit truth.
            EXPECT_NEAR(*lm.obs.dist, d, 0.0051 * d + 0.051) << lm.name << " at " << s.time;
            ++checked;
        }
        for (const auto& line : s.lines) {
            // The reported distance is along the head ray, so it is at least the perpendicular.
            const double c = *lineCoordinate(line.which);
            const double perp = (line.which == 'l' || line.which == 'r') ? std::fabs(c - self.x)
                                                                         : std::fabs(c - self.y);
            EXPECT_GE(*line.obs.dist, perp * 0.994 - 0.06) << line.which << " at " << s.time;
            ++lines_checked;
        }
    }
    EXPECT_GT(checked, 2000);
    EXPECT_GT(lines_checked, 100);
}

}  // namespace
}  // namespace rc2d::net
