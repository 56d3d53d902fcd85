// The scene format (docs/scene-format.md): reading, writing, and one test per rule.
#include "test_support.h"

#include "error.h"
#include "scene/scene_io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

namespace mv {
namespace {

const char* kMinimal = R"({"format": "metavol-scene", "version": 1, "kernel": "murakami", "threshold": 0.25,
  "balls": [{"center": [0, 0, 0], "radius": 1, "density": 1}, {"center": [1, 0, 0], "radius": 1, "density": 1}]})";

TEST(SceneFormat, ReadsTheDocumentedExample)
{
    const Scene s = parseScene(R"({
      "format": "metavol-scene", "version": 1, "name": "five-balls", "kernel": "murakami", "threshold": 0.25,
      "balls": [{"center": [0.0, 0.0, 0.0], "radius": 1.0, "density": 1.0}, {"center": [1, 0, 0], "radius": 1, "density": 1},
                {"center": [2, 0, 0], "radius": 1, "density": 1}, {"center": [3, 0, 0], "radius": 1, "density": 1}],
      "animation": {"frames": 60, "tracks": [{"ball": 3, "keys": [{"frame": 0, "center": [1.2, 0, 0]},
                                                               {"frame": 59, "center": [4.0, 0, 0]}]}]},
      "preserve": {"mode": "local", "coefficients": [4, 4, 2, 0.2], "tolerance": 1e-4}})",
                               "example.json");
    EXPECT_EQ(s.name, "five-balls");
    EXPECT_EQ(s.balls.size(), 4u);
    EXPECT_EQ(s.animation.frames, 60);
    EXPECT_EQ(s.preserve.mode, PreserveMode::Local);
    EXPECT_EQ(s.preserve.coefficients, (std::vector<double>{4, 4, 2, 0.2}));
    // Linear between keys, held before the first and after the last.
    EXPECT_DOUBLE_EQ(s.ballsAtFrame(0)[3].center.x(), 1.2);
    EXPECT_NEAR(s.ballsAtFrame(59)[3].center.x(), 4.0, 1e-15);
    EXPECT_NEAR(s.ballsAtFrame(30)[3].center.x(), 1.2 + 2.8 * 30.0 / 59.0, 1e-14);
    EXPECT_EQ(s.ballsAtFrame(30)[0].center.x(), 0.0);
}

TEST(SceneFormat, OptionalKeysHaveTheirDefaults)
{
    const Scene s = parseScene(kMinimal, "minimal.json");
    EXPECT_EQ(s.preserve.mode, PreserveMode::Global);
    EXPECT_EQ(s.animation.frames, 1);
    EXPECT_TRUE(s.animation.tracks.empty());
}

// Written doubles read back bit-identical.
TEST(SceneFormat, RoundTripIsBitIdentical)
{
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> d(-1e3, 1e3), pos(1e-9, 1e3);
    Scene s;
    s.name = "random";
    s.kernel = "wyvill";
    s.threshold = pos(rng) / 7.0;
    for (int i = 0; i < 50; ++i)
        s.balls.push_back(Ball{Vec3(d(rng), d(rng) / 3.0, std::nextafter(d(rng), 0.0)), pos(rng), pos(rng) / 11.0});
    s.animation.frames = 17;
    s.animation.tracks.push_back(Track{4, {{0, Vec3(0.1, 0.2, 0.3)}, {16, Vec3(1.0 / 3.0, 2.0 / 3.0, 1e-300)}}});
    s.preserve.mode = PreserveMode::Local;
    s.preserve.coefficients = {4, 4, 2, 0.2};
    s.preserve.tolerance = 1.0 / 3.0 * 1e-4;

    const std::string path = (std::filesystem::temp_directory_path() / "metavol_roundtrip.json").string();
    writeScene(s, path);
    const Scene r = readScene(path);
    std::filesystem::remove(path);
    ASSERT_EQ(r.balls.size(), s.balls.size());
    for (size_t i = 0; i < s.balls.size(); ++i) {
        EXPECT_EQ(r.balls[i].center, s.balls[i].center);
        EXPECT_EQ(r.balls[i].radius, s.balls[i].radius);
        EXPECT_EQ(r.balls[i].density, s.balls[i].density);
    }
    EXPECT_EQ(r.threshold, s.threshold);
    EXPECT_EQ(r.kernel, s.kernel);
    EXPECT_EQ(r.preserve.tolerance, s.preserve.tolerance);
    EXPECT_EQ(r.animation.tracks[0].keys[1].center, s.animation.tracks[0].keys[1].center);
    EXPECT_EQ(sceneToJson(r), sceneToJson(s));
}

TEST(SceneFormat, EveryBundledSceneLoads)
{
    for (const auto& entry : std::filesystem::directory_iterator(METAVOL_DATA_DIR))
        if (entry.path().extension() == ".json")
            EXPECT_NO_THROW(readScene(entry.path().string())) << entry.path();
}

struct BadCase {
    const char* rule;
    std::string text;
    const char* message; // what the error must say after "bad.json: "
};

std::string withBall(const std::string& ball)
{
    return R"({"format": "metavol-scene", "version": 1, "kernel": "murakami", "threshold": 0.25, "balls": [)" + ball +
           "]}";
}

std::string withBall2(const std::string& ball)
{
    return R"({"format": "metavol-scene", "version": 2, "kernel": "murakami", "threshold": 0.25, "balls": [)" + ball +
           "]}";
}

std::string withTop(const std::string& extra)
{
    return R"({"format": "metavol-scene", "version": 1, "kernel": "murakami", "threshold": 0.25,
      "balls": [{"center": [0, 0, 0], "radius": 1, "density": 1}, {"center": [1, 0, 0], "radius": 1, "density": 1}])" +
           extra + "}";
}

class SceneRule : public ::testing::TestWithParam<BadCase> {};

// A file that breaks a rule is refused with the file, the key's path and what is wrong.
TEST_P(SceneRule, RefusedWithFileKeyAndReason)
{
    const BadCase& c = GetParam();
    try {
        parseScene(c.text, "bad.json");
        FAIL() << c.rule << ": accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), std::string("bad.json: ") + c.message) << c.rule;
    }
}

INSTANTIATE_TEST_SUITE_P(
    Rules, SceneRule,
    ::testing::Values(
        BadCase{"format required", R"({"version": 1})", "format: missing required key"},
        BadCase{"format value", R"({"format": "other", "version": 1})",
                "format: must be \"metavol-scene\", got \"other\""},
        BadCase{"version 1, 2 or 3", R"({"format": "metavol-scene", "version": 4})",
                "version: unsupported version 4 (this program reads versions 1, 2 and 3)"},
        BadCase{"axis needs version 2",
                withBall(R"({"center": [0, 0, 0], "radius": 1, "density": 1, "axis": [1, 0, 0]})"),
                "balls[0].axis: a capsule's axis needs \"version\": 2 (this file says version 1)"},
        BadCase{"axis three numbers", withBall2(R"({"center": [0, 0, 0], "radius": 1, "density": 1, "axis": [1, 0]})"),
                "balls[0].axis: must be an array of three numbers"},
        BadCase{"axis numbers", withBall2(R"({"center": [0, 0, 0], "radius": 1, "density": 1, "axis": [1, 0, "NaN"]})"),
                "balls[0].axis[2]: must be a finite number, not the string \"NaN\" (JSON has no NaN or Infinity)"},
        BadCase{"axis magnitude",
                withBall2(R"({"center": [0, 0, 0], "radius": 1, "density": 1, "axis": [2e100, 0, 0]})"),
                "balls[0].axis[0]: must be at most 1e+100 in magnitude, got 2e+100"},
        BadCase{"axis length", withBall2(R"({"center": [0, 0, 0], "radius": 1, "density": 1, "axis": [1e-200, 0, 0]})"),
                "balls[0].axis: must be [0, 0, 0] or at least 1e-100 long"},
        BadCase{"kernel required", R"({"format": "metavol-scene", "version": 1, "threshold": 1, "balls": []})",
                "kernel: missing required key"},
        BadCase{"kernel known",
                R"({"format": "metavol-scene", "version": 1, "kernel": "blinn", "threshold": 1, "balls": []})",
                "kernel: unknown kernel \"blinn\" (known: murakami, wyvill, nishimura, blender)"},
        BadCase{"threshold > 0",
                R"({"format": "metavol-scene", "version": 1, "kernel": "murakami", "threshold": 0, "balls": []})",
                "threshold: must be > 0, got 0"},
        BadCase{"center three numbers", withBall(R"({"center": [0, 0], "radius": 1, "density": 1})"),
                "balls[0].center: must be an array of three numbers"},
        BadCase{"center numbers", withBall(R"({"center": [0, "x", 0], "radius": 1, "density": 1})"),
                "balls[0].center[1]: must be a number, not the string \"x\""},
        BadCase{"radius > 0", withBall(R"({"center": [0, 0, 0], "radius": -1, "density": 1})"),
                "balls[0].radius: must be > 0, got -1"},
        BadCase{"density > 0", withBall(R"({"center": [0, 0, 0], "radius": 1, "density": 0})"),
                "balls[0].density: must be > 0, got 0"},
        BadCase{"density required", withBall(R"({"center": [0, 0, 0], "radius": 1})"),
                "balls[0].density: missing required key"},
        BadCase{"frames >= 1", withTop(R"(, "animation": {"frames": 0})"),
                "animation.frames: must be an integer >= 1 (and at most 100000000), got 0"},
        BadCase{
            "track ball in range",
            withTop(
                R"(, "animation": {"frames": 5, "tracks": [{"ball": 2, "keys": [{"frame": 0, "center": [0,0,0]}]}]})"),
            "animation.tracks[0].ball: ball 2 is out of range (the scene has 2 balls)"},
        BadCase{
            "one track per ball",
            withTop(R"(, "animation": {"frames": 5, "tracks": [{"ball": 1, "keys": [{"frame": 0, "center": [0,0,0]}]},
                                                                  {"ball": 1, "keys": [{"frame": 1, "center": [0,0,0]}]}]})"),
            "animation.tracks[1].ball: ball 1 already has a track"},
        BadCase{
            "keys strictly increasing",
            withTop(
                R"(, "animation": {"frames": 5, "tracks": [{"ball": 0, "keys": [{"frame": 3, "center": [0,0,0]}, {"frame": 3, "center": [1,0,0]}]}]})"),
            "animation.tracks[0].keys[1].frame: frames must be strictly increasing: 3 follows 3"},
        BadCase{"mode", withTop(R"(, "preserve": {"mode": "some"})"),
                "preserve.mode: must be none, global or local, got \"some\""},
        BadCase{"coefficients >= 0", withTop(R"(, "preserve": {"coefficients": [4, -1]})"),
                "preserve.coefficients[1]: must be >= 0, got -1"},
        BadCase{"c_0 > 0", withTop(R"(, "preserve": {"coefficients": [0, 1]})"),
                "preserve.coefficients[0]: c_0 must be > 0"},
        BadCase{"tolerance > 0", withTop(R"(, "preserve": {"tolerance": 0})"),
                "preserve.tolerance: must be > 0, got 0"},
        BadCase{"window depth", withTop(R"(, "window": {"octree_depth": 11})"),
                "window.octree_depth: must be 1 to 10, got 11"},
        BadCase{"window criterion", withTop(R"(, "window": {"criterion": "loose"})"),
                "window.criterion: must be tight, range or interval, got \"loose\""},
        BadCase{"window leaf", withTop(R"(, "window": {"leaf": "cubic"})"),
                "window.leaf: must be quadratic, linear or half, got \"cubic\""},
        BadCase{"window width > 0", withTop(R"(, "window": {"volume_rel_error": 0})"),
                "window.volume_rel_error: must be > 0, got 0"}));

// How the window shows a scene is kept in its file when the window set it, and a file without it writes none.
TEST(SceneFormat, TheWindowsSettingsReadAndWriteBack)
{
    const Scene s = parseScene(
        withTop(R"(, "window": {"octree_depth": 4, "criterion": "range", "leaf": "half", "volume_rel_error": 0.0005})"),
        "w.json");
    ASSERT_TRUE(s.window.has_value());
    EXPECT_EQ(s.window->octreeDepth, 4);
    EXPECT_EQ(s.window->criterion, "range");
    EXPECT_EQ(s.window->leaf, "half");
    EXPECT_EQ(s.window->volumeRelError, 0.0005);
    const Scene back = parseScene(sceneToJson(s), "back.json");
    EXPECT_EQ(back.window, s.window);
    EXPECT_FALSE(parseScene(kMinimal, "m.json").window.has_value());
    EXPECT_EQ(sceneToJson(parseScene(kMinimal, "m.json")).find("\"window\""), std::string::npos);
}

// Version 2 adds a capsule's half-axis; a scene is written as version 2 only when some ball has one, so a
// version 1 file round trips to the same bytes.
TEST(SceneFormat, CapsulesReadAndWriteAsVersion2)
{
    const Scene s =
        parseScene(withBall2(R"({"center": [0, 0, 0], "radius": 1, "density": 1, "axis": [0.5, -0.25, 1e-3]},
      {"center": [1, 0, 0], "radius": 1, "density": 1, "axis": [0, 0, 0]}, {"center": [2, 0, 0], "radius": 1, "density": 1})"),
                   "v2.json");
    ASSERT_EQ(s.balls.size(), 3u);
    EXPECT_EQ(s.balls[0].axis, Vec3(0.5, -0.25, 1e-3));
    EXPECT_TRUE(s.balls[0].isCapsule());
    EXPECT_FALSE(s.balls[1].isCapsule()); // a zero axis is an ordinary ball
    EXPECT_FALSE(s.balls[2].isCapsule());
    const std::string text = sceneToJson(s);
    EXPECT_NE(text.find("\"version\": 2"), std::string::npos);
    EXPECT_EQ(text.find("\"axis\""), text.rfind("\"axis\"")); // only the capsule's is written
    const Scene back = parseScene(text, "back.json");
    EXPECT_EQ(back.balls[0].axis, s.balls[0].axis);
    EXPECT_EQ(sceneToJson(back), text);
    // Without capsules the same scene is version 1, byte for byte what a version 1 file writes.
    Scene points = s;
    points.balls[0].axis = Vec3::Zero();
    const std::string v1 = sceneToJson(points);
    EXPECT_NE(v1.find("\"version\": 1"), std::string::npos);
    EXPECT_EQ(v1.find("axis"), std::string::npos);
    EXPECT_EQ(sceneToJson(parseScene(v1, "v1.json")), v1);
}

TEST(SceneFormat, Version2WithoutCapsulesReadsAsVersion1)
{
    std::string text = kMinimal;
    text.replace(text.find("\"version\": 1"), 12, "\"version\": 2");
    const Scene v2 = parseScene(text, "v2.json"), v1 = parseScene(kMinimal, "v1.json");
    EXPECT_EQ(sceneToJson(v2), sceneToJson(v1));
}

TEST(SceneFormat, MalformedJsonNamesLineAndColumn)
{
    try {
        parseScene("{\n  \"format\": \"metavol-scene\",\n  \"version\": 1,,\n}", "broken.json");
        FAIL();
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_EQ(what.rfind("broken.json: line 3, column 16: malformed JSON", 0), 0u) << what;
    }
}

} // namespace
} // namespace mv
