// SPDX-License-Identifier: MIT
// Landmark positions of rcssserver's default landmark file (landmarkreader.cpp defaults, as
// listed in rcssserver-model.md §8.3; spot-checked against see output there).
#include "sim/pitch/landmarks.h"

#include <array>
#include <charconv>
#include <string>
#include "sim/pitch/dimensions.h"

namespace rc2d::wm {

namespace {

constexpr double kHalfLength = pitch::kHalfLength;
constexpr double kHalfWidth = pitch::kHalfWidth;
constexpr double kGoalHalfWidth = 7.01;    // (f g x t|b): goal_width/2 as printed by the server
constexpr double kPenaltyX = pitch::kHalfLength - pitch::kPenaltyAreaLength;  // 36
constexpr double kPenaltyY = pitch::kPenaltyAreaWidth / 2.0;                  // 20.16
constexpr double kOutside = pitch::kMargin;  // the outer flags sit 5 m beyond the lines

/// Splits "f t l 30" into words; at most 4 words, anything longer is not a landmark.
struct Words {
    std::array<std::string_view, 5> w{};
    int n = 0;
};

Words split(std::string_view s) {
    Words out;
    std::size_t i = 0;
    while (i < s.size() && out.n < 5) {
        while (i < s.size() && s[i] == ' ') ++i;
        const std::size_t start = i;
        while (i < s.size() && s[i] != ' ') ++i;
        if (i > start) out.w[out.n++] = s.substr(start, i - start);
    }
    return out;
}

std::optional<int> number(std::string_view s) {
    int v = 0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    if (r.ec != std::errc() || r.ptr != s.data() + s.size()) return std::nullopt;
    return v;
}

double sideX(std::string_view s) { return s == "l" ? -1.0 : 1.0; }
double sideY(std::string_view s) { return s == "t" ? -1.0 : 1.0; }
bool isLR(std::string_view s) { return s == "l" || s == "r"; }
bool isTB(std::string_view s) { return s == "t" || s == "b"; }

}  // namespace

std::optional<Vec2> worldLandmarkPosition(std::string_view name) {
    const Words w = split(name);
    if (w.n < 2 || w.n > 4) return std::nullopt;
    if (w.w[0] == "g") {
        if (w.n == 2 && isLR(w.w[1])) return Vec2{sideX(w.w[1]) * kHalfLength, 0.0};
        return std::nullopt;
    }
    if (w.w[0] != "f") return std::nullopt;
    const std::string_view a = w.w[1];
    if (a == "c") {
        if (w.n == 2) return Vec2{0.0, 0.0};
        if (w.n == 3 && isTB(w.w[2])) return Vec2{0.0, sideY(w.w[2]) * kHalfWidth};
        return std::nullopt;
    }
    if (a == "g" || a == "p") {  // goal posts and penalty-area corners: f g l t, f p r c
        if (w.n != 4 || !isLR(w.w[2])) return std::nullopt;
        const double x = sideX(w.w[2]) * (a == "g" ? kHalfLength : kPenaltyX);
        const double y = a == "g" ? kGoalHalfWidth : kPenaltyY;
        if (w.w[3] == "c" && a == "p") return Vec2{x, 0.0};
        if (isTB(w.w[3])) return Vec2{x, sideY(w.w[3]) * y};
        return std::nullopt;
    }
    if (isTB(a)) {  // touch-line flags 5 m outside: f t 0, f t l 30, f b r 10
        const double y = sideY(a) * (kHalfWidth + kOutside);
        if (w.n == 3 && w.w[2] == "0") return Vec2{0.0, y};
        if (w.n == 4 && isLR(w.w[2])) {
            const auto n = number(w.w[3]);
            if (n && *n >= 10 && *n <= 50 && *n % 10 == 0) return Vec2{sideX(w.w[2]) * *n, y};
        }
        return std::nullopt;
    }
    if (isLR(a)) {
        const double x = sideX(a);
        if (w.n == 3 && isTB(w.w[2])) return Vec2{x * kHalfLength, sideY(w.w[2]) * kHalfWidth};
        if (w.n == 3 && w.w[2] == "0") return Vec2{x * (kHalfLength + kOutside), 0.0};
        if (w.n == 4 && isTB(w.w[2])) {  // goal-line flags 5 m behind: f l t 30
            const auto n = number(w.w[3]);
            if (n && (*n == 10 || *n == 20 || *n == 30))
                return Vec2{x * (kHalfLength + kOutside), sideY(w.w[2]) * *n};
        }
    }
    return std::nullopt;
}

std::optional<Vec2> Landmarks::position(std::string_view name) const {
    auto p = worldLandmarkPosition(name);
    if (p && right_) *p = -*p;
    return p;
}

Line Landmarks::ownFrame(Line seen) const {
    if (!right_) return seen;
    switch (seen) {
        case Line::Left: return Line::Right;
        case Line::Right: return Line::Left;
        case Line::Top: return Line::Bottom;
        case Line::Bottom: return Line::Top;
    }
    return seen;
}

double Landmarks::outwardNormalRad(Line own) {
    switch (own) {
        case Line::Right: return 0.0;
        case Line::Left: return geom::kPi;
        case Line::Top: return -geom::kPi / 2.0;
        case Line::Bottom: return geom::kPi / 2.0;
    }
    return 0.0;
}

double Landmarks::beyond(Line own, Vec2 p) {
    switch (own) {
        case Line::Right: return p.x - kHalfLength;
        case Line::Left: return -kHalfLength - p.x;
        case Line::Top: return -kHalfWidth - p.y;
        case Line::Bottom: return p.y - kHalfWidth;
    }
    return 0.0;
}

}  // namespace rc2d::wm
