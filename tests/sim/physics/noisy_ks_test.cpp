// SPDX-License-Identifier: MIT
// Noisy trace (default noise): the server's random stream cannot be reproduced (its seed is
// time(0)), so the test compares distributions. For every record the residual is the recorded
// `after` minus the noise-free model prediction from the same `before`. The model's residuals
// come from stepping the noisy model (seeded Rng, several draws per record, rounded to 6
// significant digits like the server's print) from the same `before` states. A two-sample
// Kolmogorov-Smirnov test per quantity must not reject at p < 1e-3; as a check of the test's
// power, the same test must reject a model whose movement and turn noise is twice too large.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "sim/physics/formulas.h"
#include "sim/trace/replay.h"

namespace rc2d::trace {
namespace {

const std::string kPath = std::string(RC2D_TEST_DATA_DIR) + "/physics/noisy.jsonl";

enum Q { BallX, BallY, BallVx, BallVy, PlayerX, PlayerY, PlayerVx, PlayerVy, Body, kQ };
const char* kQName[kQ] = {"ball_x", "ball_y", "ball_vx", "ball_vy", "player_x",
                          "player_y", "player_vx", "player_vy", "body_deg"};

// The server prints with the default ostream precision: 6 significant digits.
double print6(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%g", v);
    return std::strtod(buf, nullptr);
}

double wrapDeg(double d) {
    while (d > 180.0) d -= 360.0;
    while (d < -180.0) d += 360.0;
    return d;
}

struct Sample {
    double v[kQ];
};

Sample observed(const Snapshot& s) {
    return {{s.ball.x, s.ball.y, s.ball.vx, s.ball.vy, s.player.x, s.player.y, s.player.vx, s.player.vy,
             s.player.body_deg}};
}

Sample simulated(const PreparedStep& s, bool round) {
    auto r = [&](double x) { return round ? print6(x) : x; };
    return {{r(s.ball.pos.x), r(s.ball.pos.y), r(s.ball.vel.x), r(s.ball.vel.y), r(s.player.pos.x),
             r(s.player.pos.y), r(s.player.vel.x), r(s.player.vel.y), r(s.player.body_rad * physics::kRad2Deg)}};
}

PreparedStep stepFrom(const physics::Model& model, PreparedStep s, const Record& r, physics::Rng& rng) {
    physics::step(model, s.ball, std::span<physics::PlayerState>(&s.player, 1),
                  std::span<const physics::PlayerCommands>(&r.commands, 1), rng, s.input);
    return s;
}

// Two-sample Kolmogorov-Smirnov: statistic D and the asymptotic p-value.
std::pair<double, double> ks(std::vector<double> a, std::vector<double> b) {
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    std::size_t i = 0, j = 0;
    double d = 0.0;
    const double na = static_cast<double>(a.size()), nb = static_cast<double>(b.size());
    while (i < a.size() && j < b.size()) {
        const double x = std::min(a[i], b[j]);
        while (i < a.size() && a[i] <= x) ++i;
        while (j < b.size() && b[j] <= x) ++j;
        d = std::max(d, std::fabs(static_cast<double>(i) / na - static_cast<double>(j) / nb));
    }
    const double en = std::sqrt(na * nb / (na + nb));
    const double lambda = (en + 0.12 + 0.11 / en) * d;
    double p = 0.0;
    for (int k = 1; k <= 100; ++k) {
        p += 2.0 * ((k % 2) ? 1.0 : -1.0) * std::exp(-2.0 * k * k * lambda * lambda);
    }
    return {d, std::clamp(p, 0.0, 1.0)};
}

struct KsResult {
    int n[kQ];
    double d[kQ];
    double p[kQ];
};

KsResult compare(const Trace& t, const physics::Model& server_model, const physics::Model& test_model,
                 int draws) {
    const physics::Model clean = server_model.noiseFree();
    Replayer prep(clean, t.referees, 1);
    physics::Rng rng(20261212);
    physics::Rng unused(0);
    std::vector<double> srv[kQ], sim[kQ];
    for (const auto& r : t.records) {
        const PreparedStep before = prep.prepare(r);
        prep.predict(r);  // advances the carried state exactly like a replay
        const PreparedStep nf = stepFrom(clean, before, r, unused);
        const Sample base = simulated(nf, false);
        // Residuals are divided by the size the noise scales with, so records of different
        // speeds pool into one distribution: the speed the noise acted on (noise-free
        // post-decay speed / decay) for motion, the noise-free turn for the body. Records
        // where that is zero carry no noise for the quantity and are left out.
        const double decay_p = server_model.types[static_cast<std::size_t>(nf.player.type_index)].player_decay;
        double scale[kQ];
        const double sb = nf.ball.vel.norm() / server_model.server.ball_decay;
        const double sp = nf.player.vel.norm() / decay_p;
        const double st = std::fabs(wrapDeg((nf.player.body_rad - before.player.body_rad) * physics::kRad2Deg));
        for (int q = BallX; q <= BallVy; ++q) scale[q] = sb;
        for (int q = PlayerX; q <= PlayerVy; ++q) scale[q] = sp;
        scale[Body] = st;
        const Sample got = observed(r.after);
        for (int q = 0; q < kQ; ++q) {
            if (scale[q] < 1e-6) continue;
            double res = got.v[q] - base.v[q];
            if (q == Body) res = wrapDeg(res);
            srv[q].push_back(res / scale[q]);
        }
        for (int k = 0; k < draws; ++k) {
            const Sample s = simulated(stepFrom(test_model, before, r, rng), true);
            for (int q = 0; q < kQ; ++q) {
                if (scale[q] < 1e-6) continue;
                double res = s.v[q] - base.v[q];
                if (q == Body) res = wrapDeg(res);
                sim[q].push_back(res / scale[q]);
            }
        }
    }
    KsResult out{};
    for (int q = 0; q < kQ; ++q) {
        out.n[q] = static_cast<int>(srv[q].size());
        std::tie(out.d[q], out.p[q]) = ks(srv[q], sim[q]);
    }
    return out;
}

physics::Model noisyModel() {
    auto hs = loadHandshake(handshakePathFor(kPath));
    EXPECT_TRUE(hs.ok());
    const auto& h = *hs;
    // The noisy run used the default noise: ball_rand 0.05, player_rand 0.1, kick_rand 0.1.
    EXPECT_DOUBLE_EQ(h.server.ball_rand, 0.05);
    EXPECT_DOUBLE_EQ(h.server.player_rand, 0.1);
    return physics::Model::withTypes(h.server, h.types);
}

Trace loadNoisy() {
    auto t = loadTrace(kPath);
    EXPECT_TRUE(t.ok());
    return *t;
}

TEST(NoisyPhysics, OneStepResidualsFollowTheServersDistribution) {
    const Trace t = loadNoisy();
    ASSERT_EQ(t.records.size(), 730u);
    const physics::Model model = noisyModel();
    const KsResult r = compare(t, model, model, 5);
    for (int q = 0; q < kQ; ++q) {
        std::printf("%-10s n %d D %.4f p %.4f\n", kQName[q], r.n[q], r.d[q], r.p[q]);
        EXPECT_GE(r.n[q], 60) << kQName[q];
        EXPECT_GT(r.p[q], 1e-3) << kQName[q] << " residuals differ from the server's (D " << r.d[q] << ")";
    }
}

TEST(NoisyPhysics, KsTestRejectsTwiceTheNoise) {
    const Trace t = loadNoisy();
    const physics::Model model = noisyModel();
    params::ServerParams loud = model.server;
    loud.ball_rand *= 2.0;
    loud.player_rand *= 2.0;
    const physics::Model wrong = physics::Model::withTypes(loud, model.types);
    const KsResult r = compare(t, model, wrong, 5);
    // Ball movement noise, player movement noise and turn noise must all be caught.
    for (int q : {BallVx, BallVy, PlayerVx, PlayerVy, Body}) {
        std::printf("wrong %-10s D %.4f p %.3g\n", kQName[q], r.d[q], r.p[q]);
        EXPECT_LT(r.p[q], 1e-3) << kQName[q];
    }
}

}  // namespace
}  // namespace rc2d::trace
