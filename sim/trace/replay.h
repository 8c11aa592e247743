// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "sim/physics/model.h"
#include "sim/physics/rng.h"
#include "sim/physics/step.h"
#include "sim/trace/trace.h"

namespace rc2d::trace {

/// The compared quantities, in report order.
enum class Quantity : int {
    BallPos, BallVel, PlayerPos, PlayerVel, Body, Neck, Stamina, Effort, Recovery, Capacity, kCount
};
inline constexpr std::size_t kQuantityCount = static_cast<std::size_t>(Quantity::kCount);

/// Short name ("ball_pos", ...) and unit ("m", "m/cycle", "deg", "") of a quantity.
std::string_view quantityName(Quantity q);
std::string_view quantityUnit(Quantity q);

/// The allowed error of one comparison: abs + rel * scale, where scale is the sum of the
/// magnitudes the error can inherit from (see replay.cpp: every printed number carries up to
/// 5e-6 relative rounding, so rel = 1e-5 is twice the print precision of each input).
struct Tolerance {
    double abs = 0.0;
    double rel = 0.0;
};
Tolerance toleranceFor(Quantity q);

/// Error statistics of one quantity over a replay. Errors are Euclidean for positions and
/// velocities, wrapped for angles.
struct QuantityStats {
    double max_abs = 0.0;
    double sum_abs = 0.0;
    int count = 0;
    int violations = 0;
    double worst_ratio = 0.0;  ///< max of error / allowed
    int worst_line = 0;        ///< trace line of worst_ratio
    double mean() const { return count > 0 ? sum_abs / count : 0.0; }
};

struct ReplayReport {
    std::array<QuantityStats, kQuantityCount> stats{};
    int records = 0;
    /// Records that exceed the fixed tolerance but stay within the print-sensitivity bound
    /// (replayTrace: the step replayed with each printed input moved by its rounding).
    int within_print_sensitivity = 0;
    bool ok() const {
        for (const auto& s : stats) {
            if (s.violations > 0) return false;
        }
        return true;
    }
};

/// The model's state right before the server step of a record, with the hidden state the
/// trace does not print (held ball, catch ban, tackle freeze) carried over from the model's
/// own prediction of the previous record, and the collisions the server resolved at the
/// trainer's (move (player ...)).
struct PreparedStep {
    physics::BallState ball;
    physics::PlayerState player;
    std::vector<physics::PlayerState> others;  ///< Snapshot::others, same order
    physics::StepInput input;
};

/// Replays trace records one at a time through the model.
class Replayer {
public:
    Replayer(const physics::Model& model, bool referees, std::uint64_t seed);
    /// A copy of other's carried state that steps with another model (same types, e.g. one
    /// type parameter moved by its print rounding).
    Replayer(const Replayer& other, const physics::Model& model) : Replayer(other) { model_ = &model; }
    Replayer(const Replayer&) = default;

    /// State and step input for record r (uses the carried hidden state).
    PreparedStep prepare(const Record& r);
    /// Prepares, steps once and remembers the hidden state; returns the prediction.
    PreparedStep predict(const Record& r);

private:
    static std::vector<physics::PlayerState> gather(const PreparedStep& s);
    static void scatter(const std::vector<physics::PlayerState>& all, PreparedStep& s);

    const physics::Model* model_;
    bool referees_;
    physics::Rng rng_;
    bool have_prev_ = false;
    std::optional<physics::PlayMode> prev_pmode_;  ///< the previous record's pmode_after
    int prev_after_cycle_ = 0;
    physics::BallState prev_ball_;
    physics::PlayerState prev_player_;
    physics::BallState prev_after_ball_;
};

/// The comparison of one prediction with a record's `after`, added into report.
void compareRecord(const Record& r, const PreparedStep& predicted, ReplayReport& report);

/// Replays every record of a trace (noise as the model says) and compares. A record that
/// misses the fixed tolerance is replayed again with each printed input of `before` moved by
/// half a unit of its 6th significant digit, both ways; the sum over the inputs of how far each
/// compared value moved is added to its tolerance (first-order print sensitivity: kicks and
/// tackles amplify the rounding of the relative ball position, a post reflection that of the
/// contact point, an exhausted dash that of the printed stamina). Counted in
/// ReplayReport::within_print_sensitivity.
ReplayReport replayTrace(const Trace& trace, const physics::Model& model, std::uint64_t seed);

}  // namespace rc2d::trace
