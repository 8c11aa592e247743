// SPDX-License-Identifier: MIT
#pragma once
// Test helper: the landmark names of the default landmark file, shared by the pitch table's test
// and the world model's see synthesiser (tests/worldmodel/see_synth.h).

#include <string>
#include <vector>

namespace rc2d::wm::test {

/// Every flag/goal name of the default landmark file.
inline std::vector<std::string> allLandmarkNames() {
    std::vector<std::string> n = {"f c", "f c t", "f c b", "f l t", "f l b", "f r t", "f r b",
                                  "g l", "g r", "f g l t", "f g l b", "f g r t", "f g r b",
                                  "f p l t", "f p l c", "f p l b", "f p r t", "f p r c", "f p r b",
                                  "f t 0", "f b 0", "f l 0", "f r 0"};
    for (const char* side : {"t", "b"})
        for (const char* lr : {"l", "r"})
            for (int k = 10; k <= 50; k += 10)
                n.push_back(std::string("f ") + side + " " + lr + " " + std::to_string(k));
    for (const char* lr : {"l", "r"})
        for (const char* tb : {"t", "b"})
            for (int k = 10; k <= 30; k += 10)
                n.push_back(std::string("f ") + lr + " " + tb + " " + std::to_string(k));
    return n;
}

}  // namespace rc2d::wm::test
