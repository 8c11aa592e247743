// SPDX-License-Identifier: MIT
#pragma once

// Loading of the real-server captures in tests/data for the protocol tests.

#include <string>
#include <vector>

namespace rc2d::net::testing {

/// One received datagram: its text and where it came from ("file:line").
struct Received {
    std::string text;
    std::string where;
};

/// Every server -> player datagram of the stream and handshake captures: R lines of
/// stream/*_merged.txt (via *_merged.dir.txt), stream/*_recv.txt, handshake/*_after.txt and
/// the player/goalie/online_coach/trainer handshakes.
std::vector<Received> allReceived();
/// Lines of a file under tests/data.
std::vector<std::string> readLines(const std::string& rel);
/// The physics traces' verbatim fullstate_after strings and other messages ("msgs").
std::vector<Received> physicsMessages();

}  // namespace rc2d::net::testing
