// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "replay/situations.h"
#include "skills/intercept/intercept_policy.h"
#include "sim/physics/model.h"

namespace rc2d::replay {

/// How the recorded situations are replayed with our intercept policy.
struct SkillReplayOptions {
    std::string policy = "mb";  ///< a policy spec for makeInterceptPolicy ("mb", "omni", ...)
    std::optional<physics::Side> team;  ///< only this team's players; nullopt = both
    skills::ActionSet action_set = skills::ActionSet::Classic;
    bool noise_free = false;  ///< env model without noise; default: the match's noisy model
    std::uint64_t seed = 1;   ///< episode e of situation s uses Rng::seedFor(seed, 32*s + e)
    /// Episode limit. The benchmark's is 100; replays default to 50 (rc2d replay): recorded
    /// loose-ball phases are far shorter, and a policy's cost per cycle grows with the horizon.
    int max_cycles = 50;
    int threads = 2;          ///< worker threads; results do not depend on it
    /// Branch and bound over each team's players (exact for the team best, see replaySkill);
    /// false replays every player to max_cycles.
    bool prune = true;
};

/// One player's episode from its recorded state at the start of a situation.
struct PlayerAttempt {
    PlayerId id;
    int type = 0;
    int cycles = 0;  ///< max_cycles (or the censoring limit) on failure
    bool success = false;
    /// Stopped early at its team's best so far (it could not be the best): not a failure.
    bool censored = false;
};

/// Our policy on one recorded situation.
struct SituationResult {
    int situation = 0;                      ///< LooseBallSituation::id
    std::vector<PlayerAttempt> attempts;    ///< every replayed player, in frame order
    /// The attempt of the player who reached the ball first in the match, if replayed.
    std::optional<PlayerAttempt> reacher;
    /// The fastest attempt per side (index 0 = left, 1 = right), if that side was replayed.
    std::optional<PlayerAttempt> best[2];
    /// Players not replayed because a lower bound on their cycles (ball path plus running at
    /// top speed, worst-case noise included) showed they cannot beat their team's best.
    int skipped = 0;
};

/// Replays every situation: for the recorded first reacher and for each (selected) team's
/// players, an intercept episode with the policy from that player's and the ball's recorded
/// start state, alone on the pitch (the other players are not simulated), in the match's
/// physics model (learn::runEpisode). With prune, players that provably cannot beat their
/// team's best are skipped and the others stop at the best so far, so best[] is exact but
/// attempts holds only the players that were run.
/// Throws std::invalid_argument for an unknown policy (start-up only).
std::vector<SituationResult> replaySkill(const GameLog& log,
                                         const std::vector<LooseBallSituation>& situations,
                                         const physics::Model& match_model,
                                         const SkillReplayOptions& opts);

}  // namespace rc2d::replay
