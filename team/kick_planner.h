// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <vector>

#include "team/reach_model.h"
#include "team/team_view.h"
#include "sim/physics/command.h"
#include "sim/pitch/dimensions.h"

namespace rc2d::team {

/// What the player does with a kickable ball.
enum class KickKind { Shoot, Pass, Dribble, Hold, Clear };

/// One evaluated kick: where the ball should go and the command that sends it there.
struct KickPlan {
    KickKind kind = KickKind::Clear;
    Vec2 target;               ///< m, own frame (receive point, goal point, dribble point)
    double first_speed = 0.0;  ///< m/cycle, ball speed right after the kick
    int receiver = 0;          ///< unum for passes, 0 otherwise
    int margin = 0;            ///< cycles the nearest opponent is later than us (big = safe)
    double score = 0.0;        ///< higher is better, comparable within one kind
    bool prepare = false;      ///< command only readies the ball for the kick next cycle
    physics::Kick command;
};

/// Options of the kick evaluation (defaults are what the team plays with).
struct KickOptions {
    double goal_x = pitch::kHalfLength;          ///< m, the goal line we attack (own frame; -52.5 in some
                                   ///< penalty shoot-outs)
    double opponent_extra_radius = 1.0;  ///< m added to opponents' reach: belief errors and
                                         ///< their unknown velocities
    int pass_safety_cycles = 2;    ///< receiver must be this many cycles before opponents
    double offside_x = pitch::kHalfLength;       ///< m, receivers beyond this are offside (own frame)
    bool allow_shoot = true;       ///< false in indirect free kicks
    bool allow_dribble = true;     ///< false in set plays: the taker may not touch it again
    bool ball_must_leave_penalty_area = false;  ///< goal kicks
    double close_shot_dist = 18.0;  ///< m from the goal centre: shoot if only the goalie can
                                    ///< reach the shot
    bool allow_hold = true;        ///< false once the player has held the ball long enough
};

/// Kick maths and the evaluation of shots, passes and dribbles over an own-frame TeamView.
/// Pure and deterministic; it predicts every player with the cheap ReachModel.
class KickPlanner {
public:
    explicit KickPlanner(const ReachModel& reach) : reach_(&reach) {}

    /// The kick acceleration per power unit for this self/ball geometry (Player::kick:
    /// kick_power_rate * (1 - 0.25 dir_diff/pi - 0.25 dist_ball/kickable_margin)).
    double kickRate(const SelfView& self, const BallView& ball) const;
    /// The largest ball speed (m/cycle) one kick can give in direction dir_rad, capped at
    /// ball_speed_max; 0 when the current ball velocity cannot be overcome.
    double maxSpeedTowards(const SelfView& self, const BallView& ball, double dir_rad) const;
    /// The kick that makes the ball's next velocity `desired_vel`, if reachable in one kick.
    std::optional<physics::Kick> kickFor(const SelfView& self, const BallView& ball,
                                         Vec2 desired_vel) const;

    /// The best shot on goal that no opponent can intercept, if any.
    std::optional<KickPlan> bestShot(const TeamView& v, const KickOptions& o) const;
    /// The best safe pass to a teammate, if any.
    std::optional<KickPlan> bestPass(const TeamView& v, const KickOptions& o) const;
    /// The best dribble kick (a short kick ahead that we reach first), if any.
    std::optional<KickPlan> bestDribble(const TeamView& v, const KickOptions& o) const;
    /// Keep the ball: a soft kick that leaves it next cycle inside our kickable area and out of
    /// every opponent's reach of the next cycle (a dash plus his kickable area, or a tackle),
    /// on the side away from them; nullopt when no spot is safe or an opponent can play the
    /// ball this cycle. `margin` is the safety in decimetres.
    std::optional<KickPlan> bestHold(const TeamView& v, const KickOptions& o) const;
    /// A hard kick away from danger (always possible unless the ball is not kickable).
    KickPlan clearance(const TeamView& v, const KickOptions& o) const;
    /// The plan the player carries out: shoot, else pass, else dribble, else hold, else clear.
    /// A shot or clearance that one kick can only make slow (the ball sits badly) becomes a
    /// preparing kick first when no opponent is near (see prepareKick), as multi-step kicks do.
    KickPlan choose(const TeamView& v, const KickOptions& o) const;

    /// A soft kick that puts the ball just in front of the player's next position, where the
    /// next kick has the full kick rate; nullopt when one kick cannot do it.
    std::optional<physics::Kick> prepareKick(const TeamView& v) const;

    /// How good a loose ball on `path` is for us, the clearance's score: the later the first
    /// opponent gets it the better, a teammate first far better, forward better; back across
    /// our goal mouth or out of play worse. `t_opp_out`: that opponent's cycle (horizon + 10
    /// when none). Self is not counted (the kicker or tackler cannot follow at once).
    double loosePathScore(const TeamView& v, const BallPath& path, int* t_opp_out = nullptr) const;

    /// Earliest cycle any opponent reaches the path (extra radius added), nullopt if none.
    std::optional<int> opponentsReach(const TeamView& v, const BallPath& path, int horizon,
                                      double extra_radius) const;

    /// Earliest cycle a teammate (not self, not our goalie) reaches the path, nullopt if none.
    std::optional<int> teammatesReach(const TeamView& v, const BallPath& path, int horizon) const;

private:
    KickPlan chooseOneKick(const TeamView& v, const KickOptions& o) const;
    /// True when an opponent other than the goalie reaches the path within horizon.
    bool fieldPlayersReach(const TeamView& v, const BallPath& path, int horizon) const;
    std::optional<KickPlan> planFor(const TeamView& v, Vec2 target, double speed,
                                    KickKind kind) const;

    const ReachModel* reach_;
};

/// The mover of a view player (type, goalie reach radius inside its penalty area).
Mover moverOf(const ReachModel& rm, const PlayerView& p, bool opponent_side_goalie_area);
/// The mover of self.
Mover moverOf(const SelfView& s);

}  // namespace rc2d::team
