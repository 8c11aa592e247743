// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "replay/distribution.h"
#include "replay/game_log.h"
#include "replay/text_log.h"
#include "sim/physics/model.h"

namespace rc2d::replay {

/// One row of the one-step fidelity table: an error kind over a class of objects.
struct FidelityRow {
    std::string name;   ///< e.g. "ball pos, free"
    std::string unit;   ///< "m", "m/cycle", "deg", "stamina"
    std::string bound;  ///< what within_bound measures, empty if none
    Distribution dist;
};

/// A sample far outside its noise bound, for diagnosis.
struct FidelityOutlier {
    int time = 0;           ///< the recorded state's time (the step goes to time + 1)
    std::string object;     ///< "ball" or "l7" / "r11"
    std::string row;        ///< the FidelityRow name
    double error = 0.0;
    double bound = 0.0;
};

/// The one-step prediction error of the physics model on a recorded match: from every
/// recorded play_on state, the recorded commands of all 22 players are stepped once through
/// physics::step and compared with the next recorded state.
struct FidelityReport {
    std::size_t transitions_total = 0;  ///< consecutive frame pairs in the log
    std::size_t transitions_used = 0;   ///< play_on -> play_on, time + 1
    std::size_t transitions_referee = 0;  ///< play_on pairs left out: a referee call in the step
    std::size_t player_steps = 0;       ///< players compared
    std::size_t without_commands = 0;   ///< player steps with no recorded command (stepped with none)
    bool noise_free_prediction = true;
    std::vector<FidelityRow> rows;
    std::vector<FidelityOutlier> outliers;  ///< the largest excesses over the bound, worst first
};

/// How the prediction is made.
struct FidelityOptions {
    /// Predict with the noise-free model (the expectation of the server's zero-mean noise);
    /// otherwise with the match's noisy model and this seed.
    bool noise_free = true;
    std::uint64_t seed = 1;
    std::size_t max_outliers = 10;  ///< how many outliers to keep
};

/// Measures the one-step error over the whole log. The text log supplies the commands; team
/// names map them to sides.
FidelityReport measureOneStepFidelity(const GameLog& game, const TextLog& text,
                                      const physics::Model& match_model,
                                      const FidelityOptions& opts = {});

}  // namespace rc2d::replay
