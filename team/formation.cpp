// SPDX-License-Identifier: MIT
#include "team/formation.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include <toml++/toml.h>

namespace rc2d::team {
namespace {

Role makeRole(RoleKind k, Vec2 home, Vec2 kickoff, Vec2 att, double min_x, double max_x) {
    Role r;
    r.kind = k;
    r.home = home;
    r.kickoff = kickoff;
    r.attraction = att;
    r.min_x = min_x;
    r.max_x = max_x;
    return r;
}

std::variant<Vec2, std::string> readVec(const toml::table& t, std::string_view key, int idx) {
    const auto* arr = t[key].as_array();
    if (!arr || arr->size() != 2) {
        return "role " + std::to_string(idx + 1) + ": '" + std::string(key) +
               "' must be an array of two numbers";
    }
    const auto x = (*arr)[0].value<double>();
    const auto y = (*arr)[1].value<double>();
    if (!x || !y) {
        return "role " + std::to_string(idx + 1) + ": '" + std::string(key) +
               "' must hold numbers";
    }
    return Vec2{*x, *y};
}

}  // namespace

Formation Formation::defaultFormation() {
    // Keep in step with config/formation.toml (a unit test compares the two).
    Formation f;
    f.name_ = "433";
    using K = RoleKind;
    f.roles_ = {
        makeRole(K::Goalie, {-50, 0}, {-50, 0}, {0.05, 0.1}, -52, -42),
        makeRole(K::Defender, {-24, -18}, {-22, -20}, {0.5, 0.3}, -47, 12),
        makeRole(K::Defender, {-27, -6}, {-24, -6}, {0.5, 0.2}, -48, 5),
        makeRole(K::Defender, {-27, 6}, {-24, 6}, {0.5, 0.2}, -48, 5),
        makeRole(K::Defender, {-24, 18}, {-22, 20}, {0.5, 0.3}, -47, 12),
        makeRole(K::Midfielder, {-13, 0}, {-13, 0}, {0.55, 0.35}, -42, 25),
        makeRole(K::Midfielder, {-5, -14}, {-10, -12}, {0.6, 0.4}, -36, 35),
        makeRole(K::Midfielder, {-5, 14}, {-10, 12}, {0.6, 0.4}, -36, 35),
        makeRole(K::Forward, {8, -20}, {-2, -18}, {0.6, 0.35}, -20, 48),
        makeRole(K::Forward, {10, 0}, {-0.4, 0}, {0.6, 0.3}, -15, 48),
        makeRole(K::Forward, {8, 20}, {-2, 18}, {0.6, 0.35}, -20, 48),
    };
    return f;
}

std::variant<Formation, std::string> Formation::fromToml(std::string_view text) {
    toml::table doc;
    try {
        // Start-up only: toml++ reports errors by exception; nothing here runs in the cycle.
        doc = toml::parse(text);
    } catch (const toml::parse_error& e) {
        std::ostringstream os;
        os << "formation: " << e.description() << " at line " << e.source().begin.line;
        return os.str();
    }
    Formation f;
    f.name_ = doc["name"].value_or<std::string>("unnamed");
    const auto* roles = doc["role"].as_array();
    if (!roles || roles->size() != 11) return std::string("formation: need exactly 11 [[role]]");
    for (int i = 0; i < 11; ++i) {
        const auto* t = (*roles)[static_cast<size_t>(i)].as_table();
        if (!t) return "role " + std::to_string(i + 1) + ": not a table";
        Role r;
        const std::string kind = (*t)["kind"].value_or<std::string>("");
        if (kind == "goalie") r.kind = RoleKind::Goalie;
        else if (kind == "defender") r.kind = RoleKind::Defender;
        else if (kind == "midfielder") r.kind = RoleKind::Midfielder;
        else if (kind == "forward") r.kind = RoleKind::Forward;
        else return "role " + std::to_string(i + 1) + ": unknown kind '" + kind + "'";
        for (auto [key, dst] : {std::pair<std::string_view, Vec2*>{"home", &r.home},
                                {"kickoff", &r.kickoff},
                                {"attraction", &r.attraction}}) {
            auto v = readVec(*t, key, i);
            if (auto* err = std::get_if<std::string>(&v)) return *err;
            *dst = std::get<Vec2>(v);
        }
        r.min_x = (*t)["min_x"].value_or(-52.5);
        r.max_x = (*t)["max_x"].value_or(52.5);
        if (r.min_x > r.max_x) return "role " + std::to_string(i + 1) + ": min_x > max_x";
        if (r.kickoff.x > 0.0) return "role " + std::to_string(i + 1) + ": kickoff x > 0";
        f.roles_[static_cast<size_t>(i)] = r;
    }
    if (f.roles_[0].kind != RoleKind::Goalie) return std::string("role 1 must be the goalie");
    return f;
}

std::variant<Formation, std::string> Formation::load(const std::string& path) {
    std::ifstream in(path);
    if (!in) return "cannot open formation file " + path;
    std::stringstream ss;
    ss << in.rdbuf();
    auto r = fromToml(ss.str());
    if (auto* err = std::get_if<std::string>(&r)) return path + ": " + *err;
    return r;
}

const Role& Formation::role(int unum) const {
    return roles_[static_cast<size_t>(std::clamp(unum, 1, 11) - 1)];
}

Vec2 Formation::position(int unum, Vec2 ball) const {
    const Role& r = role(unum);
    Vec2 p{r.home.x + r.attraction.x * ball.x, r.home.y + r.attraction.y * ball.y};
    p.x = std::clamp(p.x, r.min_x, r.max_x);
    p.y = std::clamp(p.y, -32.0, 32.0);
    return p;
}

Vec2 Formation::kickoffPosition(int unum) const {
    Vec2 p = role(unum).kickoff;
    p.x = std::min(p.x, -0.1);
    return p;
}

}  // namespace rc2d::team
