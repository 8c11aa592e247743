// SPDX-License-Identifier: MIT
#include "agent/player_formation.h"

#include <algorithm>
#include <array>

namespace rc2d::agent {

namespace {
constexpr std::array<geom::Vec2, 11> kKickOff{{
    {-50.0, 0.0},                                          // 1 goalie
    {-36.0, -20.0}, {-38.0, -7.0}, {-38.0, 7.0}, {-36.0, 20.0},  // 2-5 back four
    {-24.0, 0.0}, {-22.0, -14.0}, {-22.0, 14.0},          // 6-8 midfield
    {-11.0, -22.0}, {-0.7, 0.0}, {-11.0, 22.0},           // 9-11 forwards, 10 takes kick-off
}};
}  // namespace

geom::Vec2 kickOffPosition(int unum) {
    if (unum < 1 || unum > 11) return kKickOff[2];
    return kKickOff[static_cast<std::size_t>(unum - 1)];
}

geom::Vec2 holdPosition(int unum, geom::Vec2 ball) {
    geom::Vec2 home = kickOffPosition(unum);
    if (unum == 10) home = {-12.0, 0.0};
    if (unum == 1) return home;
    // Follow the ball up and down the pitch, less sideways; stay on the pitch.
    const double x = std::clamp(home.x + 0.55 * (ball.x + 10.0), -45.0, 42.0);
    const double y = std::clamp(home.y + 0.25 * ball.y, -31.0, 31.0);
    return {x, y};
}

}  // namespace rc2d::agent
