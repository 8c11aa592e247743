// SPDX-License-Identifier: MIT
#pragma once

// The intercept's specialised step: one player and the ball, the only objects an intercept
// episode has. Implemented in step.cpp beside step(), from the same phase functions.

#include <array>

#include "sim/physics/command.h"
#include "sim/physics/model.h"
#include "sim/physics/rng.h"
#include "sim/physics/state.h"

namespace rc2d::physics {

/// True when stepSolo() may stand in for step() on one player and the ball: the ball not held,
/// no tackle freeze, and `cmd` a dash, a turn or no command.
bool soloStepApplies(const BallState& ball, const PlayerState& player, const BodyCommand& cmd);

/// What stepSolo() keeps from one dash to the next: the velocity-free part of the dash effect
/// (each leg's acceleration after the stamina split) with every input it was computed from,
/// bit for bit. An intercept dashes again and again with the same command, body, effort and
/// total stamina use, so most dashes reuse it instead of recomputing the same doubles. Only a
/// memo of a pure computation: stepSolo gives the same results with or without one.
class SoloCache {
public:
    SoloCache() = default;

private:
    friend void stepSolo(const Model&, BallState&, PlayerState&, const BodyCommand&, Rng&, SoloCache*);
    /// Every input the cached phase reads, as doubles compared bit for bit: the leg (power,
    /// direction), the stamina shares and total, effort, body, the type's dash_power_rate, the
    /// server's dash power range and direction rates, and the slowness divisor (1 when y >= 0).
    using Key = std::array<double, 13>;
    bool valid_ = false;
    Key key_;
    Vec2 left_, right_;
    bool same_ = false;
};

/// step() for exactly one player and the ball with the default StepInput (play_on, the
/// referees' clamp, no restarts) and PlayerCommands{cmd} (no neck turn, no extra legs). Only
/// where soloStepApplies(). The same phase functions in the same order as step(), so the same
/// doubles and the same random numbers (checkSoloStep, tests/sim/physics/solo_step_test.cpp,
/// `rc2d solocheck`); with a noise-free model it draws nothing.
/// `cache` (may be null) lets consecutive dashes share their velocity-free part; one cache per
/// thread; any model (every model value the cached phase reads is part of its key).
void stepSolo(const Model& model, BallState& ball, PlayerState& player, const BodyCommand& cmd, Rng& rng,
              SoloCache* cache = nullptr);

/// True when every noise source Model::noiseFree() turns off is off: no ball, player or kick
/// noise (of the server or any type) and no wind.
bool isNoiseFree(const Model& model);

}  // namespace rc2d::physics
