// SPDX-License-Identifier: MIT
#include "net/protocol/landmarks.h"

#include <array>
#include <string>
#include <vector>

namespace rc2d::net {
namespace {

constexpr double kHalfLength = 52.5;  // PITCH_LENGTH / 2
constexpr double kHalfWidth = 34.0;   // PITCH_WIDTH / 2
constexpr double kOut = 5.0;          // FIELD_BUFFER: the outer flags
constexpr double kGoalHalf = 7.01;    // goal_width / 2
constexpr double kPenaltyX = 36.0;    // 52.5 - PENALTY_AREA_LENGTH (16.5)
constexpr double kPenaltyY = 20.16;   // PENALTY_AREA_WIDTH / 2

std::vector<std::string> makeNames() {
    std::vector<std::string> n = {"f c", "f c t", "f c b", "f l t", "f l b", "f r t", "f r b",
                                  "g l", "g r", "f g l t", "f g l b", "f g r t", "f g r b",
                                  "f p l t", "f p l c", "f p l b", "f p r t", "f p r c", "f p r b",
                                  "f t 0", "f b 0", "f l 0", "f r 0"};
    for (const char* side : {"l", "r"}) {
        for (int d = 10; d <= 50; d += 10) {
            n.push_back(std::string("f t ") + side + " " + std::to_string(d));
            n.push_back(std::string("f b ") + side + " " + std::to_string(d));
        }
    }
    for (const char* end : {"l", "r"}) {
        for (int d = 10; d <= 30; d += 10) {
            n.push_back(std::string("f ") + end + " t " + std::to_string(d));
            n.push_back(std::string("f ") + end + " b " + std::to_string(d));
        }
    }
    return n;
}

geom::Vec2 positionOf(const std::string& s) {
    if (s == "f c") return {0, 0};
    if (s == "f c t") return {0, -kHalfWidth};
    if (s == "f c b") return {0, kHalfWidth};
    if (s == "f l t") return {-kHalfLength, -kHalfWidth};
    if (s == "f l b") return {-kHalfLength, kHalfWidth};
    if (s == "f r t") return {kHalfLength, -kHalfWidth};
    if (s == "f r b") return {kHalfLength, kHalfWidth};
    if (s == "g l") return {-kHalfLength, 0};
    if (s == "g r") return {kHalfLength, 0};
    if (s.rfind("f g ", 0) == 0)
        return {s[4] == 'l' ? -kHalfLength : kHalfLength, s[6] == 't' ? -kGoalHalf : kGoalHalf};
    if (s.rfind("f p ", 0) == 0) {
        const double y = s[6] == 't' ? -kPenaltyY : s[6] == 'b' ? kPenaltyY : 0.0;
        return {s[4] == 'l' ? -kPenaltyX : kPenaltyX, y};
    }
    // "f t 0", "f t l 10", "f b r 50": along the touch lines, 5 m outside.
    if (s[2] == 't' || s[2] == 'b') {
        const double y = s[2] == 't' ? -(kHalfWidth + kOut) : kHalfWidth + kOut;
        if (s.size() == 5) return {0, y};
        const double d = std::stod(s.substr(6));
        return {s[4] == 'l' ? -d : d, y};
    }
    // "f l 0", "f r t 20": behind the goal lines, 5 m outside.
    const double x = s[2] == 'l' ? -(kHalfLength + kOut) : kHalfLength + kOut;
    if (s.size() == 5) return {x, 0};
    const double d = std::stod(s.substr(6));
    return {x, s[4] == 't' ? -d : d};
}

struct Table {
    std::vector<std::string> names;
    std::vector<Landmark> marks;
    Table() : names(makeNames()) {
        marks.reserve(names.size());
        for (const auto& n : names) marks.push_back({n, positionOf(n)});
    }
};

const Table& table() {
    static const Table t;
    return t;
}

}  // namespace

std::span<const Landmark> allLandmarks() { return table().marks; }

std::optional<geom::Vec2> landmarkPosition(std::string_view name) {
    for (const auto& m : table().marks)
        if (m.name == name) return m.pos;
    return std::nullopt;
}

std::optional<double> lineCoordinate(char which) {
    switch (which) {
        case 'l': return -kHalfLength;
        case 'r': return kHalfLength;
        case 't': return -kHalfWidth;
        case 'b': return kHalfWidth;
        default: return std::nullopt;
    }
}

}  // namespace rc2d::net
