// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <vector>

#include "sim/geom/vec2.h"
#include "sim/params/player_type.h"
#include "sim/params/server_params.h"
#include "sim/check/assert.h"

namespace rc2d::physics {

/// The constant part of the simulation (MuJoCo's mjModel): server parameters and the player
/// types, with each type's derived values computed once. Passed to every physics function.
struct Model {
    params::ServerParams server = params::ServerParams::v19Defaults();
    std::vector<params::PlayerType> types;       ///< index = type id
    std::vector<params::DerivedType> derived;    ///< derived[i] belongs to types[i]
    /// Weather::init(): the wind vector polar(wind_force, wind_dir) and its random part.
    /// wind_none gives zero; wind_random (a start-up draw in the server) is not modelled and
    /// also gives zero. MPObject::wind() is skipped entirely while wind_rand < 1e-10.
    geom::Vec2 wind;
    double wind_rand = 0.0;

    /// The type with index `i` (a player's type_index). Every producer of a type index clamps
    /// it into the table when it learns the type (world model, perception, situations), so an
    /// index outside is an invariant violation: RC2D_ASSERT, then type 0 (never a throw).
    const params::PlayerType& type(int i) const { return types[checkedIndex(i)]; }
    /// The derived values of the type with index `i` (as type()).
    const params::DerivedType& derivedType(int i) const { return derived[checkedIndex(i)]; }

    /// Model with only type 0 from the given server parameters.
    static Model withDefaultType(const params::ServerParams& sp);
    /// Model from explicit types (e.g. the 18 (player_type ...) lines of a handshake).
    static Model withTypes(const params::ServerParams& sp, std::vector<params::PlayerType> types);
    /// A copy with every noise source off (ball_rand = player_rand = kick_rand = 0, wind off,
    /// every type's kick_rand 0): the benchmark's noise-free setting.
    Model noiseFree() const;

private:
    std::size_t checkedIndex(int i) const {
        const bool inside = i >= 0 && static_cast<std::size_t>(i) < types.size();
        RC2D_ASSERT(inside, "player type index outside the model's types");
        return inside ? static_cast<std::size_t>(i) : 0;
    }
};

/// A noise-free copy of a model (Model::noiseFree), rebuilt only when the source model changes
/// (another object, or its player types arrived): planners keep one to plan without drawing
/// noise while the world they act in is noisy. The source must outlive the cache's result.
class NoiseFreeCache {
public:
    const Model& of(const Model& source) {
        if (source_ != &source || copy_.types.size() != source.types.size()) {
            copy_ = source.noiseFree();
            source_ = &source;
        }
        return copy_;
    }

private:
    const Model* source_ = nullptr;
    Model copy_;
};

}  // namespace rc2d::physics
