// SPDX-License-Identifier: MIT
#include "net/protocol/trainer_commands.h"

#include <cmath>
#include <cstdio>

namespace rc2d::net::trainer {
namespace {

/// Fixed notation, 10 decimals ("%.10f"); -0 printed as 0 so the text does not depend on the
/// sign of a zero.
void appendFixed(std::string& out, double v) {
    if (!std::isfinite(v)) v = 0.0;
    if (v == 0.0) v = 0.0;
    char buf[64];
    const int n = std::snprintf(buf, sizeof buf, "%.10f", v);
    out.append(buf, static_cast<std::size_t>(n));
}

struct Writer {
    std::string& out;
    void operator()(const Init& c) const {
        out += "(init (version " + std::to_string(c.version) + "))";
    }
    void operator()(const Eye& c) const { out += c.on ? "(eye on)" : "(eye off)"; }
    void operator()(const Ear& c) const { out += c.on ? "(ear on)" : "(ear off)"; }
    void operator()(const ChangeMode& c) const { out += "(change_mode " + c.mode + ")"; }
    void operator()(const MoveBall& c) const {
        out += "(move (ball) ";
        appendFixed(out, c.x);
        out += ' ';
        appendFixed(out, c.y);
        if (c.vx && c.vy) {
            out += " 0 ";
            appendFixed(out, *c.vx);
            out += ' ';
            appendFixed(out, *c.vy);
        }
        out += ')';
    }
    void operator()(const MovePlayer& c) const {
        out += "(move (player " + c.team + ' ' + std::to_string(c.unum) + ") ";
        for (double v : {c.x, c.y, c.body_deg, c.vx}) {
            appendFixed(out, v);
            out += ' ';
        }
        appendFixed(out, c.vy);
        out += ')';
    }
    void operator()(const Recover&) const { out += "(recover)"; }
    void operator()(const ChangePlayerType& c) const {
        out += "(change_player_type " + c.team + ' ' + std::to_string(c.unum) + ' ' +
               std::to_string(c.type) + ')';
    }
    void operator()(const Look&) const { out += "(look)"; }
    void operator()(const Done&) const { out += "(done)"; }
};

}  // namespace

std::string toString(const Command& command) {
    std::string out;
    std::visit(Writer{out}, command);
    return out;
}

}  // namespace rc2d::net::trainer
