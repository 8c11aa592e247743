// SPDX-License-Identifier: MIT
#pragma once
// Private to rc2d::trace: a tiny s-expression reader for commands and handshake lines.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rc2d::trace::detail {

/// An atom (text non-empty, children empty) or a list.
struct Node {
    std::string atom;
    std::vector<Node> list;
    bool is_list = false;
};

/// Parses one s-expression from text; nullopt on unbalanced parentheses. Quoted strings
/// become one atom including the quotes.
std::optional<Node> parseSexp(std::string_view text);

/// strtod over the whole atom; nullopt unless it is a finite or infinite number.
std::optional<double> toNumber(const std::string& atom);

}  // namespace rc2d::trace::detail
