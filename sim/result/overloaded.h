// SPDX-License-Identifier: MIT
#pragma once

// The visitor helper for std::visit over the project's message and command variants:
// std::visit(rc2d::Overloaded{[](const A&) {...}, [](const B&) {...}}, v).

namespace rc2d {

template <class... Ts>
struct Overloaded : Ts... {
    using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

}  // namespace rc2d
