// SPDX-License-Identifier: MIT
#pragma once

#include "sim/geom/vec2.h"

namespace rc2d::agent {

/// The kick-off position of uniform number 1..11 in the own frame (own goal at -x): a fixed
/// 4-3-3 with everyone in the own half and outside the centre circle except number 10, who
/// stands next to the centre spot to take our kick-off (the server pushes it out of the circle
/// when it is theirs). Numbers outside 1..11 get the centre-back position.
geom::Vec2 kickOffPosition(int unum);

/// The position to hold in play for uniform number unum, shifted with the ball (own frame).
geom::Vec2 holdPosition(int unum, geom::Vec2 ball);

}  // namespace rc2d::agent
