// SPDX-License-Identifier: MIT
#include "sim/physics/model.h"

#include <gtest/gtest.h>

#include "sim/check/assert.h"

namespace rc2d::physics {
namespace {

int g_failures = 0;
void countFailure(const check::AssertFailure&) { ++g_failures; }

Model twoTypes() {
    const auto sp = params::ServerParams::v19Defaults();
    params::PlayerType fast = params::PlayerType::defaultType(sp);
    fast.id = 1;
    fast.player_decay = 0.5;
    return Model::withTypes(sp, {params::PlayerType::defaultType(sp), fast});
}

TEST(Model, TypeLookupIsTheTableEntry) {
    const Model m = twoTypes();
    EXPECT_EQ(&m.type(1), &m.types[1]);
    EXPECT_EQ(m.type(1).player_decay, 0.5);
    EXPECT_EQ(&m.derivedType(0), &m.derived[0]);
}

TEST(Model, AnIndexOutsideTheTableIsAnAssertionThenTypeZero) {
    const Model m = twoTypes();
    g_failures = 0;
    const auto before = check::setAssertHandler(&countFailure);
    const auto& t = m.type(2);
    const auto& d = m.derivedType(-1);
    check::setAssertHandler(before);
    EXPECT_EQ(g_failures, 2);
    EXPECT_EQ(&t, &m.types[0]);
    EXPECT_EQ(&d, &m.derived[0]);
}

}  // namespace
}  // namespace rc2d::physics
