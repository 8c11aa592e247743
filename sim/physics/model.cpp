// SPDX-License-Identifier: MIT
#include "sim/physics/model.h"

#include <utility>

#include "sim/physics/formulas.h"

namespace rc2d::physics {

namespace {

// Weather::init(): fixed wind from wind_force/wind_dir unless wind_none; wind_random needs a
// start-up draw the model cannot reproduce, so it is treated as no wind (documented in model.h).
void setWind(Model& m) {
    const auto& sp = m.server;
    if (sp.wind_none || sp.wind_random) {
        m.wind = {};
        m.wind_rand = 0.0;
        return;
    }
    m.wind = geom::Vec2::polar(sp.wind_force, sp.wind_dir * kDeg2Rad);
    m.wind_rand = sp.wind_rand;
}

}  // namespace

Model Model::withDefaultType(const params::ServerParams& sp) {
    return withTypes(sp, {params::PlayerType::defaultType(sp)});
}

Model Model::withTypes(const params::ServerParams& sp, std::vector<params::PlayerType> types) {
    Model m;
    m.server = sp;
    m.types = std::move(types);
    if (m.types.empty()) m.types.push_back(params::PlayerType::defaultType(sp));
    m.derived.reserve(m.types.size());
    for (const auto& t : m.types) m.derived.push_back(params::deriveType(sp, t));
    setWind(m);
    return m;
}

Model Model::noiseFree() const {
    params::ServerParams sp = server;
    sp.ball_rand = 0.0;
    sp.player_rand = 0.0;
    sp.kick_rand = 0.0;
    sp.wind_rand = 0.0;
    sp.wind_none = true;
    auto types_copy = types;
    for (auto& t : types_copy) t.kick_rand = 0.0;
    return withTypes(sp, std::move(types_copy));
}

}  // namespace rc2d::physics
