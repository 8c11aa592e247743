// SPDX-License-Identifier: MIT
#include "sim/params/player_type.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/params/formulas.h"
#include "sim/params/param_table.h"

namespace rc2d::params {

PlayerType PlayerType::defaultType(const ServerParams& sp) {
    PlayerType t;
    t.id = 0;
    t.player_speed_max = sp.player_speed_max;
    t.stamina_inc_max = sp.stamina_inc_max;
    t.player_decay = sp.player_decay;
    t.inertia_moment = sp.inertia_moment;
    t.dash_power_rate = sp.dash_power_rate;
    t.player_size = sp.player_size;
    t.kickable_margin = sp.kickable_margin;
    t.kick_rand = sp.kick_rand;
    t.extra_stamina = sp.extra_stamina;
    t.effort_max = sp.effort_init;
    t.effort_min = sp.effort_min;
    t.kick_power_rate = sp.kick_power_rate;
    t.foul_detect_probability = sp.foul_detect_probability;
    t.catchable_area_l_stretch = 1.0;
    t.dist_noise_rate = sp.dist_noise_rate;
    t.focus_dist_noise_rate = sp.focus_dist_noise_rate;
    t.land_dist_noise_rate = sp.land_dist_noise_rate;
    t.land_focus_dist_noise_rate = sp.land_focus_dist_noise_rate;
    return t;
}

double kickPowerRate(const PlayerType& type, double dir_diff_rad, double dist_ball) {
    return type.kick_power_rate *
           (1.0 - 0.25 * dir_diff_rad / std::numbers::pi - 0.25 * dist_ball / type.kickable_margin);
}

DerivedType deriveType(const ServerParams& sp, const PlayerType& type) {
    DerivedType d;
    d.kickable_area = kickableArea(sp, type);
    d.max_accel_per_dash = maxDashAccel(sp, type, type.effort_max);
    // Terminal displacement per cycle while dashing: v = a + decay*v  =>  v = a/(1-decay); the
    // server clamps the speed after the acceleration (MPObject::_inc), so cap at speed_max.
    // HeteroPlayer::HeteroPlayer accepts a type only if this value lies in
    // (player_speed_max_min - EPS, player_speed_max + EPS); it uses maxpower, not max_dash_power.
    d.speed_max_reached = dashPowerAccel(type, sp.maxpower, type.effort_max) / (1.0 - type.player_decay);
    d.real_speed_max = std::min(type.player_speed_max, d.speed_max_reached);
    d.catchable_area_l_max = sp.catchable_area_l * type.catchable_area_l_stretch;
    d.catchable_area_l_min = sp.catchable_area_l * (2.0 - type.catchable_area_l_stretch);
    d.catchable_area_max = std::hypot(d.catchable_area_l_max, sp.catchable_area_w * 0.5);
    return d;
}

const std::vector<ParamEntry<PlayerType>>& playerTypeTable() {
    // The order is the server's fixed print order of (player_type ...).
    static const std::vector<ParamEntry<PlayerType>> table = {
        {"id", &PlayerType::id, 7},
        {"player_speed_max", &PlayerType::player_speed_max, 7},
        {"stamina_inc_max", &PlayerType::stamina_inc_max, 7},
        {"player_decay", &PlayerType::player_decay, 7},
        {"inertia_moment", &PlayerType::inertia_moment, 7},
        {"dash_power_rate", &PlayerType::dash_power_rate, 7},
        {"player_size", &PlayerType::player_size, 7},
        {"kickable_margin", &PlayerType::kickable_margin, 7},
        {"kick_rand", &PlayerType::kick_rand, 7},
        {"extra_stamina", &PlayerType::extra_stamina, 7},
        {"effort_max", &PlayerType::effort_max, 7},
        {"effort_min", &PlayerType::effort_min, 7},
        {"kick_power_rate", &PlayerType::kick_power_rate, 14},
        {"foul_detect_probability", &PlayerType::foul_detect_probability, 14},
        {"catchable_area_l_stretch", &PlayerType::catchable_area_l_stretch, 14},
        {"unum_far_length", &PlayerType::unum_far_length, 18},
        {"unum_too_far_length", &PlayerType::unum_too_far_length, 18},
        {"team_far_length", &PlayerType::team_far_length, 18},
        {"team_too_far_length", &PlayerType::team_too_far_length, 18},
        {"player_max_observation_length", &PlayerType::player_max_observation_length, 18},
        {"ball_vel_far_length", &PlayerType::ball_vel_far_length, 18},
        {"ball_vel_too_far_length", &PlayerType::ball_vel_too_far_length, 18},
        {"ball_max_observation_length", &PlayerType::ball_max_observation_length, 18},
        {"flag_chg_far_length", &PlayerType::flag_chg_far_length, 18},
        {"flag_chg_too_far_length", &PlayerType::flag_chg_too_far_length, 18},
        {"flag_max_observation_length", &PlayerType::flag_max_observation_length, 18},
        {"dist_noise_rate", &PlayerType::dist_noise_rate, 19},
        {"focus_dist_noise_rate", &PlayerType::focus_dist_noise_rate, 19},
        {"land_dist_noise_rate", &PlayerType::land_dist_noise_rate, 19},
        {"land_focus_dist_noise_rate", &PlayerType::land_focus_dist_noise_rate, 19},
    };
    return table;
}

}  // namespace rc2d::params
