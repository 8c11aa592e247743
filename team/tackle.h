// SPDX-License-Identifier: MIT
#pragma once

#include <optional>

#include "team/kick_planner.h"
#include "team/team_view.h"
#include "sim/physics/model.h"

namespace rc2d::team {

/// A tackle worth trying: its direction and what it should do to the ball.
struct TackleChoice {
    double dir_deg = 0.0;      ///< (tackle dir_deg), relative to the body
    double probability = 0.0;  ///< chance that the server accepts it (1 - fail probability)
    Vec2 ball_vel;             ///< m/cycle, the ball's velocity right after it (noise-free)
    bool theirs_next = false;  ///< an opponent has the tackled ball within reach the cycle after
};

/// Player::tackle's success chance for a ball at `ball` (m): 1 - ((|x|/tackle_dist)^e +
/// (|y|/tackle_width)^e) in the body frame, tackle_back_dist behind; 0 where it always fails.
/// Never the intentional foul (its higher chance comes with cards).
double tackleProbability(const physics::Model& model, const SelfView& self, Vec2 ball);

/// Noise-free ball acceleration (m/cycle^2) of (tackle dir_deg) (v12+ tackle model).
Vec2 tackleAccel(const physics::Model& model, const SelfView& self, Vec2 ball, double dir_deg);

/// True when the referee could call a charge on a tackle now (FoulRef / Referee::checkFoul):
/// an opponent with the ball in his kickable area stands between us and the ball, nearer than
/// it and within the sum of the two bodies of the line to it, with his body facing away from us.
bool tackleRisksFoul(const physics::Model& model, const TeamView& own);

/// Whether to tackle this cycle (own frame): the chance is at least `min_probability`, the
/// ball is lost otherwise (an opponent can kick it or reaches it clearly first, or it rolls into
/// our goal) and no charge can be called, unless `accept_foul_risk` (near our goal a charge,
/// called only if the dribbler dashed and then with foul_detect_probability, costs a free kick;
/// the dribbler left alone shoots). The direction is the one whose loose ball scores best by
/// KickPlanner::loosePathScore (a teammate gets it first, else they need longest), never into
/// the front of our goal. nullopt when not worth it.
std::optional<TackleChoice> chooseTackle(const physics::Model& model, const KickPlanner& planner,
                                         const TeamView& own, double min_probability,
                                         bool ball_lost, bool accept_foul_risk = false);

}  // namespace rc2d::team
