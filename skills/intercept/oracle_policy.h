// SPDX-License-Identifier: MIT
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "skills/intercept/intercept_policy.h"
#include "skills/intercept/sim.h"

namespace rc2d::skills {

/// The action-sequence discretisation the oracle searches exactly (docs/benchmarks.md).
struct OracleGrid {
    int max_turn_cycles = 3;          ///< F: k = 0..3 turn cycles before the dash phase
    double theta_step_deg = 2.0;      ///< classic: body directions after the turns, every 2 deg
    double modern_theta_step_deg = 4.0;  ///< modern, k >= 1: body directions every 4 deg
    double modern_k0_dir_step_deg = 5.0; ///< modern, k = 0: dash directions every 5 deg
    /// modern, k >= 1: dash directions relative to the turned body, degrees
    std::vector<double> modern_turned_dirs_deg{0, 15, -15, 30, -30, 45, -45, 60, -60,
                                               90, -90, 135, -135, 180};
    /// final-dash powers tried when a full dash just misses (power units)
    std::vector<double> final_powers{0, 25, 50, 75};
    /// aimed sequences: offsets (deg) around the direction to the ball's position at T
    std::vector<double> aim_offsets_deg{0.0, 0.5, -0.5};
};

/// `oracle`: the exact minimum number of cycles over the discretisation D = F ∪ S, found by
/// branch and bound (noise-free plan, followed open loop while the world matches it, re-planned
/// as soon as it does not, e.g. under noise).
///  - F: k in 0..max_turn_cycles cycles of turns (greedy largest turns that end exactly on a
///    grid body direction theta, k the fewest turns that reach theta), then dashes at full power
///    in one relative direction D (classic: D = 0; modern: a grid), the last dash with a power
///    from final_powers where the full one just misses. Plus aimed sequences: for every target
///    cycle T, k turns to face the ball's position at T (and aim_offsets_deg around it), then
///    dashes at it (modern: the dash direction re-aimed at it every cycle; k = 0 too).
///  - S: the closed-loop trajectories of the seed policies (by default every other built-in
///    policy), so the oracle is never slower than any of them on any situation.
/// Pruning is admissible: a branch is dropped only when reachBound() proves it cannot beat the
/// incumbent, and every sequence is simulated through physics::step.
class OraclePolicy final : public InterceptPolicy {
public:
    OraclePolicy(OracleGrid grid, std::vector<std::unique_ptr<InterceptPolicy>> seeds);
    ~OraclePolicy() override;
    std::string name() const override { return "oracle"; }
    void reset() override;
    InterceptDecision decide(const InterceptContext& ctx) override;

private:
    struct Plan {
        int cycles = -1;  ///< arrival cycle, -1 none
        std::vector<physics::BodyCommand> commands;
    };
    void plan(const InterceptContext& ctx);
    void searchSeeds(const InterceptContext& ctx, Plan& best);
    void searchFamily(const InterceptContext& ctx, Plan& best);

    OracleGrid grid_;
    std::vector<std::unique_ptr<InterceptPolicy>> seeds_;
    Plan plan_;
    std::size_t next_ = 0;
    SimState expected_;   // the state the plan expects at the next decision
    bool have_plan_ = false;
    std::vector<geom::Vec2> traj_;
    std::vector<double> reach_;
};

}  // namespace rc2d::skills
