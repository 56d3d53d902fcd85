// metavol graph against docs/cli.md (paper Sect. 4.1, Fig. 3).
#include "cli/cli_support.h"

#include <boost/multiprecision/cpp_int.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace mv::test {
namespace {

TEST(GraphCommand, Fig3JsonHasTheContractKeysAndThePaperMatrices)
{
    const RunResult r = runMetavol({"graph", data("fig3-five-balls.json"), "--json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["balls"], 5);
    EXPECT_EQ(j["edges"], nlohmann::json::parse("[[0, 1], [1, 3], [2, 4]]"));
    EXPECT_EQ(j["components"], nlohmann::json::parse("[[0, 1, 3], [2, 4]]"));
    EXPECT_EQ(j["adjacency"], nlohmann::json::parse("[[0,1,0,0,0],[1,0,0,1,0],[0,0,0,0,1],[0,1,0,0,0],[0,0,1,0,0]]"));
    EXPECT_EQ(j["connection"], nlohmann::json::parse("[[4,3,0,3,0],[3,7,0,3,0],[0,0,3,0,2],[3,3,0,4,0],[0,0,2,0,3]]"));
    EXPECT_EQ(j["block_order"], nlohmann::json::parse("[0, 1, 3, 2, 4]"));
}

TEST(GraphCommand, FrameOptionFollowsTheTracks)
{
    // Fig. 6b at frame 6: V4 (ball 3) has left V2 for V5.
    const RunResult r = runMetavol({"graph", data("fig6b.json"), "--frame", "6", "--json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(nlohmann::json::parse(r.out)["components"], nlohmann::json::parse("[[0, 1], [2, 3, 4]]"));
}

TEST(GraphCommand, LargeScenesHaveNoDenseMatrices)
{
    const RunResult r = runMetavol({"graph", data("blob-1000.json"), "--json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["balls"], 1000);
    EXPECT_FALSE(j.contains("adjacency"));
    EXPECT_FALSE(j.contains("connection"));
    size_t covered = 0;
    for (const auto& c : j["components"])
        covered += c.size();
    EXPECT_EQ(covered, 1000u);
}

// Entries of C past 2^64 are written as exact JSON integers.
TEST(GraphCommand, BigConnectionEntriesStayExact)
{
    TempDir dir;
    std::string balls;
    for (int i = 0; i < 40; ++i)
        balls += std::string(i ? "," : "") + "{\"center\": [" + std::to_string(0.01 * i) +
                 ", 0, 0], \"radius\": 1, \"density\": 1}";
    const std::string scene = dir.write("k40.json", "{\"format\": \"metavol-scene\", \"version\": 1, \"kernel\": "
                                                    "\"murakami\", \"threshold\": 0.25, \"balls\": [" +
                                                        balls + "]}");
    const RunResult r = runMetavol({"graph", scene, "--json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    // On K_40, A = J - I: C_01 = sum_{s<40} (39^s - (-1)^s) / 40, about 39^39 / 40, far past 2^64.
    boost::multiprecision::cpp_int c00 = 0, c01 = 0, power = 1;
    for (int s = 0; s < 40; ++s) {
        const int sign = s % 2 == 0 ? 1 : -1;
        c00 += (power + 39 * sign) / 40;
        c01 += (power - sign) / 40;
        power *= 39;
    }
    const std::string exact = c01.str();
    EXPECT_GT(exact.size(), 55u);
    EXPECT_NE(r.out.find("[" + c00.str() + ", " + exact + ", "), std::string::npos) << exact;
    EXPECT_TRUE(nlohmann::json::accept(r.out)); // still JSON
}

TEST(GraphCommand, MissingSceneIsBadInput)
{
    const RunResult r = runMetavol({"graph", "/nonexistent/scene.json"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("/nonexistent/scene.json"), std::string::npos);
}

} // namespace
} // namespace mv::test
