// metavol volume and animate on scenes that are easy to measure wrongly (docs/cli.md; paper Sect. 3): never
// zero, converged and wrong; a scene that double precision cannot resolve; --certified bounds that meet the
// target.
#include "cli/cli_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <numbers>

namespace mv::test {
namespace {

std::string murakamiScene(double threshold, const std::string& balls)
{
    char t0[32];
    std::snprintf(t0, sizeof t0, "%.17g", threshold);
    return R"({"format": "metavol-scene", "version": 1, "kernel": "murakami", "threshold": )" + std::string(t0) +
           R"(, "balls": [)" + balls + "]}";
}

std::string unitBall(double x)
{
    char text[128];
    std::snprintf(text, sizeof text, R"({"center": [%.17g, 0, 0], "radius": 1, "density": 1})", x);
    return text;
}

// Murakami's single ball: (1 - r^2)^2 > T0 inside r^2 < 1 - sqrt(T0).
double murakamiBall(double threshold)
{
    return 4.0 / 3.0 * std::numbers::pi * std::pow(1 - std::sqrt(threshold), 1.5);
}

nlohmann::json volumeJson(const std::string& scene, std::vector<std::string> extra = {})
{
    std::vector<std::string> args = {"volume", scene, "--json"};
    args.insert(args.end(), extra.begin(), extra.end());
    const RunResult r = runMetavol(args);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    return nlohmann::json::parse(r.out);
}

// Two unit balls 1000 apart: each is far smaller than the root cell, and volume and animate's frame 0 still
// find both (neither "0, converged" nor a negative volume).
TEST(VolumeCommand, BallsFarApartAreMeasuredByVolumeAndAnimate)
{
    TempDir dir;
    const std::string scene = dir.write("pair.json", murakamiScene(0.5, unitBall(0) + ", " + unitBall(1000)));
    const double exact = 2 * murakamiBall(0.5);
    const nlohmann::json v = volumeJson(scene);
    EXPECT_TRUE(v["converged"].get<bool>());
    EXPECT_NEAR(v["volume"].get<double>(), exact, 1e-4 * exact);
    EXPECT_LE(v["lower"].get<double>(), exact);
    EXPECT_GE(v["upper"].get<double>(), exact);

    const RunResult a = runMetavol({"animate", scene, "--json"});
    ASSERT_EQ(a.exitCode, 0) << a.err;
    const nlohmann::json j = nlohmann::json::parse(a.out);
    EXPECT_NEAR(j["volume_first"].get<double>(), exact, 1e-4 * exact);
}

// T0 = 0.9999999 leaves a liquid of radius 2.2e-4: it is found, not reported as exactly 0, converged.
TEST(VolumeCommand, ATinyLiquidIsFound)
{
    TempDir dir;
    const std::string scene = dir.write("tiny.json", murakamiScene(0.9999999, unitBall(0)));
    const double exact = murakamiBall(0.9999999);
    const nlohmann::json v = volumeJson(scene, {"--rel-error", "1e-3"});
    EXPECT_TRUE(v["converged"].get<bool>());
    EXPECT_NEAR(v["volume"].get<double>(), exact, 1e-3 * exact);
}

// A unit ball 1e16 from another cannot be resolved in one lattice: refused, saying why, not "[0, 0]".
TEST(VolumeCommand, AnUnresolvableSceneIsRefused)
{
    TempDir dir;
    const std::string scene = dir.write("far.json", murakamiScene(0.5, unitBall(0) + ", " + unitBall(1e16)));
    const RunResult r = runMetavol({"volume", scene});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find(scene), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("smallest influence radius is 1"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty());
}

// --certified --rel-error 1e-3: bounds around sheet-38's volume (the oracle's 43.151094,
// tests/oracle/references.txt) whose half-width is at most 1e-3 of it.
TEST(VolumeCommand, CertifiedBoundsMeetTheTargetAndHoldTheVolume)
{
    const nlohmann::json v = volumeJson(data("sheet-38.json"), {"--rel-error", "1e-3", "--certified"});
    EXPECT_TRUE(v["certified"].get<bool>());
    EXPECT_TRUE(v["converged"].get<bool>());
    const double lower = v["lower"].get<double>(), upper = v["upper"].get<double>();
    EXPECT_LE((upper - lower) / 2, 1e-3 * lower);
    EXPECT_LE(lower, 43.151094);
    EXPECT_GE(upper, 43.151095);
    EXPECT_LE(v["cells_lower"].get<double>(), lower);
    EXPECT_GE(v["cells_upper"].get<double>(), upper);
    EXPECT_DOUBLE_EQ(v["volume"].get<double>(), 0.5 * (lower + upper));
}

// Without --certified the estimate lies inside the certified bounds of the same pass.
TEST(VolumeCommand, TheEstimateLiesInsideTheCertifiedBounds)
{
    for (const char* file : {"sheet-38.json", "fig3-five-balls.json", "drops-38.json"}) {
        const nlohmann::json v = volumeJson(data(file));
        EXPECT_FALSE(v["certified"].get<bool>()) << file;
        EXPECT_LE(v["lower"].get<double>(), v["volume"].get<double>()) << file;
        EXPECT_GE(v["upper"].get<double>(), v["volume"].get<double>()) << file;
        EXPECT_LE(v["estimated_error"].get<double>(), 1e-4 * v["volume"].get<double>()) << file;
    }
}

} // namespace
} // namespace mv::test
