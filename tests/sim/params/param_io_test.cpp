// SPDX-License-Identifier: MIT
// Parsing and printing of the real handshake parameter messages (rcssserver 19.0.0 captures).
#include "sim/params/param_io.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace rc2d::params {
namespace {

namespace fs = std::filesystem;

struct HandshakeLine {
    std::string file;
    int version = 0;
    std::string text;
};

/// Every server_param/player_param/player_type line of every handshake capture.
std::vector<HandshakeLine> handshakeLines(std::string_view head) {
    std::vector<HandshakeLine> out;
    const std::regex name_re(R"(^[a-z_]+_v(\d+)\.txt$)");
    for (const auto& entry : fs::directory_iterator(fs::path(RC2D_TEST_DATA_DIR) / "handshake")) {
        const std::string name = entry.path().filename().string();
        std::smatch m;
        if (!std::regex_match(name, m, name_re)) continue;
        std::ifstream in(entry.path());
        std::string line;
        while (std::getline(in, line)) {
            if (line.rfind(std::string("(") + std::string(head) + " ", 0) == 0)
                out.push_back({name, std::stoi(m[1]), line});
        }
    }
    return out;
}

TEST(ParamIo, ServerParamEveryKeyKnownAndRoundTripsAllVersions) {
    const auto lines = handshakeLines("server_param");
    ASSERT_GE(lines.size(), 16u);  // 4 roles x 4 versions
    std::set<int> versions;
    for (const auto& l : lines) {
        ServerParams p;
        const auto r = parseServerParamMessage(l.text, p);
        ASSERT_TRUE(r.ok()) << l.file << ": " << r.error().describe();
        EXPECT_TRUE(r->unknown.empty()) << l.file << ": unknown key " << r->unknown.front().name;
        EXPECT_EQ(printServerParamMessage(p, l.version), l.text) << l.file;
        versions.insert(l.version);
        if (l.version == 19) { EXPECT_EQ(r->key_count, serverParamTable().size()) << l.file; }
    }
    EXPECT_EQ(versions, (std::set<int>{15, 16, 18, 19}));
}

TEST(ParamIo, PlayerParamEveryKeyKnownAndRoundTrips) {
    const auto lines = handshakeLines("player_param");
    ASSERT_GE(lines.size(), 16u);
    for (const auto& l : lines) {
        PlayerParams p;
        const auto r = parsePlayerParamMessage(l.text, p);
        ASSERT_TRUE(r.ok()) << l.file << ": " << r.error().describe();
        EXPECT_TRUE(r->unknown.empty()) << l.file;
        EXPECT_EQ(printPlayerParamMessage(p, l.version), l.text) << l.file;
        if (l.version == 19) { EXPECT_EQ(r->key_count, playerParamTable().size()); }
        EXPECT_EQ(p.random_seed, 42);  // the capture setting (README)
    }
}

TEST(ParamIo, PlayerTypeEveryKeyKnownAndRoundTrips) {
    const auto lines = handshakeLines("player_type");
    ASSERT_GE(lines.size(), 16u * 18u);
    for (const auto& l : lines) {
        PlayerType t;
        const auto r = parsePlayerTypeMessage(l.text, t);
        ASSERT_TRUE(r.ok()) << l.file << ": " << r.error().describe();
        EXPECT_TRUE(r->unknown.empty()) << l.file;
        EXPECT_EQ(printPlayerTypeMessage(t, l.version), l.text) << l.file;
        if (l.version == 19) { EXPECT_EQ(r->key_count, playerTypeTable().size()); }
    }
}

TEST(ParamIo, HandValuesOfTheV19Messages) {
    ServerParams sp;
    PlayerType t1;
    for (const auto& l : handshakeLines("server_param")) {
        if (l.file == "player_v19.txt") { ASSERT_TRUE(parseServerParamMessage(l.text, sp).ok()); }
    }
    for (const auto& l : handshakeLines("player_type")) {
        if (l.file == "player_v19.txt" && l.text.rfind("(player_type (id 1)", 0) == 0) {
            ASSERT_TRUE(parsePlayerTypeMessage(l.text, t1).ok());
        }
    }
    // Values read off the capture by eye.
    EXPECT_EQ(sp.port, 27760);
    EXPECT_FALSE(sp.game_logging);
    EXPECT_TRUE(sp.back_passes);
    EXPECT_EQ(sp.landmark_file, "~/.rcssserver-landmark.xml");
    EXPECT_EQ(sp.log_date_format, "%Y%m%d%H%M%S-");
    EXPECT_DOUBLE_EQ(sp.ball_decay, 0.94);
    EXPECT_EQ(sp.half_time, 300);
    EXPECT_EQ(t1.id, 1);
    EXPECT_DOUBLE_EQ(t1.player_decay, 0.459309);
    EXPECT_DOUBLE_EQ(t1.dash_power_rate, 0.00516687);
    EXPECT_DOUBLE_EQ(t1.catchable_area_l_stretch, 1.13375);
}

TEST(ParamIo, StockDefaultsDifferFromTheCaptureOnlyInTheDocumentedFields) {
    // The README lists exactly which fields the capture settings change; every other value
    // must equal our v19 defaults.
    ServerParams sp;
    for (const auto& l : handshakeLines("server_param")) {
        if (l.file == "player_v19.txt") { ASSERT_TRUE(parseServerParamMessage(l.text, sp).ok()); }
    }
    ServerParams def = ServerParams::v19Defaults();
    def.port = 27760;
    def.coach_port = 27761;
    def.olcoach_port = 27762;
    def.game_logging = false;
    def.text_logging = false;
    def.keepaway_logging = false;
    EXPECT_EQ(printServerParamMessage(def), printServerParamMessage(sp));
    PlayerParams pp;
    for (const auto& l : handshakeLines("player_param")) {
        if (l.file == "player_v19.txt") { ASSERT_TRUE(parsePlayerParamMessage(l.text, pp).ok()); }
    }
    PlayerParams pdef = PlayerParams::v19Defaults();
    pdef.random_seed = 42;
    EXPECT_EQ(printPlayerParamMessage(pdef), printPlayerParamMessage(pp));
    // Type 0 is the default type.
    PlayerType t0;
    for (const auto& l : handshakeLines("player_type")) {
        if (l.file == "player_v19.txt" && l.text.rfind("(player_type (id 0)", 0) == 0) {
            ASSERT_TRUE(parsePlayerTypeMessage(l.text, t0).ok());
        }
    }
    EXPECT_EQ(printPlayerTypeMessage(PlayerType::defaultType(def)), printPlayerTypeMessage(t0));
}

TEST(ParamIo, UnknownKeyIsReportedNotFatal) {
    const std::string text = "(player_param (allow_mult_default_type 1)(brand_new_key 3.5)(pt_max 2))";
    PlayerParams p;
    const auto r = parsePlayerParamMessage(text, p);
    ASSERT_TRUE(r.ok());
    ASSERT_EQ(r->unknown.size(), 1u);
    EXPECT_EQ(r->unknown[0].name, "brand_new_key");
    EXPECT_EQ(r->unknown[0].value, "3.5");
    EXPECT_EQ(r->unknown[0].pos, text.find("brand_new_key"));
    EXPECT_TRUE(p.allow_mult_default_type);
    EXPECT_EQ(p.pt_max, 2);
    EXPECT_EQ(r->key_count, 3u);
}

TEST(ParamIo, SyntaxErrorsNameThePosition) {
    ServerParams p;
    struct Case {
        std::string text;
        std::size_t pos;
    };
    const std::vector<Case> cases = {
        {"(server_param (ball_decay 0.94)", 31},             // missing final ')'
        {"(server_param (ball_decay)", 25},                   // missing value
        {"(server_param (ball_decay abc))", 26},              // not a number
        {"(server_param (half_time 1.5))", 25},               // not an int
        {"(server_param (coach 2))", 21},                     // not a bool
        {"(server_param (landmark_file \"x)", 29},            // unterminated string
        {"(server_param (ball_decay 0.9 7))", 30},            // two values
        {"(player_param (pt_max 1))", 1},                     // wrong head
        {"server_param", 0},                                  // no '('
        {"(server_param (wind_ang 0)) x", 28},                // trailing garbage
    };
    for (const auto& c : cases) {
        const auto r = parseServerParamMessage(c.text, p);
        ASSERT_FALSE(r.ok()) << c.text;
        EXPECT_EQ(r.error().pos, c.pos) << c.text << ": " << r.message();
        EXPECT_FALSE(r.message().empty());
    }
}

TEST(ParamIo, DoubleFormatMatchesOstreamDefault) {
    EXPECT_EQ(formatParamDouble(125.0959), "125.096");
    EXPECT_EQ(formatParamDouble(0.0001), "0.0001");
    EXPECT_EQ(formatParamDouble(-0.0), "-0");
    EXPECT_EQ(formatParamDouble(130600.0), "130600");
    EXPECT_EQ(formatParamDouble(1234567.0), "1.23457e+06");
    EXPECT_EQ(formatParamDouble(1.78558e-17), "1.78558e-17");
}

}  // namespace
}  // namespace rc2d::params
