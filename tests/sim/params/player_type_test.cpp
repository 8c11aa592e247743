// SPDX-License-Identifier: MIT
#include "sim/params/player_type.h"

#include <gtest/gtest.h>

namespace rc2d::params {
namespace {

TEST(DerivedType, DefaultTypeMatchesTheFactSheet) {
    const auto sp = ServerParams::v19Defaults();
    const auto t = PlayerType::defaultType(sp);
    const auto d = deriveType(sp, t);
    // Hand-computed: 0.3 + 0.7 + 0.085; 100*0.006*1/(1-0.4) = 1.0 < 1.05.
    EXPECT_DOUBLE_EQ(d.kickable_area, 1.085);
    EXPECT_DOUBLE_EQ(d.speed_max_reached, 1.0);
    EXPECT_DOUBLE_EQ(d.real_speed_max, 1.0);
    EXPECT_DOUBLE_EQ(d.catchable_area_l_max, 1.2);
    EXPECT_DOUBLE_EQ(d.catchable_area_l_min, 1.2);
}

}  // namespace
}  // namespace rc2d::params
