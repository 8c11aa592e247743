// SPDX-License-Identifier: MIT
#include "sim/check/assert.h"

#include <atomic>
#include <cstdio>
#include <cstdlib>

namespace rc2d::check {
namespace {

void abortWithMessage(const AssertFailure& f) {
    // stderr, not the injected logger: the process is about to end and the logger may be what
    // broke.
    std::fprintf(stderr, "%s:%d: assertion '%s' failed: %s\n", f.file, f.line, f.condition,
                 f.message);
    std::abort();
}

// The one process-wide setting of rc2d: who hears a failed invariant. Atomic so that a test
// installing a handler does not race with checks on other threads.
std::atomic<AssertHandler> g_handler{&abortWithMessage};

}  // namespace

AssertHandler setAssertHandler(AssertHandler handler) {
    return g_handler.exchange(handler != nullptr ? handler : &abortWithMessage);
}

void assertFailed(const char* condition, const char* message, const char* file, int line) {
    g_handler.load()(AssertFailure{condition, message, file, line});
}

}  // namespace rc2d::check
