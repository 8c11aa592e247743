// SPDX-License-Identifier: MIT
#include "team/support.h"

#include <algorithm>
#include <cmath>

#include "sim/pitch/dimensions.h"

namespace rc2d::team {
namespace {

// While a pass rolls (about 2 m/cycle at first, slower later) an opponent beside its path covers
// about half as much ground as the ball (1 m/cycle against 2): this many m per m of the path.
constexpr double kLaneWidening = 0.45;
// The kickable area and a reaching leg: a lane narrower than this at the start is no lane.
constexpr double kLaneBase = 1.5;

}  // namespace

double passLaneMargin(const TeamView& own, Vec2 ball, Vec2 p) {
    const Vec2 d = p - ball;
    const double len = d.norm();
    double margin = 10.0;
    for (const auto& op : own.opponents) {
        const Vec2 r = op.pos - ball;
        double along = len > 1e-9 ? r.dot(d) / len : 0.0;
        along = std::clamp(along, 0.0, len);
        const Vec2 closest = ball + (len > 1e-9 ? d * (along / len) : Vec2{});
        const double off = (op.pos - closest).norm();
        // Seen long ago, he has moved: count it as width he might have covered.
        const double slack = 0.3 * std::min(op.age, 10);
        margin = std::min(margin, off - kLaneBase - kLaneWidening * along - slack);
    }
    return margin;
}

Vec2 supportSpot(const TeamView& own, Vec2 slot, Vec2 ball, double offside_x,
                 std::optional<Vec2> previous, const SupportOptions& o) {
    const double max_x = offside_x - o.offside_margin;
    const int n = static_cast<int>(std::floor(o.radius / o.step + 1e-9));
    Vec2 best = slot;
    double best_score = -1e18;
    for (int i = -n; i <= n; ++i) {
        for (int j = -n; j <= n; ++j) {
            const Vec2 p = slot + Vec2{i * o.step, j * o.step};
            const double moved = (p - slot).norm();
            if (moved > o.radius + 1e-9) continue;
            if (std::abs(p.x) > pitch::kHalfLength - 2.0 || std::abs(p.y) > pitch::kHalfWidth - 2.0) continue;
            if (p.x > max_x && p.x > slot.x) continue;  // never run into an offside position
            const double pass = (p - ball).norm();
            double open = 10.0;
            for (const auto& op : own.opponents) open = std::min(open, (op.pos - p).norm());
            double score = std::min(passLaneMargin(own, ball, p), 4.0) + 0.4 * std::min(open, 8.0) +
                           0.08 * p.x - 0.25 * moved;
            if (pass < o.min_pass) score -= (o.min_pass - pass);
            if (pass > o.max_pass) score -= 0.5 * (pass - o.max_pass);
            if (p.x > max_x) score -= 5.0;  // the slot itself was offside: only if nothing else
            if (previous && (p - *previous).norm() < 0.5 * o.step) score += 0.6;
            if (score > best_score) {
                best_score = score;
                best = p;
            }
        }
    }
    return best;
}

}  // namespace rc2d::team
