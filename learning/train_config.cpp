// SPDX-License-Identifier: MIT
#include "learning/train_config.h"

#include <toml++/toml.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "valuefn/baselined_value.h"
#include "valuefn/case_base_value.h"
#include "valuefn/grid_value.h"
#include "valuefn/mlp_value.h"

namespace rc2d::learn {

namespace {

template <class T>
void get(const toml::table& t, std::string_view section, std::string_view key, T& out,
         const std::string& origin) {
    const toml::node_view<const toml::node> n =
        section.empty() ? t[key] : t[section][key];
    if (!n) return;
    if constexpr (std::is_same_v<T, bool>) {
        if (auto v = n.value<bool>()) { out = *v; return; }
    } else if constexpr (std::is_integral_v<T>) {
        if (auto v = n.value<std::int64_t>()) { out = static_cast<T>(*v); return; }
    } else if constexpr (std::is_floating_point_v<T>) {
        if (auto v = n.value<double>()) { out = *v; return; }
    } else if constexpr (std::is_same_v<T, std::string>) {
        if (auto v = n.value<std::string>()) { out = *v; return; }
    } else {
        if (const auto* arr = n.as_array()) {
            out.clear();
            for (const auto& e : *arr) {
                auto v = e.value<typename T::value_type>();
                if (!v) throw std::runtime_error(origin + ": [" + std::string(section) + "] " +
                                                 std::string(key) + ": bad array element");
                out.push_back(*v);
            }
            return;
        }
    }
    throw std::runtime_error(origin + ": [" + std::string(section) + "] " + std::string(key) +
                             ": wrong type");
}

}  // namespace

TrainConfig parseTrainConfig(const std::string& text, const std::string& origin) {
    toml::table t;
    try {
        t = toml::parse(text, origin);
    } catch (const toml::parse_error& e) {
        std::ostringstream s;
        s << origin << ": " << e.description() << " at line " << e.source().begin.line;
        throw std::runtime_error(s.str());
    }
    TrainConfig c;
    c.source_text = text;
    get(t, "", "name", c.name, origin);
    get(t, "", "seed", c.seed, origin);
    get(t, "", "threads", c.threads, origin);
    get(t, "", "noisy", c.noisy, origin);
    get(t, "value", "kind", c.value_kind, origin);
    get(t, "value", "layers", c.mlp_layers, origin);
    get(t, "value", "grid_nodes", c.grid_nodes, origin);
    get(t, "value", "grid_mode", c.grid_mode, origin);
    get(t, "value", "capacity", c.cb_capacity, origin);
    get(t, "value", "k", c.cb_k, origin);
    get(t, "value", "merge_radius", c.cb_merge_radius, origin);
    get(t, "value", "initial_value", c.initial_value, origin);
    get(t, "value", "output_offset", c.mlp_offset, origin);
    get(t, "value", "output_scale", c.mlp_scale, origin);
    get(t, "value", "baseline", c.value_baseline, origin);
    if (c.value_baseline != "none" && c.value_baseline != "kinematic")
        throw std::runtime_error(origin + ": [value] baseline must be none or kinematic");
    get(t, "algorithm", "kind", c.algorithm, origin);
    get(t, "algorithm", "target", c.target, origin);
    get(t, "algorithm", "td_rate", c.td_rate, origin);
    get(t, "algorithm", "td_batch", c.td_batch, origin);
    get(t, "algorithm", "epsilon", c.epsilon, origin);
    get(t, "algorithm", "fit_epochs", c.fit_epochs, origin);
    get(t, "algorithm", "buffer_states", c.buffer_states, origin);
    get(t, "algorithm", "random_states", c.random_states, origin);
    get(t, "algorithm", "random_dist_min", c.random_dist_min, origin);
    get(t, "algorithm", "random_dist_max", c.random_dist_max, origin);
    get(t, "algorithm", "max_train_cycles", c.max_train_cycles, origin);
    get(t, "algorithm", "teacher", c.teacher, origin);
    if (c.teacher != "none" && c.teacher != "mb")
        throw std::runtime_error(origin + ": [algorithm] teacher must be none or mb");
    get(t, "schedule", "episodes", c.episodes, origin);
    get(t, "schedule", "episodes_per_iteration", c.episodes_per_iteration, origin);
    get(t, "schedule", "eval_every", c.eval_every, origin);
    get(t, "schedule", "eval_count", c.eval_count, origin);
    get(t, "schedule", "eval_seed", c.eval_seed, origin);
    std::string set = "classic";
    get(t, "actions", "set", set, origin);
    if (set != "classic" && set != "modern")
        throw std::runtime_error(origin + ": [actions] set must be classic or modern");
    c.actions.action_set = set == "modern" ? skills::ActionSet::Modern : skills::ActionSet::Classic;
    get(t, "actions", "turn_step_deg", c.actions.turn_step_deg, origin);
    get(t, "actions", "dash_powers", c.actions.dash_powers, origin);
    get(t, "actions", "dash_dirs_deg", c.actions.dash_dirs_deg, origin);
    get(t, "actions", "aimed_turns", c.actions.aimed_turns, origin);
    if (c.actions.aimed_turns < 0 || c.actions.aimed_turns > 100)
        throw std::runtime_error(origin + ": [actions] aimed_turns must be in 0..100");
    get(t, "shaping", "enabled", c.shaping, origin);
    get(t, "shaping", "growth", c.shaping_growth, origin);
    get(t, "shaping", "max_factor", c.shaping_max, origin);
    get(t, "active", "share", c.sampler.active_share, origin);
    get(t, "active", "candidates", c.sampler.active_candidates, origin);
    get(t, "weak", "share", c.sampler.weak_share, origin);
    get(t, "weak", "probe", c.weak_probe, origin);
    get(t, "weak", "jitter", c.sampler.weak_jitter, origin);
    if (c.value_kind != "grid" && c.value_kind != "casebase" && c.value_kind != "mlp")
        throw std::runtime_error(origin + ": [value] kind must be grid, casebase or mlp");
    if (c.value_baseline == "kinematic" && c.value_kind != "mlp")
        throw std::runtime_error(origin + ": [value] baseline = \"kinematic\" needs kind = \"mlp\" (a 9-input residual)");
    get(t, "algorithm", "successor_samples", c.successor_samples, origin);
    get(t, "algorithm", "first_epochs", c.first_epochs, origin);
    get(t, "algorithm", "contender_samples", c.contender_samples, origin);
    if (c.contender_samples < 0 || c.contender_samples > 16)
        throw std::runtime_error(origin + ": [algorithm] contender_samples must be in 0..16");
    if (c.successor_samples < 0 || c.successor_samples > 16)
        throw std::runtime_error(origin + ": [algorithm] successor_samples must be in 0..16");
    if (c.algorithm == "api") c.teacher = "mb";  // policy iteration starts from MB by definition
    if (c.algorithm != "td1" && c.algorithm != "fvi" && c.algorithm != "api")
        throw std::runtime_error(origin + ": [algorithm] kind must be td1 or fvi");
    if (c.target != "backup" && c.target != "mc" && c.target != "min")
        throw std::runtime_error(origin + ": [algorithm] target must be backup, mc or min");
    if (c.episodes_per_iteration < 1 || c.episodes < 1 || c.eval_every < 1 || c.eval_count < 1)
        throw std::runtime_error(origin + ": [schedule] counts must be positive");
    return c;
}

TrainConfig loadTrainConfig(const std::string& path) {
    std::ifstream f(path);
    if (!f) throw std::runtime_error(path + ": cannot open");
    std::stringstream ss;
    ss << f.rdbuf();
    return parseTrainConfig(ss.str(), path);
}

namespace {

std::unique_ptr<valuefn::ValueFunction> makeApproximator(const TrainConfig& c) {
    if (c.value_kind == "grid") {
        if (c.grid_nodes.size() != 6) throw std::runtime_error("grid_nodes needs 6 entries");
        return std::make_unique<valuefn::GridValue>(
            c.grid_nodes,
            c.grid_mode == "cell" ? valuefn::GridValue::Mode::Cell : valuefn::GridValue::Mode::Multilinear,
            c.initial_value);
    }
    if (c.value_kind == "casebase")
        return std::make_unique<valuefn::CaseBaseValue>(valuefn::CaseBaseValue::Config{
            .dim = 6, .capacity = c.cb_capacity, .k = c.cb_k, .merge_radius = c.cb_merge_radius,
            .initial_value = c.initial_value});
    const bool kin = c.value_baseline == "kinematic";
    if (c.mlp_layers.empty() ||
        (kin ? !valuefn::BaselinedValue::validResidualDim(c.mlp_layers.front()) : c.mlp_layers.front() != 6))
        throw std::runtime_error(kin ? "mlp layers must start with 9 or 11 inputs (6-D state + 3 or 5 kinematic features)"
                                     : "mlp layers must start with 6 inputs");
    return std::make_unique<valuefn::MlpValue>(valuefn::MlpValue::Config{
        .layers = c.mlp_layers, .output_offset = c.mlp_offset, .output_scale = c.mlp_scale,
        .seed = c.seed});
}

}  // namespace

std::unique_ptr<valuefn::ValueFunction> makeValueFunction(const TrainConfig& c, const physics::Model& model) {
    auto v = makeApproximator(c);
    if (c.value_baseline == "kinematic")
        return std::make_unique<valuefn::BaselinedValue>(skills::kinematicParamsOf(model), std::move(v));
    return v;
}

}  // namespace rc2d::learn
