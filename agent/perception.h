// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <optional>

#include "net/protocol/messages.h"
#include "sim/physics/command.h"
#include "worldmodel/world_model.h"

namespace rc2d::agent {

/// Which view width the player keeps (Auto: chosen every cycle for the ball).
enum class ViewPolicy { Auto, Narrow, Normal, Wide };

/// The neck and view commands of one cycle.
struct LookCommand {
    std::optional<double> turn_neck_deg;   ///< neck moment (deg), absent = keep the neck
    std::optional<net::ViewWidth> view;    ///< a change_view to send, absent = keep the width
    const char* what = "";                 ///< "track", "search", "scan" (for the log)
};

/// The visual state the look planner needs from the server's view rules (rcssserver-model.md
/// §9.4, synch see): a see comes in the first cycle whose count of cycles since the last see
/// reaches the width's interval (narrow 1, normal 2, wide 3); change_view acts at once.
struct ViewRules {
    /// Half the view cone (deg) of a width: 30, 60, 90.
    static double halfAngleDeg(net::ViewWidth w);
    /// Cycles between sees of a width: 1, 2, 3.
    static int interval(net::ViewWidth w);
    /// The cycle of the next see if the width is w from now on, given the cycle now and the
    /// cycle of the last see (none before the first see: the next cycle).
    static int nextSee(net::ViewWidth w, int now, std::optional<int> last_see);
};

/// What the body does while the ball is searched for (its command is otherwise idle).
enum class SearchBody {
    FaceTheLook,  ///< turn toward the direction the next see looks at (the neck does the rest)
    NeckFirst,    ///< keep still while the neck reaches directions worth a look; turn otherwise
};

/// Where the player looks: neck and view width for the ball, chosen after the body command of
/// the cycle is known (the neck is aimed for the pose that command gives at the next see).
/// With a ball belief it keeps the ball in the cone of the next see, with the narrowest width
/// that still holds it (narrow gives a see every cycle, which settles the ball velocity
/// fastest). Without one (never seen, lost, or play restarted) it searches: it remembers when
/// each direction was last in a view cone and turns the neck (and picks the width) to show
/// the directions looked at least recently; searchTurn() gives the body's turn (SearchBody).
class LookPlanner {
public:
    explicit LookPlanner(ViewPolicy policy = ViewPolicy::Auto,
                         SearchBody search_body = SearchBody::FaceTheLook)
        : policy_(policy), search_body_(search_body) {
        seen_at_.fill(kNever);
    }

    /// Call once per cycle before planning: records the cone of this cycle's see.
    void observe(const wm::WorldModel& wm);
    /// true when the ball belief is too poor to act on (search instead of chasing it).
    bool ballLost(const wm::WorldModel& wm) const;
    /// While searching: the body's turn (moment, deg), or nullopt to keep the body still.
    /// FaceTheLook turns toward the best look for the next see (ties: the smallest turn);
    /// NeckFirst turns only when the neck's best look is clearly worse than the best anywhere.
    std::optional<physics::Turn> searchTurn(const wm::WorldModel& wm) const;
    /// The neck and view for the body command `body` sent this cycle.
    LookCommand plan(const wm::WorldModel& wm, const physics::BodyCommand& body);

    /// Sectors of the search memory (world frame, 10 degrees each).
    static constexpr int kSectors = 36;

private:
    struct Pose {
        geom::Vec2 pos;
        double body_rad = 0.0;
    };
    bool allowed(net::ViewWidth w) const;
    net::ViewWidth fixedWidth() const;
    Pose nextPose(const wm::WorldModel& wm, const physics::BodyCommand& body) const;
    double sectorWeight(int sector, int now) const;
    double coneWeight(double head_rad, double half_deg, int now) const;
    /// The best search look for the next see with the body at body_rad: the neck within its
    /// range (neck_only) or the head anywhere; returns its score and where it looks.
    double bestLook(const wm::WorldModel& wm, double body_rad, bool neck_only,
                    double* best_head_rad, net::ViewWidth* best_width, double* best_neck_deg) const;
    LookCommand track(const wm::WorldModel& wm, const Pose& next);
    LookCommand search(const wm::WorldModel& wm, const Pose& next);
    LookCommand finish(const wm::WorldModel& wm, double head_rel_body_deg, net::ViewWidth w,
                       const Pose& next, const char* what) const;

    static constexpr int kNever = -1000000;
    ViewPolicy policy_;
    SearchBody search_body_;
    std::array<int, kSectors> seen_at_{};  ///< cycle each sector was last in a see's cone
    int lost_since_ = -1;                  ///< cycle the current search began
    long observed_see_ = -1;               ///< WorldModel::seeCount() of the last see recorded
    bool narrow_only_ = false;             ///< this cycle: a see every cycle (pose uncertain)
};

}  // namespace rc2d::agent
