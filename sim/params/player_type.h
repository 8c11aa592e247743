// SPDX-License-Identifier: MIT
#pragma once

#include "sim/params/server_params.h"

namespace rc2d::params {

/// One heterogeneous player type as the server sends it in (player_type ...). Field names are
/// the server's keys. Defaults are type 0 under rcssserver 19.0.0's default parameters.
struct PlayerType {
    int id = 0;
    double player_speed_max = 1.05;        ///< m/cycle
    double stamina_inc_max = 45.0;         ///< stamina units/cycle
    double player_decay = 0.4;             ///< velocity factor per cycle
    double inertia_moment = 5.0;           ///< turn damping (dimensionless)
    double dash_power_rate = 0.006;        ///< (m/cycle^2) per power unit
    double player_size = 0.3;              ///< m
    double kickable_margin = 0.7;          ///< m
    double kick_rand = 0.1;                ///< kick noise factor
    double extra_stamina = 50.0;           ///< stamina units
    double effort_max = 1.0;
    double effort_min = 0.6;
    double kick_power_rate = 0.027;        ///< (m/cycle^2) per power unit
    double foul_detect_probability = 0.5;
    double catchable_area_l_stretch = 1.0;
    double unum_far_length = 20.0;         ///< m
    double unum_too_far_length = 40.0;     ///< m
    double team_far_length = 125.096;      ///< m
    double team_too_far_length = 125.096;  ///< m
    double player_max_observation_length = 125.096;  ///< m
    double ball_vel_far_length = 20.0;     ///< m
    double ball_vel_too_far_length = 40.0; ///< m
    double ball_max_observation_length = 125.096;  ///< m
    double flag_chg_far_length = 20.0;     ///< m
    double flag_chg_too_far_length = 40.0; ///< m
    double flag_max_observation_length = 125.096;  ///< m
    double dist_noise_rate = 0.0125;
    double focus_dist_noise_rate = 0.0125;
    double land_dist_noise_rate = 0.00125;
    double land_focus_dist_noise_rate = 0.00125;

    /// Type 0 under the given server parameters (heteroplayer.cpp: the default type copies
    /// the server's player_* values).
    static PlayerType defaultType(const ServerParams& sp);
};

/// Values every module derives from a type; computed in exactly one place (derived_type.cpp).
struct DerivedType {
    double kickable_area = 0.0;          ///< m, player_size + kickable_margin + ball_size
    double real_speed_max = 0.0;         ///< m/cycle reached by dashing at max power forever,
                                         ///< min(player_speed_max, accel/(1-decay)) with effort_max
    double catchable_area_l_max = 0.0;   ///< m, catchable_area_l * stretch
    double catchable_area_l_min = 0.0;   ///< m, catchable_area_l * (2 - stretch)
    double catchable_area_max = 0.0;     ///< m, reach radius: hypot(l_max, catchable_area_w/2)
    double max_accel_per_dash = 0.0;     ///< m/cycle^2, max_dash_power*dash_power_rate*effort_max
    double speed_max_reached = 0.0;      ///< the heteroplayer acceptance value 100*dpr*effort_max/(1-decay)
};

/// Derived values of a type under the server parameters. Pure.
DerivedType deriveType(const ServerParams& sp, const PlayerType& type);

}  // namespace rc2d::params
