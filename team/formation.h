// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "team/delaunay.h"
#include "sim/geom/vec2.h"
#include "sim/result/result.h"

namespace rc2d::team {

using geom::Vec2;

/// What a role does when the team logic has nothing better for it.
enum class RoleKind { Goalie, Defender, Midfielder, Forward };

/// One formation slot. Coordinates are in the team's own frame (we attack +x).
struct Role {
    RoleKind kind = RoleKind::Midfielder;
    int pair = 0;            ///< the unum whose slot mirrors this one (itself on the axis)
    Vec2 kickoff;            ///< m, position before kick-off (own half)
};

/// The slots of all eleven players for one ball position (helios-style formation sample).
struct FormationSample {
    Vec2 ball;                   ///< m, own frame
    std::array<Vec2, 11> slots;  ///< m, own frame, slot i for unum i+1
};

/// Which sample set a formation position is taken from.
enum class Situation {
    Defence,  ///< the opponents have or get the ball ([[sample]])
    Attack,   ///< we have or get the ball ([[attack]]; the [[sample]] set when there is none)
};

/// A formation: eleven roles and a set of samples (ball position -> eleven slots). The slots for
/// any ball position are interpolated inside the Delaunay triangle of sample ball positions
/// that contains it (at the nearest hull point outside), as helios-base's formations-dt do.
class Formation {
public:
    /// The built-in 4-3-3 (config/formation.toml, compiled in).
    static const Formation& defaultFormation();
    /// Parses a formation TOML text (see config/formation.toml); an error names the field.
    static Result<Formation> fromToml(std::string_view text);
    /// Loads a formation file; an error names the file and the field.
    static Result<Formation> load(const std::string& path);

    /// The role of a uniform number 1..11 (clamped).
    const Role& role(int unum) const;
    /// Where the slot of `unum` should be for a ball at `ball` (own frame, m).
    Vec2 position(int unum, Vec2 ball, Situation s = Situation::Defence) const;
    /// All eleven slots for a ball at `ball` (own frame, m).
    std::array<Vec2, 11> positions(Vec2 ball, Situation s = Situation::Defence) const;
    /// The kick-off position of `unum` (own frame, m, always in our half).
    Vec2 kickoffPosition(int unum) const;
    const std::string& name() const { return name_; }
    /// The samples of one situation, mirrored ones included.
    const std::vector<FormationSample>& samples(Situation s = Situation::Defence) const {
        return set(s).samples;
    }

private:
    struct SampleSet {
        std::vector<FormationSample> samples;
        std::shared_ptr<const Delaunay> triangulation;
    };
    const SampleSet& set(Situation s) const {
        return s == Situation::Attack && !attack_.samples.empty() ? attack_ : defence_;
    }
    std::string name_;
    std::array<Role, 11> roles_{};
    SampleSet defence_;
    SampleSet attack_;
};

}  // namespace rc2d::team
