// SPDX-License-Identifier: MIT
#include "worldmodel/ball_filter.h"

#include <gtest/gtest.h>

#include <random>

namespace {

using rc2d::wm::BallFilter;
using rc2d::wm::Cov2;
using rc2d::geom::Vec2;

TEST(Cov2, FromRadialRotatesTheAxes) {
    const Cov2 c = Cov2::fromRadial(rc2d::geom::kPi / 2, 4.0, 1.0);  // radial along +y
    EXPECT_NEAR(c.xx, 1.0, 1e-12);
    EXPECT_NEAR(c.yy, 4.0, 1e-12);
    EXPECT_NEAR(c.xy, 0.0, 1e-12);
}

// A ball rolling with the server's motion model and noise, measured with 5 % distance-like
// noise: the filter must beat the raw measurements and learn the velocity from positions only.
TEST(BallFilter, BeatsRawPositionsAndLearnsVelocity) {
    std::mt19937 gen(3);
    std::normal_distribution<double> n01(0.0, 1.0);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    const double decay = 0.94, rand = 0.05, sigma = 0.3;
    Vec2 pos{0, 0}, vel{2.0, 0.5};
    BallFilter f;
    double raw_err = 0, filt_err = 0;
    int n = 0;
    for (int t = 0; t < 40; ++t) {
        // MPObject::_inc: v += noise; pos += v; v *= decay.
        const double r = u01(gen) * rand * vel.norm();
        const double a = u01(gen) * 2 * rc2d::geom::kPi;
        const Vec2 v = vel + Vec2::polar(r, a);
        pos += v;
        vel = v * decay;
        if (f.known()) f.predict(f.pos() + f.vel(), f.vel() * decay, decay, rand, 0.0);
        const Vec2 z = pos + Vec2{sigma * n01(gen), sigma * n01(gen)};
        f.updatePosition(z, Cov2{sigma * sigma, 0.0, sigma * sigma});
        if (t >= 10) {
            raw_err += (z - pos).norm();
            filt_err += (f.pos() - pos).norm();
            ++n;
        }
    }
    EXPECT_LT(filt_err / n, 0.7 * raw_err / n);
    EXPECT_LT((f.vel() - vel).norm(), 0.15);
}

TEST(BallFilter, AnImplausibleMeasurementRestartsTheFilter) {
    BallFilter f;
    f.reset({0, 0}, Cov2{0.01, 0, 0.01}, {0, 0}, Cov2{0.001, 0, 0.001});
    EXPECT_TRUE(f.updatePosition({0.05, 0.0}, Cov2{0.01, 0, 0.01}));
    EXPECT_FALSE(f.updatePosition({10.0, 5.0}, Cov2{0.01, 0, 0.01}));  // someone kicked it
    EXPECT_NEAR(f.pos().x, 10.0, 1e-12);
    EXPECT_NEAR(f.pos().y, 5.0, 1e-12);
    EXPECT_NEAR(f.posCov().xx, 0.01, 1e-12);
}

TEST(BallFilter, VelocityMeasurementIsFused) {
    BallFilter f;
    f.reset({0, 0}, Cov2{0.01, 0, 0.01}, {0, 0}, Cov2{0.04, 0, 0.04});
    EXPECT_TRUE(f.updateVelocity({0.3, 0.0}, Cov2{0.04, 0, 0.04}));
    EXPECT_NEAR(f.vel().x, 0.15, 1e-9);  // equal variances: halfway
    EXPECT_LT(f.velCov().xx, 0.04);
}

}  // namespace
