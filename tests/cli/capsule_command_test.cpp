// Capsules (scene format version 2) through the commands of docs/cli.md: volume's estimate and --certified
// bounds on a lone capsule, whose volume is exact, and the axis columns that animate --params adds at the end.
#include "cli/cli_support.h"
#include "test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <numbers>

namespace mv::test {
namespace {

// Murakami, R = q = 1, T0 = 0.25: r0^2 = 1 - sqrt(T0), so the capsule of half-axis |a| = 0.7 is a cylinder
// of length 1.4 and radius r0 between two half spheres.
const char* kLoneCapsule = R"({"format": "metavol-scene", "version": 2, "kernel": "murakami", "threshold": 0.25,
  "balls": [{"center": [0.3, -0.1, 0.2], "radius": 1, "density": 1, "axis": [0.4, 0.5, -0.3464101615137754]}]})";

double loneCapsuleVolume()
{
    const double r0 = std::sqrt(1 - std::sqrt(0.25)), length = 2 * std::sqrt(0.16 + 0.25 + 0.12);
    return std::numbers::pi * r0 * r0 * length + 4.0 / 3.0 * std::numbers::pi * r0 * r0 * r0;
}

TEST(CapsuleCommand, VolumeAndCertifiedBoundsHoldTheLoneCapsule)
{
    TempDir dir;
    const std::string scene = dir.write("capsule.json", kLoneCapsule);
    const double exact = loneCapsuleVolume();
    for (const char* mode : {"--rel-error", "--certified"}) {
        std::vector<std::string> args = {"volume", scene, "--json", "--rel-error", "1e-4"};
        if (std::string(mode) == "--certified")
            args.push_back("--certified");
        const RunResult r = runMetavol(args);
        ASSERT_EQ(r.exitCode, 0) << r.err;
        const nlohmann::json j = nlohmann::json::parse(r.out);
        EXPECT_TRUE(j["converged"].get<bool>()) << mode;
        EXPECT_LE(j["lower"].get<double>(), exact) << mode;
        EXPECT_GE(j["upper"].get<double>(), exact) << mode;
        EXPECT_LT(std::fabs(j["volume"].get<double>() - exact), 1e-4 * exact) << mode;
    }
}

TEST(CapsuleCommand, ParamsAddTheAxisColumnsAtTheEnd)
{
    TempDir dir;
    const RunResult r =
        runMetavol({"animate", data("capsules.json"), "--params", dir.file("balls.csv"), "--frames", "4", "--quiet"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::ifstream in(dir.file("balls.csv"));
    std::string header, row;
    std::getline(in, header);
    EXPECT_EQ(header, "frame,ball,x,y,z,radius,density,weight,set,axis_x,axis_y,axis_z");
    std::getline(in, row); // frame 0, ball 0: the bar, half-axis [1.5, 0, 0]
    const auto f = csvFields(row);
    ASSERT_EQ(f.size(), 12u) << row;
    EXPECT_EQ(f[9], "1.5");
    EXPECT_EQ(f[10], "0");
    EXPECT_EQ(f[11], "0");
    for (int k = 0; k < 2; ++k)
        std::getline(in, row);
    EXPECT_EQ(csvFields(row).size(), 12u); // the point ball: 0,0,0
    EXPECT_EQ(row.substr(row.size() - 6), ",0,0,0");
}

TEST(CapsuleCommand, GraphJoinsTheBarAndThePost)
{
    const RunResult r = runMetavol({"graph", data("capsules.json"), "--json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["edges"], nlohmann::json::parse("[[0, 1], [0, 2]]"));
}

} // namespace
} // namespace mv::test
