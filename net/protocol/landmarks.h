// SPDX-License-Identifier: MIT
#pragma once

// World positions of the landmarks a see reports, for rcssserver 19's default landmark file
// (landmarkreader.cpp / field.cpp; rcssserver-model.md 8.3). Names are SeenLandmark::name.

#include <optional>
#include <span>
#include <string_view>

#include "sim/geom/vec2.h"

namespace rc2d::net {

struct Landmark {
    std::string_view name;  ///< "f c t", "g r", ...
    geom::Vec2 pos;         ///< world frame, metres (left team's view: y < 0 is "t")
};

/// All 55 flags and goals.
std::span<const Landmark> allLandmarks();
/// The position of a flag or goal by its short name; nullopt for unknown/close names.
std::optional<geom::Vec2> landmarkPosition(std::string_view name);
/// The coordinate of a line: x for 'l'/'r', y for 't'/'b'; nullopt for other chars.
std::optional<double> lineCoordinate(char which);

}  // namespace rc2d::net
