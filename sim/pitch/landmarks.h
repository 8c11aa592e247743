// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <string_view>

#include "sim/geom/vec2.h"

namespace rc2d::wm {

using geom::Vec2;

/// The four pitch lines as the see message names them ((l l) ... (l b)).
enum class Line : char { Left = 'l', Right = 'r', Top = 't', Bottom = 'b' };

/// Where a landmark named in a see message is, in the team's own frame (own goal at -x). The
/// left team's frame is the server's world frame; the right team's is the world turned by 180°
/// (x, y) -> (-x, -y), because flag names are absolute (rcssserver-model.md §0, §8.3).
class Landmarks {
public:
    /// Table for a team playing on the left (right = false) or right side.
    explicit Landmarks(bool right_side = false) : right_(right_side) {}

    /// Own-frame position of a flag or goal by its short see name ("f c t", "g r", "f r b 30");
    /// nullopt for unknown names and the close forms "F"/"G".
    std::optional<Vec2> position(std::string_view name) const;
    /// The line as the own frame sees it (for the right side (l l) is the own-frame right line).
    Line ownFrame(Line seen) const;
    /// Own-frame direction (rad) of the outward normal of a line, seen from inside the pitch.
    static double outwardNormalRad(Line own);
    /// Signed distance (m) of an own-frame point beyond a line (negative = inside the pitch).
    static double beyond(Line own, Vec2 p);

    /// true when the table is for the right side.
    bool rightSide() const { return right_; }

private:
    bool right_;
};

/// The world-frame position of a landmark (the left team's table; no mirroring).
std::optional<Vec2> worldLandmarkPosition(std::string_view name);

}  // namespace rc2d::wm
