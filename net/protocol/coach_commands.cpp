// SPDX-License-Identifier: MIT
#include "net/protocol/coach_commands.h"

namespace rc2d::net::olcoach {
namespace {

struct Writer {
    std::string& out;
    void operator()(const Init& c) const {
        out += "(init " + c.team + " (version " + std::to_string(c.version) + "))";
    }
    void operator()(const ChangePlayerType& c) const {
        out += "(change_player_type " + std::to_string(c.unum) + ' ' + std::to_string(c.type) + ')';
    }
    void operator()(const Eye& c) const { out += c.on ? "(eye on)" : "(eye off)"; }
    void operator()(const Done&) const { out += "(done)"; }
    void operator()(const Bye&) const { out += "(bye)"; }
};

}  // namespace

std::string toString(const Command& command) {
    std::string out;
    std::visit(Writer{out}, command);
    return out;
}

}  // namespace rc2d::net::olcoach
