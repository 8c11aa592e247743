// SPDX-License-Identifier: MIT
// libFuzzer target for net/protocol: every parser on arbitrary bytes, with invariants that
// abort (and so count as crashes): error positions inside the input, and parsed commands that
// serialise and re-parse to the same value.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "net/protocol/commands.h"
#include "net/protocol/parser.h"
#include "sim/params/param_io.h"

namespace {

void check(bool ok) {
    if (!ok) std::abort();
}

void checkError(const rc2d::Error& e, std::size_t size) {
    check(e.pos.has_value() && *e.pos <= size);
    check(!e.message.empty());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace rc2d::net;
    const std::string_view text(reinterpret_cast<const char*>(data), size);

    const auto msg = parseServerMessage(text);
    if (!msg.ok()) checkError(msg.error(), size);

    See see;
    if (const auto e = parseSeeInto(text, see); !e) checkError(e.error(), size);
    SenseBody sb;
    if (const auto e = parseSenseBodyInto(text, sb); !e) checkError(e.error(), size);
    (void)parseRefereeMessage(text);

    rc2d::params::ServerParams sp;
    const auto rep = rc2d::params::parseServerParamMessage(text, sp);
    if (!rep) check(rep.error().pos.has_value() && *rep.error().pos <= size);

    for (auto grammar : {CommandGrammar::Player, CommandGrammar::InitPort}) {
        const auto cmds = parseCommands(text, grammar);
        if (!cmds.ok()) {
            checkError(cmds.error(), size);
            continue;
        }
        const std::string again = serializeCommands(*cmds);
        const auto back = parseCommands(again, grammar);
        check(back.ok());
        check(*back == *cmds);
    }
    return 0;
}
