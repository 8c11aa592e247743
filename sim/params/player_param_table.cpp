// SPDX-License-Identifier: MIT
// The one name table of PlayerParams: drives parsing, printing and the completeness test.
#include "sim/params/param_table.h"
#include "sim/params/player_params.h"

namespace rc2d::params {

const std::vector<ParamEntry<PlayerParams>>& playerParamTable() {
    static const std::vector<ParamEntry<PlayerParams>> table = {
        {"allow_mult_default_type", &PlayerParams::allow_mult_default_type, 12},
        {"catchable_area_l_stretch_max", &PlayerParams::catchable_area_l_stretch_max, 14},
        {"catchable_area_l_stretch_min", &PlayerParams::catchable_area_l_stretch_min, 14},
        {"dash_power_rate_delta_max", &PlayerParams::dash_power_rate_delta_max, 7},
        {"dash_power_rate_delta_min", &PlayerParams::dash_power_rate_delta_min, 7},
        {"effort_max_delta_factor", &PlayerParams::effort_max_delta_factor, 7},
        {"effort_min_delta_factor", &PlayerParams::effort_min_delta_factor, 7},
        {"extra_stamina_delta_max", &PlayerParams::extra_stamina_delta_max, 7},
        {"extra_stamina_delta_min", &PlayerParams::extra_stamina_delta_min, 7},
        {"foul_detect_probability_delta_factor", &PlayerParams::foul_detect_probability_delta_factor, 14},
        {"inertia_moment_delta_factor", &PlayerParams::inertia_moment_delta_factor, 7},
        {"kick_power_rate_delta_max", &PlayerParams::kick_power_rate_delta_max, 14},
        {"kick_power_rate_delta_min", &PlayerParams::kick_power_rate_delta_min, 14},
        {"kick_rand_delta_factor", &PlayerParams::kick_rand_delta_factor, 7},
        {"kickable_margin_delta_max", &PlayerParams::kickable_margin_delta_max, 7},
        {"kickable_margin_delta_min", &PlayerParams::kickable_margin_delta_min, 7},
        {"new_dash_power_rate_delta_max", &PlayerParams::new_dash_power_rate_delta_max, 8},
        {"new_dash_power_rate_delta_min", &PlayerParams::new_dash_power_rate_delta_min, 8},
        {"new_stamina_inc_max_delta_factor", &PlayerParams::new_stamina_inc_max_delta_factor, 8},
        {"player_decay_delta_max", &PlayerParams::player_decay_delta_max, 7},
        {"player_decay_delta_min", &PlayerParams::player_decay_delta_min, 7},
        {"player_size_delta_factor", &PlayerParams::player_size_delta_factor, 7},
        {"player_speed_max_delta_max", &PlayerParams::player_speed_max_delta_max, 7},
        {"player_speed_max_delta_min", &PlayerParams::player_speed_max_delta_min, 7},
        {"player_types", &PlayerParams::player_types, 7},
        {"pt_max", &PlayerParams::pt_max, 7},
        {"random_seed", &PlayerParams::random_seed, 8},
        {"stamina_inc_max_delta_factor", &PlayerParams::stamina_inc_max_delta_factor, 7},
        {"subs_max", &PlayerParams::subs_max, 7},
    };
    return table;
}

}  // namespace rc2d::params
