// SPDX-License-Identifier: MIT
// rc2d params prints the server defaults it promises (issue 14).
#include <string>
#include <vector>

#include "cli_fixture.h"

namespace rc2d::cli_test {
namespace {

TEST_F(CliTest, ParamsPrintsTheServerDefaults) {
    const auto o = runRc2d({"params"});
    ASSERT_EQ(o.status, 0) << o.describe();
    for (const char* line : {"[server_param]\n", "\nball_decay 0.94\n", "\nplayer_decay 0.4\n", "\nstamina_max 8000\n",
                             "\nkickable_margin 0.7\n", "[player_param]\n", "\nplayer_types 18\n",
                             "\nkickable_area 1.085 m\n"})
        EXPECT_NE(o.out.find(line), std::string::npos) << "missing '" << line << "' in:\n" << o.out.substr(0, 3000);
    const auto m = runRc2d({"params", "--messages"});
    ASSERT_EQ(m.status, 0) << m.describe();
    EXPECT_EQ(m.out.rfind("(server_param (", 0), 0u) << m.out.substr(0, 200);
    EXPECT_NE(m.out.find("\n(player_param ("), std::string::npos);
    EXPECT_NE(m.out.find("\n(player_type (id 0)"), std::string::npos);
}

}  // namespace
}  // namespace rc2d::cli_test
