// metavol mesh and metavol animate --export against docs/cli.md. Skipped in a build without the
// mesh module.
#include "cli/cli_support.h"
#include "test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

namespace mv::test {
namespace {

// The JSON keys of the contract, a closed mesh and the Fig. 3 counts.
TEST(MeshCommand, Fig3JsonHasTheContractKeys)
{
    REQUIRE_MESH();
    TempDir dir;
    const RunResult r = runMetavol({"mesh", data("fig3-five-balls.json"), "--resolution", "64", "--out",
                                    dir.file("fig3.vtp"), "--json", "--threads", "2"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    for (const char* key : {"volume", "lower", "upper"})
        EXPECT_TRUE(j.at("subdivision").at(key).is_number()) << key;
    const auto& m = j.at("mesh");
    EXPECT_GT(m.at("triangles").get<int>(), 1000);
    EXPECT_TRUE(m.at("closed").get<bool>());
    EXPECT_EQ(m.at("components").get<int>(), 2);
    EXPECT_TRUE(m.at("volume_vtk").is_number());
    EXPECT_NEAR(m.at("volume_cgal").get<double>(), m.at("volume_vtk").get<double>(),
                1e-9 * m.at("volume_vtk").get<double>());
    const double sub = j.at("subdivision").at("volume").get<double>();
    EXPECT_NEAR(j.at("relative_difference").get<double>(), std::abs(m.at("volume_cgal").get<double>() - sub) / sub,
                1e-12);
    EXPECT_TRUE(j.at("within_expected_error").get<bool>());
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"fig3.vtp"});
}

// The same numbers and the same file for any --threads.
TEST(MeshCommand, SameResultForAnyThreadCount)
{
    REQUIRE_MESH();
    TempDir dir;
    std::string outputs[2];
    std::string files[2];
    for (int k = 0; k < 2; ++k) {
        const std::string path = dir.file("drops" + std::to_string(k) + ".ply");
        const RunResult r = runMetavol({"mesh", data("drops-38.json"), "--frame", "30", "--resolution", "64", "--out",
                                        path, "--json", "--threads", k == 0 ? "1" : "2"});
        ASSERT_EQ(r.exitCode, 0) << r.err;
        auto j = nlohmann::json::parse(r.out);
        for (const char* section : {"subdivision", "mesh"})
            for (auto it = j[section].begin(); it != j[section].end();)
                it = it.key().find("seconds") != std::string::npos || it.key() == "file" ? j[section].erase(it) : ++it;
        outputs[k] = j.dump();
        std::ifstream in(path, std::ios::binary);
        files[k] = std::string(std::istreambuf_iterator<char>(in), {});
    }
    EXPECT_EQ(outputs[0], outputs[1]);
    EXPECT_EQ(files[0], files[1]);
}

// Exit 2 for bad options or input, 1 for an output that cannot be written; no file either way.
TEST(MeshCommand, RefusesBadEndingsBudgetsAndUnwritableOutputs)
{
    REQUIRE_MESH();
    TempDir dir;
    RunResult r = runMetavol({"mesh", data("fig3-five-balls.json"), "--out", dir.file("fig3.xyz")});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("fig3.xyz"), std::string::npos) << r.err;
    r = runMetavol({"mesh", data("fig3-five-balls.json"), "--resolution", "4000", "--out", dir.file("big.vtp")});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("budget"), std::string::npos) << r.err;
    r = runMetavol({"mesh", data("fig3-five-balls.json"), "--frame", "3", "--out", dir.file("f.vtp")});
    EXPECT_EQ(r.exitCode, 2);
    r = runMetavol({"mesh", data("fig3-five-balls.json"), "--resolution", "16", "--out", dir.file("no/such/f.stl")});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("no/such/f.stl"), std::string::npos) << r.err;
    r = runMetavol({"mesh", data("fig3-five-balls.json")});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(dir.entries().empty());
}

// --scene-out writes the frame's scene, which loads as a one-frame scene.
TEST(MeshCommand, SceneOutWritesTheFrameScene)
{
    REQUIRE_MESH();
    TempDir dir;
    const RunResult r = runMetavol({"mesh", data("fig3-animation.json"), "--frame", "12", "--resolution", "24", "--out",
                                    dir.file("f.obj"), "--scene-out", dir.file("f.json"), "--quiet"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const RunResult v = runMetavol({"volume", dir.file("f.json"), "--json", "--depth", "6"});
    ASSERT_EQ(v.exitCode, 0) << v.err;
    std::ifstream in(dir.file("f.json"));
    const auto scene = nlohmann::json::parse(in);
    EXPECT_EQ(scene.at("balls").at(3).at("center").at(1).get<double>(), -0.9);
}

// animate --export: a mesh and a scene per frame, the .pvd time series, one CSV row per frame.
TEST(AnimateExport, WritesOneMeshPerFrameAndTheSeries)
{
    REQUIRE_MESH();
    TempDir dir;
    const RunResult r = runMetavol({"animate", data("fig6b.json"), "--frames", "4", "--export", dir.file("out"),
                                    "--export-resolution", "24", "--quiet", "--threads", "2"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::ifstream pvd(dir.file("out/metavol.pvd"));
    const std::string series((std::istreambuf_iterator<char>(pvd)), {});
    for (int f = 0; f < 4; ++f) {
        const std::string name = "frame_000" + std::to_string(f);
        EXPECT_NE(series.find("file=\"" + name + ".vtp\""), std::string::npos);
        EXPECT_TRUE(std::filesystem::is_regular_file(dir.file("out/" + name + ".vtp")));
        EXPECT_TRUE(std::filesystem::is_regular_file(dir.file("out/" + name + ".json")));
    }
    std::ifstream csv(dir.file("out/volumes.csv"));
    int rows = 0;
    for (std::string line; std::getline(csv, line);) {
        if (rows++ == 0)
            continue;
        // Each frame's enclosure is filled in and holds the frame's volume: lower <= volume <= upper.
        const std::vector<std::string> fields = csvFields(line);
        ASSERT_GE(fields.size(), 5u) << line;
        const double volume = std::stod(fields[2]), lower = std::stod(fields[3]), upper = std::stod(fields[4]);
        EXPECT_LE(lower, volume) << line;
        EXPECT_GE(upper, volume) << line;
        EXPECT_GT(lower, 0) << line;
    }
    EXPECT_EQ(rows, 1 + 4);
}

} // namespace
} // namespace mv::test
