// SPDX-License-Identifier: MIT
#include "team/formation.h"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <tuple>

#include <toml++/toml.h>

#include "team/formation_default.h"

namespace rc2d::team {
namespace {

Error roleErr(int idx, const std::string& what) {
    return Error("role " + std::to_string(idx + 1) + ": " + what);
}

Result<Vec2> readVec(const toml::node* n, const std::string& where) {
    const auto* arr = n ? n->as_array() : nullptr;
    if (!arr || arr->size() != 2) return Error(where + " must be an array of two numbers");
    const auto x = (*arr)[0].value<double>();
    const auto y = (*arr)[1].value<double>();
    if (!x || !y) return Error(where + " must hold numbers");
    return Vec2{*x, *y};
}

}  // namespace

const Formation& Formation::defaultFormation() {
    // Parsed once from the compiled-in copy of config/formation.toml (it is valid: a unit test
    // loads it).
    static const Formation f = [] {
        auto r = fromToml(kDefaultFormationToml);
        return std::move(r.value());
    }();
    return f;
}

Result<Formation> Formation::fromToml(std::string_view text) {
    toml::table doc;
    try {
        // Start-up only: toml++ reports errors by exception; nothing here runs in the cycle.
        doc = toml::parse(text);
    } catch (const toml::parse_error& e) {
        std::ostringstream os;
        os << "formation: " << e.description() << " at line " << e.source().begin.line;
        return Error(os.str());
    }
    Formation f;
    f.name_ = doc["name"].value_or<std::string>("unnamed");
    const bool mirror = doc["mirror"].value_or(false);
    const auto* roles = doc["role"].as_array();
    if (!roles || roles->size() != 11) return Error("formation: need exactly 11 [[role]]");
    for (int i = 0; i < 11; ++i) {
        const auto* t = (*roles)[static_cast<size_t>(i)].as_table();
        if (!t) return roleErr(i, "not a table");
        Role r;
        const std::string kind = (*t)["kind"].value_or<std::string>("");
        if (kind == "goalie") r.kind = RoleKind::Goalie;
        else if (kind == "defender") r.kind = RoleKind::Defender;
        else if (kind == "midfielder") r.kind = RoleKind::Midfielder;
        else if (kind == "forward") r.kind = RoleKind::Forward;
        else return roleErr(i, "unknown kind '" + kind + "'");
        r.pair = (*t)["pair"].value_or(i + 1);
        if (r.pair < 1 || r.pair > 11) return roleErr(i, "pair must be a unum 1..11");
        auto k = readVec((*t)["kickoff"].node(), roleErr(i, "'kickoff'").message);
        if (!k) return k.error();
        r.kickoff = *k;
        if (r.kickoff.x > 0.0) return roleErr(i, "kickoff x > 0");
        f.roles_[static_cast<size_t>(i)] = r;
    }
    if (f.roles_[0].kind != RoleKind::Goalie) return Error("role 1 must be the goalie");
    for (int i = 0; i < 11; ++i) {
        const int p = f.roles_[static_cast<size_t>(i)].pair;
        if (f.roles_[static_cast<size_t>(p - 1)].pair != i + 1) {
            return roleErr(i, "pair " + std::to_string(p) + " does not pair back");
        }
    }
    for (const auto& [key, dst, required] :
         {std::tuple<const char*, SampleSet*, bool>{"sample", &f.defence_, true},
          {"attack", &f.attack_, false}}) {
        const auto* samples = doc[key].as_array();
        if (!samples && !required) continue;
        if (!samples || samples->size() < 3) {
            return Error("formation: need at least 3 [[" + std::string(key) + "]]");
        }
        for (size_t s = 0; s < samples->size(); ++s) {
            const std::string where = std::string(key) + " " + std::to_string(s + 1);
            const auto* t = (*samples)[s].as_table();
            if (!t) return Error(where + ": not a table");
            FormationSample fs;
            auto b = readVec((*t)["ball"].node(), where + ": 'ball'");
            if (!b) return b.error();
            fs.ball = *b;
            const auto* pos = (*t)["pos"].as_array();
            if (!pos || pos->size() != 11) return Error(where + ": 'pos' must hold 11 [x, y] pairs");
            for (size_t i = 0; i < 11; ++i) {
                auto p = readVec(pos->get(i), where + ": pos " + std::to_string(i + 1));
                if (!p) return p.error();
                fs.slots[i] = *p;
            }
            dst->samples.push_back(fs);
            if (mirror && fs.ball.y > 1e-9) {
                FormationSample m;
                m.ball = {fs.ball.x, -fs.ball.y};
                for (size_t i = 0; i < 11; ++i) {
                    const Vec2 q = fs.slots[static_cast<size_t>(f.roles_[i].pair - 1)];
                    m.slots[i] = {q.x, -q.y};
                }
                dst->samples.push_back(m);
            }
        }
        std::vector<Vec2> balls;
        for (const auto& s : dst->samples) balls.push_back(s.ball);
        auto tri = std::make_shared<const Delaunay>(balls);
        if (!tri->valid()) {
            return Error("formation: the [[" + std::string(key) +
                         "]] ball positions cannot be triangulated (duplicates, or all on one line)");
        }
        dst->triangulation = std::move(tri);
    }
    return f;
}

Result<Formation> Formation::load(const std::string& path) {
    std::ifstream in(path);
    if (!in) return Error("cannot open formation file " + path);
    std::stringstream ss;
    ss << in.rdbuf();
    auto r = fromToml(ss.str());
    if (!r) return Error(path + ": " + r.message());
    return r;
}

const Role& Formation::role(int unum) const {
    return roles_[static_cast<size_t>(std::clamp(unum, 1, 11) - 1)];
}

std::array<Vec2, 11> Formation::positions(Vec2 ball, Situation sit) const {
    std::array<Vec2, 11> out{};
    const SampleSet& set = this->set(sit);
    const auto w = set.triangulation->weights(ball);
    for (int k = 0; k < 3; ++k) {
        const auto& s = set.samples[static_cast<size_t>(w.index[static_cast<size_t>(k)])];
        const double wk = w.weight[static_cast<size_t>(k)];
        for (size_t i = 0; i < 11; ++i) out[i] += s.slots[i] * wk;
    }
    for (auto& p : out) {
        p.x = std::clamp(p.x, -52.0, 52.0);
        p.y = std::clamp(p.y, -33.0, 33.0);
    }
    return out;
}

Vec2 Formation::position(int unum, Vec2 ball, Situation sit) const {
    return positions(ball, sit)[static_cast<size_t>(std::clamp(unum, 1, 11) - 1)];
}

Vec2 Formation::kickoffPosition(int unum) const {
    Vec2 p = role(unum).kickoff;
    p.x = std::min(p.x, -0.1);
    return p;
}

}  // namespace rc2d::team
