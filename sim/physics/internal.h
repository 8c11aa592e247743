// SPDX-License-Identifier: MIT
#pragma once
// Private to rc2d::physics: the per-command and per-phase pieces step() is assembled from.

#include <cmath>
#include <span>

#include "sim/physics/command.h"
#include "sim/physics/formulas.h"
#include "sim/physics/rng.h"
#include "sim/physics/step.h"

namespace rc2d::physics::detail {

/// The server's normalize_angle (utility.h): into [-pi, pi].
inline double normAngle(double a) {
    if (std::fabs(a) > 2.0 * std::numbers::pi) a = std::fmod(a, 2.0 * std::numbers::pi);
    if (a < -std::numbers::pi) a += 2.0 * std::numbers::pi;
    if (a > std::numbers::pi) a -= 2.0 * std::numbers::pi;
    return a;
}

/// PVector::r(): sqrt(x^2 + y^2), not std::hypot, so lengths round as in the server.
inline double len(Vec2 v) { return std::sqrt(v.x * v.x + v.y * v.y); }

/// PVector::th(): atan2, 0 for the zero vector.
inline double heading(Vec2 v) { return (v.x == 0.0 && v.y == 0.0) ? 0.0 : std::atan2(v.y, v.x); }

/// PVector::normalize(l): scale to length l (the zero vector stays zero).
inline Vec2 withLength(Vec2 v, double l) {
    const double r = std::sqrt(v.x * v.x + v.y * v.y);
    return v * (l / std::max(r, kEps));
}

/// v rotated by -a, x mirrored, rotated back by a: the reflection the server uses for posts
/// and punches (PVector::rotate twice).
inline Vec2 reflectAlong(Vec2 v, double a) {
    Vec2 r = v.rotated(-a);
    r.x = -r.x;
    return r.rotated(a);
}

/// Polar noise polar(U(0, max_r), U(-pi, pi)). When the radius range is narrower than the
/// server's 1e-10 the draw is skipped: the server would add a vector of length < 5e-11.
inline Vec2 polarNoise(double max_r, Rng& rng) {
    if (std::fabs(max_r) < kEps) return {};
    const double r = rng.uniform(0.0, max_r);
    return Vec2::polar(r, rng.uniform(-std::numbers::pi, std::numbers::pi));
}

/// Which referee work a step does (StepInput::referees, StepInput::restarts).
enum class RefLevel { Off, Clamp, Full };
inline RefLevel refLevel(const StepInput& in) {
    return !in.referees ? RefLevel::Off : in.restarts ? RefLevel::Full : RefLevel::Clamp;
}

inline bool kickAllowed(StepMode m) { return m == StepMode::PlayOn || m == StepMode::SetPlay; }

// Command application on receipt (player.cpp).
void applyTurn(const Model& model, PlayerState& p, const Turn& t, Rng& rng);
void applyTurnNeck(const Model& model, PlayerState& p, double moment_deg);
void applyKick(const Model& model, BallState& ball, int index, PlayerState& p, const Kick& k,
               StepMode& mode, RefLevel refs, Rng& rng, StepEvents& ev);
void applyTackle(const Model& model, BallState& ball, std::span<PlayerState> players, int index,
                 const Tackle& t, StepMode& mode, RefLevel refs, Rng& rng, StepEvents& ev);
void applyCatch(const Model& model, BallState& ball, std::span<PlayerState> players, int index,
                const Catch& c, StepMode& mode, RefLevel refs, Rng& rng, StepEvents& ev);
/// Player::move; true if the move was applied (it then fills the leg slots).
bool applyMove(const Model& model, BallState& ball, std::span<PlayerState> players, int index,
               const Move& mv, StepMode mode, Rng& rng);

// Referees (referee.cpp).
/// Referee::inPenaltyArea: the penalty area of `side`, grown by the ball size on every side.
bool inPenaltyArea(Side side, Vec2 pos, double ball_size);
/// TouchRef::kickTaken (accel_r = |kick accel|) and ballTouched (accel_r = 0).
void touchBall(const Model& model, BallState& ball, int index, double accel_r, StepEvents& ev);
/// FreeKickRef::kickTaken: a kick or tackle in a set play switches to play_on at once.
void ballTakenInSetPlay(StepMode& mode, StepEvents& ev);
/// CatchRef::callCatchFault: ball stopped out of the penalty area, mode Fault.
void callCatchFault(Side side, BallState& ball, StepMode& mode, StepEvents& ev);
/// CatchRef::ballCaught after a successful catch by players[index] (referees on).
void awardCatch(const Model& model, BallState& ball, int index, std::span<PlayerState> players,
                StepMode& mode, StepEvents& ev);
/// After the motion: FreeKickRef's clamp, TouchRef (goal, goal kick, corner, kick-in, drop
/// ball), CatchRef (held ball out of the area). prev_ball = TouchRef::M_prev_ball_pos.
void runReferees(const Model& model, BallState& ball, std::span<PlayerState> players, Vec2 prev_ball,
                 StepMode& mode, StepEvents& ev);

/// Player::applyDashEffect with the legs filled from this cycle's command.
void applyDash(const Model& model, PlayerState& p, const LegDash& left, const LegDash& right,
               Rng& rng);
/// The state change of applyDash for an effect dashEffect() computed (the one noise term drawn).
void applyDashEffect(const Model& model, PlayerState& p, const DashEffect& e, Rng& rng);

// dashEffect() in three phases, so the intercept's step can keep the middle one (the costly,
// velocity-free part) from one cycle to the next (solo_step.h SoloCache).
/// The stamina each leg asks for and the total the player can give (stamina + extra_stamina).
struct DashShares {
    double need_l = 0.0, need_r = 0.0, total = 0.0;
    bool any = false;  ///< the legs ask for 1e-5 or more: something to apply
};
DashShares dashShares(const Model& model, const PlayerState& p, const LegDash& l, const LegDash& r);
/// Each leg's acceleration (Leg::calcDashAccel) after the server's split of the total. Reads the
/// player's type, effort, committed body and whether y < 0 (slowness), nothing else.
struct LegAccels {
    Vec2 left, right;
    bool same = false;  ///< a normal dash with bit-identical shares: one evaluation, no rotation
};
LegAccels legAccels(const Model& model, const PlayerState& p, const LegDash& l, const LegDash& r,
                    const DashShares& shares);
/// The effect from the accelerations and the player's velocity.
DashEffect dashOf(const Model& model, const PlayerState& p, bool left_active, const DashShares& shares,
                  const LegAccels& acc);

/// MPObject::_inc for the ball and for one player (angles committed in between).
void moveBall(const Model& model, BallState& ball, Rng& rng);
void movePlayer(const Model& model, PlayerState& p, Rng& rng);

/// Player::updateStamina (v14+ model) and Player::updateCapacity's catch-ban countdown.
void updateStamina(const Model& model, PlayerState& p);

}  // namespace rc2d::physics::detail
