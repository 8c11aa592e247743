// SPDX-License-Identifier: MIT
#include "worldmodel/self_localizer.h"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <random>
#include <regex>

#include "net/protocol/parser.h"
#include "see_synth.h"

namespace {

using rc2d::geom::degToRad;
using rc2d::geom::normalizeRad;
using rc2d::geom::radToDeg;
using rc2d::geom::Vec2;
using rc2d::wm::Landmarks;
using rc2d::wm::PoseEstimate;
using rc2d::wm::SelfLocalizer;

// Poses all over the pitch, seen in normal view (120°) through the server's quantisation.
// The error bounds follow from the quantisation: directions are ±0.5°, flag distances
// ±0.5 % + 0.05 m, so with several flags the fit must be well inside 0.5 m and 1°.
TEST(SelfLocalizer, SyntheticPosesWithoutPrior) {
    std::mt19937 gen(7);
    std::uniform_real_distribution<double> ux(-50, 50), uy(-32, 32), ua(-180, 180);
    const Landmarks lm(false);
    const SelfLocalizer loc(lm);
    double sum = 0;
    int n = 0;
    for (int i = 0; i < 300; ++i) {
        const Vec2 pos{ux(gen), uy(gen)};
        const double head = degToRad(ua(gen));
        const auto see = rc2d::wm::test::synthSee(pos, head, 60.0);
        if (see.landmarks.size() < 3) continue;
        const auto est = loc.localize(see, std::nullopt);
        ASSERT_TRUE(est) << i;
        const double e = (est->pos - pos).norm();
        EXPECT_LT(e, 0.6) << "pose " << pos.x << "," << pos.y << " head " << radToDeg(head);
        EXPECT_LT(std::abs(radToDeg(normalizeRad(est->head_rad - head))), 1.0);
        EXPECT_GT(est->posVariance(), 0.0);
        sum += e;
        ++n;
    }
    ASSERT_GT(n, 200);
    EXPECT_LT(sum / n, 0.2);
}

TEST(SelfLocalizer, RightSideGivesTheMirroredOwnFramePose) {
    const Vec2 world{20.0, -10.0};
    const double head_world = degToRad(150.0);
    const auto see = rc2d::wm::test::synthSee(world, head_world, 60.0);
    const Landmarks lm(true);
    const auto est = SelfLocalizer(lm).localize(see, std::nullopt);
    ASSERT_TRUE(est);
    EXPECT_NEAR(est->pos.x, -20.0, 0.3);
    EXPECT_NEAR(est->pos.y, 10.0, 0.3);
    EXPECT_NEAR(radToDeg(normalizeRad(est->head_rad - (head_world + rc2d::geom::kPi))), 0.0, 1.0);
}

TEST(SelfLocalizer, NothingToGoOnGivesNoPose) {
    const Landmarks lm(false);
    EXPECT_FALSE(SelfLocalizer(lm).localize(rc2d::net::See{}, std::nullopt));
}

TEST(SelfLocalizer, APriorCarriesAOneFlagSee) {
    rc2d::net::See see;
    rc2d::net::SeenLandmark f;
    f.name = "f c";
    f.obs.dist = 10.0;
    f.obs.dir_deg = 0.0;
    see.landmarks.push_back(f);
    PoseEstimate prior;
    prior.pos = {-10.3, 0.2};
    prior.head_rad = 0.0;
    prior.cov = {0.25, 0, 0, 0, 0.25, 0, 0, 0, 1e-4};
    const auto est = SelfLocalizer(Landmarks(false)).localize(see, prior);
    ASSERT_TRUE(est);
    EXPECT_NEAR(est->pos.x, -10.0, 0.1);  // the flag's distance is far more precise
    EXPECT_NEAR(est->pos.y, 0.0, 0.15);
}


// A confident prediction the flags contradict (a move the server refused, a trainer placing
// the player elsewhere) must not be averaged in: the flags alone decide.
TEST(SelfLocalizer, APriorTheFlagsContradictIsDropped) {
    const Landmarks lm(false);
    const SelfLocalizer loc(lm);
    const Vec2 truth{0.0, 0.0};
    const auto see = rc2d::wm::test::synthSee(truth, degToRad(30.0), 60.0);
    PoseEstimate prior;
    prior.pos = {-22.0, -20.0};
    prior.head_rad = degToRad(30.0);
    prior.cov = {1e-4, 0, 0, 0, 1e-4, 0, 0, 0, 1e-6};
    const auto est = loc.localize(see, prior);
    ASSERT_TRUE(est);
    EXPECT_LT((est->pos - truth).norm(), 0.6);
    // A prior that agrees is still used (it pulls the estimate toward itself).
    prior.pos = truth + Vec2{0.05, 0.0};
    const auto with = loc.localize(see, prior);
    ASSERT_TRUE(with);
    EXPECT_LT((with->pos - prior.pos).norm(), 0.05);
}

}  // namespace
