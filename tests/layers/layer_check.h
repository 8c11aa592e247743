// SPDX-License-Identifier: MIT
#pragma once
// The include check: every `#include "..."` of the source tree against the layer table of
// docs/layers.toml. Pure functions over strings (the tree walk is separate), so the tests can
// feed synthetic tables and files and see a violation reported.

#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace rc2d::layers {

/// Folder (e.g. "sim/physics") -> the layers it uses directly; "*" stands for every layer.
struct LayerTable {
    std::map<std::string, std::vector<std::string>> uses;
};

/// Parses the [uses] table of docs/layers.toml. Throws std::runtime_error on a malformed
/// table, a use that names no layer, or a cycle (the layers must form a DAG).
LayerTable parseLayerTable(std::string_view toml_text);

/// The layer of a repository-relative path: the longest folder of the table that prefixes it;
/// empty when no folder does.
std::string layerOf(const LayerTable& table, std::string_view path);

/// The layers `layer` may include: itself and everything it uses, transitively.
std::set<std::string> allowedFrom(const LayerTable& table, const std::string& layer);

/// One source file: its repository-relative path ('/' separators) and its text.
struct SourceFile {
    std::string path;
    std::string text;
};

/// One include (or file) that breaks the table.
struct Violation {
    std::string file;
    int line = 0;  ///< 1-based; 0 when the file itself belongs to no layer
    std::string include;
    std::string why;
};

/// Every quoted include of `files` that the table forbids, plus every file outside all
/// layers. A quoted include without '/' names a file in the includer's own folder.
std::vector<Violation> checkIncludes(const LayerTable& table, const std::vector<SourceFile>& files);

/// The C++ sources (.h, .hpp, .cpp, .cc) below `root`, skipping hidden folders and build trees
/// (folders named build* or holding a CMakeCache.txt).
std::vector<SourceFile> readSources(const std::filesystem::path& root);

}  // namespace rc2d::layers
