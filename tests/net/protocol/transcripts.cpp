// SPDX-License-Identifier: MIT
#include "transcripts.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace rc2d::net::testing {

namespace fs = std::filesystem;

std::vector<std::string> readLines(const std::string& rel) {
    std::ifstream in(fs::path(RC2D_TEST_DATA_DIR) / rel, std::ios::binary);
    if (!in) throw std::runtime_error("cannot open " + rel);
    std::vector<std::string> lines;
    std::string line;
    while (std::getline(in, line)) lines.push_back(line);
    return lines;
}

std::vector<Received> allReceived() {
    std::vector<Received> out;
    auto addFile = [&](const std::string& rel) {
        const auto lines = readLines(rel);
        for (std::size_t i = 0; i < lines.size(); ++i)
            out.push_back({lines[i], rel + ":" + std::to_string(i + 1)});
    };
    for (const std::string v : {"v19", "v16"}) {
        const auto merged = readLines("stream/" + v + "_merged.txt");
        const auto dir = readLines("stream/" + v + "_merged.dir.txt");
        if (merged.size() != dir.size()) throw std::runtime_error("merged/dir size mismatch");
        for (std::size_t i = 0; i < merged.size(); ++i)
            if (dir[i] == "R")
                out.push_back({merged[i], "stream/" + v + "_merged.txt:" + std::to_string(i + 1)});
        addFile("stream/" + v + "_recv.txt");
    }
    std::vector<std::string> hs;
    for (const auto& e : fs::directory_iterator(fs::path(RC2D_TEST_DATA_DIR) / "handshake")) {
        const auto name = e.path().filename().string();
        if (name.ends_with(".txt")) hs.push_back(name);
    }
    std::sort(hs.begin(), hs.end());
    for (const auto& name : hs) addFile("handshake/" + name);
    return out;
}

std::vector<Received> physicsMessages() {
    std::vector<Received> out;
    for (const std::string f : {"physics/noisefree.jsonl", "physics/goalie_catch.jsonl",
                                "physics/noisy.jsonl"}) {
        const auto lines = readLines(f);
        for (std::size_t i = 0; i < lines.size(); ++i) {
            const auto j = nlohmann::json::parse(lines[i]);
            const std::string where = f + ":" + std::to_string(i + 1);
            out.push_back({j.at("fullstate_after").get<std::string>(), where});
            if (j.contains("msgs"))
                for (const auto& m : j["msgs"]) out.push_back({m.get<std::string>(), where});
        }
    }
    return out;
}

}  // namespace rc2d::net::testing
