// SPDX-License-Identifier: MIT
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "agent/player_behavior.h"
#include "team/team_brain.h"
#include "team/team_view.h"
#include "worldmodel/world_model.h"

namespace rc2d::agent {

/// How the team play of one player process is set up. From the environment by default, so
/// `rc2d play` needs no extra flags: RC2D_FORMATION (a formation TOML; default
/// config/formation.toml, else the built-in 4-3-3), RC2D_INTERCEPT (an intercept policy spec,
/// default "auto"), RC2D_TEAMPLAY=0 (keep issue 3's simple behaviour), RC2D_TEAM_STATS (a
/// directory: each player writes team_<side>_<unum>.json with its decision times at exit).
struct TeamPlayConfig {
    std::string formation_path;
    std::string intercept = "auto";
    std::string stats_dir;
    bool enabled = true;
    /// The configuration the environment asks for.
    static TeamPlayConfig fromEnvironment();
};

/// The world model as the team brain sees it: a world-frame TeamView (positions from the
/// belief; other players' velocities are unknown and left zero; the self type is ours).
team::TeamView makeTeamView(const wm::WorldModel& wm, int unum);

/// The bridge between the player loop (agent/player.cpp) and the team brain: refine() puts
/// the team's body command into the cycle's Decision and re-aims the neck for that body
/// command. Built once per player process (start-up: may throw on a bad formation file or
/// intercept spec).
class TeamPlay {
public:
    explicit TeamPlay(TeamPlayConfig cfg);
    ~TeamPlay();

    /// Replaces d's body command (and turn_neck) with the team play's, unless the player is
    /// not localised yet. slot 0 means the uniform number.
    void refine(const wm::WorldModel& wm, int slot, Decision& d);

    /// Decision times of refine() in milliseconds, one per call.
    const std::vector<float>& decisionTimesMs() const { return times_ms_; }

private:
    void writeStats() const;

    TeamPlayConfig cfg_;
    std::unique_ptr<team::TeamBrain> brain_;
    const physics::Model* model_for_ = nullptr;
    std::size_t types_for_ = 0;
    std::vector<float> times_ms_;
    std::map<std::string, long> intents_;
    std::string side_ = "l";
    int unum_ = 0;
};

}  // namespace rc2d::agent
