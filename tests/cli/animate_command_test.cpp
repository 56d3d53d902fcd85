// metavol animate against docs/cli.md (paper Sect. 2 Step 4, Sect. 5).
#include "cli/cli_support.h"
#include "test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

namespace mv::test {
namespace {

std::vector<std::string> lines(const std::string& path)
{
    std::ifstream in(path);
    std::vector<std::string> out;
    for (std::string line; std::getline(in, line);)
        out.push_back(line);
    return out;
}

TEST(AnimateCommand, CsvFilesHaveTheContractHeadersAndOneRowPerFrameAndSet)
{
    TempDir dir;
    const RunResult r = runMetavol({"animate", data("fig6b.json"), "--csv", dir.file("sets.csv"), "--params",
                                    dir.file("balls.csv"), "--threads", "2", "--quiet"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto sets = lines(dir.file("sets.csv"));
    ASSERT_FALSE(sets.empty());
    EXPECT_EQ(sets[0], "frame,set,balls,target,volume,rel_error,mu,evaluations,seconds");
    // Frames 0 to 5 have two sets, frame 6 the union of all five (Fig. 6b), frames 7 to 11 two again.
    EXPECT_EQ(sets.size(), 1u + 6 * 2 + 1 + 5 * 2);
    bool unionSeen = false;
    for (size_t k = 1; k < sets.size(); ++k) {
        const auto f = csvFields(sets[k]);
        ASSERT_EQ(f.size(), 9u) << sets[k];
        if (f[0] == "6") {
            EXPECT_EQ(f[2], "0;1;2;3;4");
            unionSeen = true;
        }
        EXPECT_LE(std::abs(std::stod(f[5])), 1e-4) << sets[k];
    }
    EXPECT_TRUE(unionSeen);
    const auto balls = lines(dir.file("balls.csv"));
    EXPECT_EQ(balls[0], "frame,ball,x,y,z,radius,density,weight,set");
    EXPECT_EQ(balls.size(), 1u + 12 * 5);
    EXPECT_EQ(csvFields(balls[1]).size(), 9u);
}

TEST(AnimateCommand, TenMergeWithQAloneWarnsWithFrameSetAndGapAndGoesOn)
{
    const RunResult r =
        runMetavol({"animate", data("ten-merge.json"), "--control", "q", "--frames", "34", "--quiet", "--json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("warning: frame "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(", set 0"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("cannot be reached"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("a gap of "), std::string::npos) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["frames"], 34);
    EXPECT_GT(j["unreached"].get<int>(), 0);
}

TEST(AnimateCommand, TenMergeWithRQReachesEveryTarget)
{
    const RunResult r = runMetavol({"animate", data("ten-merge.json"), "--control", "rq", "--quiet", "--json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["unreached"], 0);
    EXPECT_LT(std::abs(j["drift_max"].get<double>()), 1e-3);
}

TEST(AnimateCommand, ModeNoneReportsTheDrift)
{
    const RunResult r = runMetavol({"animate", data("drops-38.json"), "--mode", "none", "--quiet", "--json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_GT(j["drift_max"].get<double>(), 1e-2);
}

TEST(AnimateCommand, SameCsvForAnyThreadCount)
{
    TempDir dir;
    for (const char* n : {"1", "2"}) {
        const RunResult r =
            runMetavol({"animate", data("fig3-animation.json"), "--mode", "local", "--frames", "6", "--params",
                        dir.file(std::string("p") + n + ".csv"), "--quiet", "--threads", n});
        ASSERT_EQ(r.exitCode, 0) << r.err;
    }
    EXPECT_EQ(lines(dir.file("p1.csv")), lines(dir.file("p2.csv")));
}

TEST(AnimateCommand, BadOptionsAreBadInput)
{
    EXPECT_EQ(runMetavol({"animate", data("fig6a.json"), "--control", "x"}).exitCode, 2);
    const RunResult c = runMetavol({"animate", data("fig6a.json"), "--mode", "local", "--coefficients", "4,abc"});
    EXPECT_EQ(c.exitCode, 2);
    EXPECT_NE(c.err.find("--coefficients"), std::string::npos) << c.err;
    EXPECT_EQ(runMetavol({"animate", data("fig6a.json"), "--coefficients", "0,1"}).exitCode, 2);
}

TEST(AnimateCommand, UnwritableCsvFailsWithExitOneAndLeavesNothing)
{
    TempDir dir;
    const RunResult r =
        runMetavol({"animate", data("fig6a.json"), "--frames", "2", "--quiet", "--csv", dir.file("missing/sets.csv")});
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_TRUE(dir.entries().empty());
}

} // namespace
} // namespace mv::test
