// SPDX-License-Identifier: MIT
#include "sim/trace/sexp.h"

#include <cctype>
#include <cstdlib>

namespace rc2d::trace::detail {

namespace {

bool parseNode(std::string_view s, std::size_t& i, Node& out) {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    if (i >= s.size()) return false;
    if (s[i] == '(') {
        ++i;
        out.is_list = true;
        for (;;) {
            while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
            if (i >= s.size()) return false;
            if (s[i] == ')') {
                ++i;
                return true;
            }
            Node child;
            if (!parseNode(s, i, child)) return false;
            out.list.push_back(std::move(child));
        }
    }
    if (s[i] == ')') return false;
    const std::size_t start = i;
    if (s[i] == '"') {
        ++i;
        while (i < s.size() && s[i] != '"') ++i;
        if (i >= s.size()) return false;
        ++i;
    } else {
        while (i < s.size() && s[i] != '(' && s[i] != ')' && !std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    }
    out.atom = std::string(s.substr(start, i - start));
    return true;
}

}  // namespace

std::optional<Node> parseSexp(std::string_view text) {
    std::size_t i = 0;
    Node n;
    if (!parseNode(text, i, n)) return std::nullopt;
    return n;
}

std::optional<double> toNumber(const std::string& atom) {
    if (atom.empty()) return std::nullopt;
    char* end = nullptr;
    const double v = std::strtod(atom.c_str(), &end);
    if (end != atom.c_str() + atom.size()) return std::nullopt;
    return v;
}

}  // namespace rc2d::trace::detail
