// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <variant>

#include "sim/geom/vec2.h"

namespace rc2d::team {

using geom::Vec2;

/// What a role does when the team logic has nothing better for it.
enum class RoleKind { Goalie, Defender, Midfielder, Forward };

/// One formation slot. Coordinates are in the team's own frame (we attack +x).
struct Role {
    RoleKind kind = RoleKind::Midfielder;
    Vec2 home;               ///< m, position with the ball at the centre spot
    Vec2 kickoff;            ///< m, position before kick-off (own half)
    Vec2 attraction{0.5, 0.3};  ///< how far the slot follows the ball per metre (x, y)
    double min_x = -52.5;    ///< m, the slot never goes behind this
    double max_x = 52.5;     ///< m, nor beyond this
};

/// A formation: eleven roles, slot i for unum i+1, positions as a function of the ball
/// position (the UvA Trilearn "strategic position": home + attraction * ball, clamped).
class Formation {
public:
    /// The built-in 4-3-3 (the same numbers as config/formation.toml).
    static Formation defaultFormation();
    /// Parses a formation TOML text (see config/formation.toml); an error names the field.
    static std::variant<Formation, std::string> fromToml(std::string_view text);
    /// Loads a formation file; an error names the file and the field.
    static std::variant<Formation, std::string> load(const std::string& path);

    /// The role of a uniform number 1..11 (clamped).
    const Role& role(int unum) const;
    /// Where the slot of `unum` should be for a ball at `ball` (own frame, m).
    Vec2 position(int unum, Vec2 ball) const;
    /// The kick-off position of `unum` (own frame, m, always in our half).
    Vec2 kickoffPosition(int unum) const;
    const std::string& name() const { return name_; }

private:
    std::string name_ = "433";
    std::array<Role, 11> roles_{};
};

}  // namespace rc2d::team
