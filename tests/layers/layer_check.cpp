// SPDX-License-Identifier: MIT
#include "tests/layers/layer_check.h"

#include <fstream>
#include <functional>
#include <regex>
#include <sstream>
#include <stdexcept>

#include <toml++/toml.h>

namespace rc2d::layers {
namespace {

// "sim/physics" prefixes "sim/physics/step.h" but not "sim/physicsx/a.h".
bool inFolder(std::string_view path, std::string_view folder) {
    return path.size() > folder.size() && path.substr(0, folder.size()) == folder &&
           path[folder.size()] == '/';
}

// Depth-first search for a cycle; throws naming the layer where it closes.
void checkAcyclic(const LayerTable& t) {
    std::map<std::string, int> state;  // 0 new, 1 on the stack, 2 done
    std::function<void(const std::string&)> visit = [&](const std::string& l) {
        if (state[l] == 2) return;
        if (state[l] == 1) throw std::runtime_error("layer table: cycle through " + l);
        state[l] = 1;
        for (const auto& u : t.uses.at(l))
            if (u != "*") visit(u);
        state[l] = 2;
    };
    for (const auto& [l, _] : t.uses) visit(l);
}

}  // namespace

LayerTable parseLayerTable(std::string_view toml_text) {
    toml::table doc;
    try {
        doc = toml::parse(toml_text);
    } catch (const toml::parse_error& e) {
        throw std::runtime_error(std::string("layer table: ") + std::string(e.description()));
    }
    const auto* uses = doc["uses"].as_table();
    if (!uses) throw std::runtime_error("layer table: no [uses] table");
    LayerTable t;
    for (const auto& [key, value] : *uses) {
        const auto* list = value.as_array();
        if (!list) throw std::runtime_error("layer table: " + std::string(key.str()) + " is not a list");
        auto& out = t.uses[std::string(key.str())];
        for (const auto& item : *list) {
            const auto s = item.value<std::string>();
            if (!s) throw std::runtime_error("layer table: non-string use in " + std::string(key.str()));
            out.push_back(*s);
        }
    }
    for (const auto& [l, us] : t.uses)
        for (const auto& u : us)
            if (u != "*" && !t.uses.count(u))
                throw std::runtime_error("layer table: " + l + " uses unknown layer " + u);
    checkAcyclic(t);
    return t;
}

std::string layerOf(const LayerTable& table, std::string_view path) {
    std::string best;
    for (const auto& [l, _] : table.uses)
        if (inFolder(path, l) && l.size() > best.size()) best = l;
    return best;
}

std::set<std::string> allowedFrom(const LayerTable& table, const std::string& layer) {
    std::set<std::string> out;
    std::vector<std::string> todo{layer};
    while (!todo.empty()) {
        const auto l = todo.back();
        todo.pop_back();
        if (!out.insert(l).second) continue;
        for (const auto& u : table.uses.at(l)) {
            if (u == "*") {
                for (const auto& [any, _] : table.uses) out.insert(any);
                continue;
            }
            todo.push_back(u);
        }
    }
    return out;
}

std::vector<Violation> checkIncludes(const LayerTable& table, const std::vector<SourceFile>& files) {
    // Only a directive at the start of a line counts (not one quoted inside a string or comment).
    static const std::regex kInclude(R"(^\s*#\s*include\s*"([^"]+)\")");
    std::vector<Violation> out;
    for (const auto& f : files) {
        const auto layer = layerOf(table, f.path);
        if (layer.empty()) {
            out.push_back({f.path, 0, "", "file is in no layer of docs/layers.toml"});
            continue;
        }
        const auto allowed = allowedFrom(table, layer);
        std::istringstream in(f.text);
        std::string line;
        for (int n = 1; std::getline(in, line); ++n) {
            std::smatch m;
            if (!std::regex_search(line, m, kInclude)) continue;
            const std::string inc = m[1];
            // The compiler resolves a bare name next to the includer: the same folder.
            const auto target = inc.find('/') == std::string::npos
                                    ? layer
                                    : layerOf(table, inc);
            if (target.empty())
                out.push_back({f.path, n, inc, "included path is in no layer"});
            else if (!allowed.count(target))
                out.push_back({f.path, n, inc, layer + " may not use " + target});
        }
    }
    return out;
}

std::vector<SourceFile> readSources(const std::filesystem::path& root) {
    namespace fs = std::filesystem;
    std::vector<SourceFile> out;
    for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator(); ++it) {
        const auto name = it->path().filename().string();
        if (it->is_directory()) {
            if (name.starts_with(".") || name.starts_with("build") ||
                fs::exists(it->path() / "CMakeCache.txt"))
                it.disable_recursion_pending();
            continue;
        }
        const auto ext = it->path().extension().string();
        if (ext != ".h" && ext != ".hpp" && ext != ".cpp" && ext != ".cc") continue;
        std::ifstream in(it->path(), std::ios::binary);
        std::ostringstream text;
        text << in.rdbuf();
        out.push_back({fs::relative(it->path(), root).generic_string(), text.str()});
    }
    return out;
}

}  // namespace rc2d::layers
