// SPDX-License-Identifier: MIT
// Online coach commands as rcssserver 19's OnlineCoach::parse_command scans them.
#include <gtest/gtest.h>

#include "net/protocol/coach_commands.h"

namespace rc2d::net::olcoach {
namespace {

TEST(OnlineCoachCommands, SerialiseAsTheServerReadsThem) {
    EXPECT_EQ(toString(Init{"rc2d", 19}), "(init rc2d (version 19))");
    EXPECT_EQ(toString(ChangePlayerType{9, 17}), "(change_player_type 9 17)");
    EXPECT_EQ(toString(Eye{true}), "(eye on)");
    EXPECT_EQ(toString(Eye{false}), "(eye off)");
    EXPECT_EQ(toString(Done{}), "(done)");
    EXPECT_EQ(toString(Bye{}), "(bye)");
}

}  // namespace
}  // namespace rc2d::net::olcoach
