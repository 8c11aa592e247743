// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <vector>

#include "team/reach_model.h"
#include "team/team_view.h"

namespace rc2d::team {

/// Who marks whom: pure, deterministic from the view, so every teammate computes the same.
struct MarkAssignment {
    int marker = 0;     ///< our unum
    int opponent = 0;   ///< index into TeamView::opponents
    Vec2 point;         ///< m, own frame: where the marker stands
};

/// A field player that may mark, with the formation slot it would otherwise take.
struct MarkCandidate {
    int unum = 0;
    Vec2 slot;  ///< m, own frame
};

/// The goal-side marking point of an opponent at `opp`: `distance` m from him towards our goal
/// centre, a little towards the ball (to cut the pass). Own frame, m.
Vec2 markPoint(Vec2 opp, Vec2 ball, double distance);

/// The point between the ball and our goal centre where a player blocks a dribbler, `distance`
/// m from the ball. Own frame, m.
Vec2 blockPoint(Vec2 ball, double distance);

/// Where a defender meets a dribbler: the run of the ball carried towards our goal centre at
/// `dribble_speed` m/cycle (a dribbler keeps the ball about that fast), and on it the earliest
/// point, `ahead` m goal-side of the ball, that the mover reaches no later than the ball does.
/// A defender behind the dribbler so runs to a point in front of him instead of alongside
/// (where the charge rule forbids the tackle and the dribbler is faster). `t` is the cycle of
/// the meeting; nullopt when the mover is not there first within `horizon` cycles.
struct DribbleMeet {
    Vec2 point;  ///< m, own frame
    int t = 0;   ///< cycles from now
};
std::optional<DribbleMeet> meetDribbler(const ReachModel& reach, const Mover& mover, Vec2 ball,
                                        double dribble_speed, double ahead, int horizon);

/// Assigns markers to the opponents that threaten our goal (own frame): opponents in our half
/// (x < max_x), nearest to our goal first, the ball holder excluded (the presser takes him);
/// each gets the unassigned candidate whose slot is nearest to his marking point, if within
/// max_reach m. Opponents' goalie never marked.
std::vector<MarkAssignment> assignMarks(const TeamView& own,
                                        const std::vector<MarkCandidate>& candidates,
                                        std::optional<int> ball_holder, double max_x,
                                        double max_reach);

}  // namespace rc2d::team
