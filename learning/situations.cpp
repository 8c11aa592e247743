// SPDX-License-Identifier: MIT
#include "learning/situations.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "sim/params/player_params.h"
#include "sim/physics/rng.h"
#include "sim/pitch/dimensions.h"

namespace rc2d::learn {

namespace {

double round6(double v) {
    const double r = std::round(v * 1e6) / 1e6;
    return r == 0.0 ? 0.0 : r;  // no "-0"
}

/// True if the noise-free ball, moved as the benchmark definition states (pos += vel;
/// vel *= ball_decay), stays on the pitch (|x| <= 52.5, |y| <= 34) for `cycles` cycles.
bool ballStaysOnPitch(double x, double y, double vx, double vy, double decay, int cycles) {
    for (int i = 0; i < cycles; ++i) {
        x += vx;
        y += vy;
        vx *= decay;
        vy *= decay;
        if (std::abs(x) > pitch::kHalfLength || std::abs(y) > pitch::kHalfWidth) return false;
    }
    return true;
}

}  // namespace

std::vector<Situation> generateSituations(int count, std::uint64_t seed,
                                          const params::ServerParams& sp) {
    std::vector<Situation> out;
    out.reserve(static_cast<std::size_t>(std::max(0, count)));
    physics::Rng rng(seed);
    const double pi = geom::kPi;
    while (static_cast<int>(out.size()) < count) {
        Situation s;
        s.id = static_cast<std::int64_t>(out.size());
        // The draw order is part of the set's definition: body, player speed and direction,
        // ball distance and direction, ball speed and direction.
        s.player_body_dir = round6(geom::radToDeg(-rng.uniform(-pi, pi)));  // (-180, 180]
        const double pv = rng.uniform(0.0, 0.6);
        const double pa = rng.uniform(-pi, pi);
        const double bd = rng.uniform(3.0, 20.0);
        const double ba = rng.uniform(-pi, pi);
        const double bv = rng.uniform(0.0, 3.0);
        const double bva = rng.uniform(-pi, pi);
        s.player_x = 0.0;
        s.player_y = 0.0;
        s.player_vx = round6(pv * std::cos(pa));
        s.player_vy = round6(pv * std::sin(pa));
        s.ball_x = round6(bd * std::cos(ba));
        s.ball_y = round6(bd * std::sin(ba));
        s.ball_vx = round6(bv * std::cos(bva));
        s.ball_vy = round6(bv * std::sin(bva));
        s.stamina = sp.stamina_max;
        s.effort = sp.effort_init;
        s.recovery = sp.recover_init;
        if (!ballStaysOnPitch(s.ball_x, s.ball_y, s.ball_vx, s.ball_vy, sp.ball_decay, 60))
            continue;
        out.push_back(s);
    }
    return out;
}

std::string situationToJson(const Situation& s) {
    nlohmann::ordered_json j;
    j["id"] = s.id;
    putSituationState(j, s);
    const Situation d;
    if (s.player_type != d.player_type) j["player_type"] = s.player_type;
    if (s.stamina != d.stamina) j["stamina"] = s.stamina;
    if (s.effort != d.effort) j["effort"] = s.effort;
    if (s.recovery != d.recovery) j["recovery"] = s.recovery;
    return j.dump();
}

Result<SituationLine> situationFromJson(std::string_view line) {
    const auto j = nlohmann::json::parse(line, nullptr, /*allow_exceptions=*/false);
    if (j.is_discarded() || !j.is_object()) return Result<SituationLine>::error("not a JSON object");
    std::string error;  // the first problem found
    auto num = [&](const char* key, double& out, bool required) {
        const auto it = j.find(key);
        if (it == j.end()) {
            if (required && error.empty()) error = std::string("missing key '") + key + "'";
            return;
        }
        if (!it->is_number()) {
            if (error.empty()) error = std::string("key '") + key + "' is not a number";
            return;
        }
        out = it->get<double>();
    };
    SituationLine r;
    Situation& s = r.situation;
    double id = 0, type = 0;
    num("id", id, true);
    num("ball_x", s.ball_x, true);
    num("ball_y", s.ball_y, true);
    num("ball_vx", s.ball_vx, true);
    num("ball_vy", s.ball_vy, true);
    num("player_x", s.player_x, true);
    num("player_y", s.player_y, true);
    num("player_vx", s.player_vx, true);
    num("player_vy", s.player_vy, true);
    num("player_body_dir", s.player_body_dir, true);
    num("player_type", type, false);
    r.has_player_type = j.contains("player_type");
    num("stamina", s.stamina, false);
    num("effort", s.effort, false);
    num("recovery", s.recovery, false);
    if (!error.empty()) return Result<SituationLine>::error(error);
    // Integers where the benchmark defines integers; a player type outside the server's 18
    // would index past the model's types.
    if (id != std::floor(id) || std::abs(id) > 9.0e15)
        return Result<SituationLine>::error("key 'id' is not an integer");
    if (const int types = params::PlayerParams{}.player_types;
        type != std::floor(type) || type < 0 || type >= types)
        return Result<SituationLine>::error("key 'player_type' must be an integer in 0.." +
                                            std::to_string(types - 1));
    s.id = static_cast<std::int64_t>(id);
    s.player_type = static_cast<int>(type);
    return r;
}

Result<SituationSet> readSituations(const std::string& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        return Error("is a directory, not a situations file (JSON Lines)").inFile(path);
    std::ifstream in(path);
    if (!in) return Error("cannot open").inFile(path);
    SituationSet set;
    std::string line;
    std::size_t n = 0;
    while (std::getline(in, line)) {
        ++n;
        if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
        auto p = situationFromJson(line);
        if (!p) return Error::atLine(n, p.message()).inFile(path);
        set.situations.push_back(p->situation);
        set.has_player_type.push_back(p->has_player_type);
    }
    if (in.bad()) return Error::atLine(n + 1, "read error").inFile(path);
    if (set.situations.empty()) return Error("no situations (the file is empty)").inFile(path);
    return set;
}

Status writeSituations(const std::string& path, const std::vector<Situation>& situations) {
    std::ofstream out(path);
    if (!out) return Error("cannot open for writing").inFile(path);
    for (const auto& s : situations) out << situationToJson(s) << '\n';
    out.flush();
    if (!out) return Error("write failed").inFile(path);
    return {};
}

}  // namespace rc2d::learn
