// SPDX-License-Identifier: MIT
#pragma once

// RC2D_ASSERT(condition, message): an invariant check that is on in every build type. A failure
// goes to the installed handler; the default one prints the failure to stderr and aborts. Tests
// install their own (setAssertHandler) to see a failure instead of dying; if a handler returns,
// execution continues after the assertion.

namespace rc2d::check {

/// One failed assertion: the condition as written, the message, where it stands.
struct AssertFailure {
    const char* condition;
    const char* message;
    const char* file;
    int line;
};

using AssertHandler = void (*)(const AssertFailure& failure);

/// Installs `handler` (nullptr: the default) and returns the one it replaces.
AssertHandler setAssertHandler(AssertHandler handler);
/// Hands the failure to the installed handler. Called by RC2D_ASSERT only.
void assertFailed(const char* condition, const char* message, const char* file, int line);

}  // namespace rc2d::check

#define RC2D_ASSERT(condition, message)                                                 \
    ((condition) ? static_cast<void>(0)                                                 \
                 : ::rc2d::check::assertFailed(#condition, message, __FILE__, __LINE__))
