// Determinism (docs/cli.md: "gives the same numbers for any N"): the same scene gives byte-identical
// results across runs and across --threads 1 and --threads 2, the timing column and key aside.
#include "cli/cli_support.h"
#include "test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace mv::test {
namespace {

std::string readFile(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

std::string dataFile(const std::string& name)
{
    return std::string(METAVOL_DATA_DIR) + "/" + name;
}

// The CSV without its "seconds" column (wall time), wherever the header puts it.
std::string withoutSeconds(const std::string& csv)
{
    std::istringstream in(csv);
    std::string line, out;
    int secondsColumn = -1;
    bool header = true;
    while (std::getline(in, line)) {
        const std::vector<std::string> cells = csvFields(line);
        if (header) {
            for (size_t c = 0; c < cells.size(); ++c)
                if (cells[c] == "seconds")
                    secondsColumn = int(c);
            header = false;
        }
        std::string kept;
        for (size_t c = 0; c < cells.size(); ++c)
            if (int(c) != secondsColumn)
                kept += (kept.empty() ? "" : ",") + cells[c];
        out += kept + "\n";
    }
    return out;
}

nlohmann::json volumeJson(const std::string& scene, const std::string& threads, const std::vector<std::string>& extra)
{
    std::vector<std::string> args = {"volume", scene, "--json", "--quiet", "--threads", threads};
    args.insert(args.end(), extra.begin(), extra.end());
    const RunResult r = runMetavol(args);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    nlohmann::json j = nlohmann::json::parse(r.out);
    j.erase("seconds");
    return j;
}

TEST(Determinism, VolumeJsonIsIdenticalAcrossRunsAndThreads)
{
    for (const std::vector<std::string>& extra :
         {std::vector<std::string>{"--depth", "7"}, std::vector<std::string>{"--rel-error", "1e-3"},
          std::vector<std::string>{"--eps", "0.05"}}) {
        const std::string scene = dataFile("drops-38.json");
        const nlohmann::json one = volumeJson(scene, "1", extra);
        ASSERT_GT(one.at("volume").get<double>(), 0);
        const std::string expected = one.dump();
        EXPECT_EQ(volumeJson(scene, "1", extra).dump(), expected) << extra[0];
        EXPECT_EQ(volumeJson(scene, "2", extra).dump(), expected) << extra[0];
        EXPECT_EQ(volumeJson(scene, "0", extra).dump(), expected) << extra[0];
    }
}

struct AnimateOutput {
    std::string sets;
    std::string balls;
};

AnimateOutput animate(const TempDir& dir, const std::string& threads, const std::string& tag)
{
    const std::string sets = dir.file("sets-" + tag + ".csv"), balls = dir.file("balls-" + tag + ".csv");
    const RunResult r = runMetavol({"animate", dataFile("drops-38.json"), "--frames", "16", "--mode", "local",
                                    "--threads", threads, "--csv", sets, "--params", balls, "--quiet"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    return {withoutSeconds(readFile(sets)), readFile(balls)};
}

TEST(Determinism, AnimateCsvIsIdenticalAcrossRunsAndThreadsTimingAside)
{
    if (!hasSubcommand("animate"))
        GTEST_SKIP() << "this build has no animate";
    TempDir dir;
    const AnimateOutput first = animate(dir, "1", "a");
    // The run must have solved something, or equal files would prove little.
    ASSERT_NE(first.sets.find("frame,set,balls,target,volume,rel_error,mu,evaluations\n"), std::string::npos);
    std::istringstream rows(first.sets);
    std::string row;
    int solved = 0;
    std::getline(rows, row);
    while (std::getline(rows, row)) {
        const size_t muEnd = row.rfind(','), muStart = row.rfind(',', muEnd - 1);
        solved += std::stod(row.substr(muStart + 1, muEnd - muStart - 1)) != 0 ? 1 : 0;
    }
    ASSERT_GT(solved, 0) << first.sets;

    const AnimateOutput again = animate(dir, "1", "b");
    const AnimateOutput two = animate(dir, "2", "c");
    EXPECT_EQ(again.sets, first.sets);
    EXPECT_EQ(again.balls, first.balls);
    EXPECT_EQ(two.sets, first.sets);
    EXPECT_EQ(two.balls, first.balls);
}

} // namespace
} // namespace mv::test
