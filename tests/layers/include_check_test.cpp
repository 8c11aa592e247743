// SPDX-License-Identifier: MIT
// The folder tree is the layer graph: every quoted include of the repository obeys
// docs/layers.toml. The synthetic cases prove the checker really rejects a violation, so the
// tree test cannot pass by checking nothing.
#include "tests/layers/layer_check.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include <gtest/gtest.h>

namespace rc2d::layers {
namespace {

// A miniature of the real table: a leaf, a layer above it, a side layer, a consumer of all.
const char* kMiniTable =
    "[uses]\n"
    "\"sim/geom\" = []\n"
    "\"sim/physics\" = [\"sim/geom\"]\n"
    "\"net/udp\" = []\n"
    "\"skills\" = [\"sim/physics\"]\n"
    "\"tests\" = [\"*\"]\n";

std::string readText(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

TEST(LayerCheck, RepositoryFollowsTheTable) {
    const auto table = parseLayerTable(readText(std::string(RC2D_SOURCE_DIR) + "/docs/layers.toml"));
    const auto files = readSources(RC2D_SOURCE_DIR);
    ASSERT_GT(files.size(), 200u) << "the tree walk found too few sources";
    for (const auto& v : checkIncludes(table, files))
        ADD_FAILURE() << v.file << ":" << v.line << ": #include \"" << v.include << "\": " << v.why;
}

TEST(LayerCheck, RejectsAnIncludeOfAnUndeclaredLayer) {
    const auto table = parseLayerTable(kMiniTable);
    // skills uses physics, not the transport: the second include breaks the table.
    const std::vector<SourceFile> files = {
        {"skills/intercept/a.cpp", "#include \"sim/physics/step.h\"\n#include \"net/udp/udp_client.h\"\n"}};
    const auto v = checkIncludes(table, files);
    ASSERT_EQ(v.size(), 1u);
    EXPECT_EQ(v[0].file, "skills/intercept/a.cpp");
    EXPECT_EQ(v[0].line, 2);
    EXPECT_EQ(v[0].include, "net/udp/udp_client.h");
    EXPECT_EQ(v[0].why, "skills may not use net/udp");
}

TEST(LayerCheck, RejectsUpwardIncludesAndPathsOutsideEveryLayer) {
    const auto table = parseLayerTable(kMiniTable);
    const std::vector<SourceFile> files = {
        {"sim/geom/vec2.h", "#include \"sim/physics/model.h\"\n"},  // leaf reaching up
        {"sim/physics/a.cpp", "#include \"learning/episode.h\"\n"},  // no such layer
        {"tools/x.cpp", "#include \"sim/geom/vec2.h\"\n"},           // file in no layer
        {"sim/physics/b.cpp", "#include \"tests/helper.h\"\n"}};      // layers never see tests
    const auto v = checkIncludes(table, files);
    ASSERT_EQ(v.size(), 4u);
    EXPECT_EQ(v[0].why, "sim/geom may not use sim/physics");
    EXPECT_EQ(v[1].why, "included path is in no layer");
    EXPECT_EQ(v[2].line, 0);
    EXPECT_EQ(v[3].why, "sim/physics may not use tests");
}

TEST(LayerCheck, AllowsTransitiveUsesSameFolderAndQuotedText) {
    const auto table = parseLayerTable(kMiniTable);
    const std::vector<SourceFile> files = {
        {"skills/a.cpp", "#include \"sim/geom/vec2.h\"\n#include \"skills/b.h\"\n#include \"b.h\"\n"
                         "const char* s = \"#include \\\"net/udp/udp_client.h\\\"\";\n"},
        {"tests/skills/a_test.cpp", "#include \"net/udp/udp_client.h\"\n#include \"tests/x.h\"\n"}};
    EXPECT_TRUE(checkIncludes(table, files).empty());
    EXPECT_EQ(layerOf(table, "sim/physics/step.h"), "sim/physics");
    EXPECT_EQ(layerOf(table, "sim/physicsx/step.h"), "");
}

TEST(LayerCheck, RejectsCyclesAndUnknownLayers) {
    EXPECT_THROW(parseLayerTable("[uses]\n\"a\" = [\"b\"]\n\"b\" = [\"a\"]\n"), std::runtime_error);
    EXPECT_THROW(parseLayerTable("[uses]\n\"a\" = [\"nowhere\"]\n"), std::runtime_error);
    EXPECT_THROW(parseLayerTable("[other]\n"), std::runtime_error);
}

}  // namespace
}  // namespace rc2d::layers
