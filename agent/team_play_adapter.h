// SPDX-License-Identifier: MIT
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "agent/perception.h"
#include "team/team_brain.h"
#include "team/team_view.h"
#include "net/protocol/commands.h"
#include "sim/physics/command.h"
#include "worldmodel/world_model.h"

namespace rc2d::agent {

/// One cycle's commands: one body command, a turn_neck and a view change, all legal for the
/// current play mode and within the server's ranges.
struct Decision {
    physics::PlayerCommands commands;
    std::optional<net::ChangeView> view;
    const char* intent = "";  ///< for the log (a string literal)
    const char* look = "";    ///< what the neck does ("track", "search", ...)
};

/// How the team play of one player process is set up (the `rc2d play` flags).
struct TeamPlayConfig {
    /// A formation TOML (--formation); empty: config/formation.toml if it exists, else the
    /// built-in 4-3-3.
    std::string formation_path;
    std::string intercept = "auto";  ///< intercept policy spec (--intercept)
    std::string model;               ///< model file for learnt/auto (--model), empty: shipped
    /// A directory (--team-stats): each player writes team_<side>_<unum>.json with its
    /// decision times and intents at exit. Empty: none.
    std::string stats_dir;
    ViewPolicy view = ViewPolicy::Auto;  ///< --view
    SearchBody search_body = SearchBody::FaceTheLook;  ///< --search-body

    /// The intercept spec with --model folded in (throws std::invalid_argument on a bad spec).
    std::string interceptSpec() const;
};

/// The world model as the team brain sees it: a world-frame TeamView (positions from the
/// belief; other players' velocities, bodies and types where fullstate gave them; the self
/// type is ours).
team::TeamView makeTeamView(const wm::WorldModel& wm, int unum);

/// The player's brain: the team brain chooses the body command, the look planner
/// (agent/perception.h) the neck and view for it. Before the first see has localised the
/// player it turns to find flags; while the ball is lost the look planner's searchTurn()
/// replaces the brain's search turn. Built once per player process (start-up:
/// may throw on a bad formation file or intercept spec).
class TeamPlay {
public:
    explicit TeamPlay(TeamPlayConfig cfg);
    ~TeamPlay();

    /// This cycle's commands. slot 0 means the uniform number.
    Decision decide(const wm::WorldModel& wm, int slot);

    /// Decision times of decide() in milliseconds, one per call.
    const std::vector<float>& decisionTimesMs() const { return times_ms_; }
    const TeamPlayConfig& config() const { return cfg_; }

private:
    void writeStats() const;

    TeamPlayConfig cfg_;
    std::unique_ptr<team::TeamBrain> brain_;
    LookPlanner look_;
    const physics::Model* model_for_ = nullptr;
    std::size_t types_for_ = 0;
    std::vector<float> times_ms_;
    std::map<std::string, long> intents_;
    std::string side_ = "l";
    int unum_ = 0;
};

}  // namespace rc2d::agent
