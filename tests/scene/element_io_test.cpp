// Scene format version 3 (docs/scene-format.md, "Every element type"): Blender's element types, negative
// elements and turning keys, read, refused with the key and the version they need, and written back.
#include "error.h"
#include "scene/scene_io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace mv {
namespace {

std::string scene3(const std::string& balls, const std::string& extra = "", int version = 3)
{
    return R"({"format": "metavol-scene", "version": )" + std::to_string(version) +
           R"(, "kernel": "blender", "threshold": 0.6, "balls": [)" + balls + "]" + extra + "}";
}

TEST(ElementFormat, ReadsEveryTypeItsSizeAndRotation)
{
    const Scene s = parseScene(scene3(R"(
      {"center": [0, 0, 0], "radius": 1, "density": 2, "type": "cube", "size": [0.5, 0.3, 0.2],
       "rotation": [0.9238795325112867, 0, 0, 0.3826834323650898]},
      {"center": [1, 0, 0], "radius": 1, "density": -1.5},
      {"center": [0, 1, 0], "radius": 1, "density": 2, "type": "ellipsoid", "size": [1.5, 1, 0.5]},
      {"center": [0, 0, 1], "radius": 1, "density": 2, "type": "plane", "size": [0.4, 0.3, 9]},
      {"center": [2, 0, 0], "radius": 1, "density": 2, "type": "capsule", "size": [0.5, 0, 0],
       "rotation": [0.7071067811865476, 0, 0, 0.7071067811865476]},
      {"center": [3, 0, 0], "radius": 1, "density": 2, "axis": [0, 0, 0.5]})"),
                               "e.json");
    ASSERT_EQ(s.balls.size(), 6u);
    EXPECT_EQ(s.balls[0].type(), Shape::Cube);
    EXPECT_EQ(s.balls[0].size, Vec3(0.5, 0.3, 0.2));
    EXPECT_NEAR(s.balls[0].rotation.z(), 0.3826834323650898, 1e-15);
    EXPECT_TRUE(s.balls[1].isNegative());
    EXPECT_EQ(s.balls[1].type(), Shape::Ball);
    EXPECT_EQ(s.balls[2].type(), Shape::Ellipsoid);
    EXPECT_EQ(s.balls[3].type(), Shape::Plane);
    EXPECT_EQ(s.balls[3].size.z(), 0); // a plane has no thickness of its own
    // A capsule by its size and rotation: the half-axis is the rotated local x, here turned onto y.
    EXPECT_EQ(s.balls[4].type(), Shape::Capsule);
    EXPECT_LT((s.balls[4].axis - Vec3(0, 0.5, 0)).norm(), 1e-15);
    EXPECT_EQ(s.balls[5].type(), Shape::Capsule);
    EXPECT_TRUE(s.needsElements());
}

TEST(ElementFormat, WritesVersion3OnlyWhenTheSceneNeedsIt)
{
    const Scene capsules =
        parseScene(scene3(R"({"center": [0, 0, 0], "radius": 1, "density": 2, "axis": [0.5, 0, 0]})"), "c.json");
    EXPECT_FALSE(capsules.needsElements());
    EXPECT_NE(sceneToJson(capsules).find("\"version\": 2"), std::string::npos);
    const Scene negative = parseScene(scene3(R"({"center": [0, 0, 0], "radius": 1, "density": -2})"), "n.json");
    EXPECT_NE(sceneToJson(negative).find("\"version\": 3"), std::string::npos);
}

TEST(ElementFormat, RoundTripIsBitIdentical)
{
    const std::string text = scene3(R"(
      {"center": [0.1, 0.2, 0.3], "radius": 1.1, "density": 2.3, "type": "cube", "size": [0.5, 0.3, 0.2],
       "rotation": [0.9, 0.1, 0.2, 0.37416573867739417]},
      {"center": [1, 0, 0], "radius": 0.7, "density": -1.25, "type": "ellipsoid", "size": [1.5, 1, 0.5]},
      {"center": [2, 0, 0], "radius": 1, "density": 2, "axis": [0, 0.5, 0]})",
                                    R"(, "animation": {"frames": 9, "tracks": [{"ball": 0, "keys": [
        {"frame": 0, "center": [0, 0, 0], "rotation": [1, 0, 0, 0]},
        {"frame": 8, "center": [0, 0, 1], "rotation": [0.7071067811865476, 0, 0.7071067811865476, 0]}]}]})");
    const Scene a = parseScene(text, "a.json");
    const std::string written = sceneToJson(a);
    const Scene b = parseScene(written, "b.json");
    EXPECT_EQ(sceneToJson(b), written);
    for (size_t i = 0; i < a.balls.size(); ++i) {
        EXPECT_EQ(a.balls[i].type(), b.balls[i].type());
        EXPECT_EQ(a.balls[i].size, b.balls[i].size);
        EXPECT_EQ(a.balls[i].rotation.coeffs(), b.balls[i].rotation.coeffs());
        EXPECT_EQ(a.balls[i].density, b.balls[i].density);
        EXPECT_EQ(a.balls[i].axis, b.balls[i].axis);
    }
    ASSERT_TRUE(b.animation.tracks[0].keys[1].rotation);
    EXPECT_EQ(b.animation.tracks[0].keys[1].rotation->coeffs(), a.animation.tracks[0].keys[1].rotation->coeffs());
}

// A key's rotation turns the element spherical-linearly between keys; a turned capsule's axis turns with it.
TEST(ElementFormat, KeysTurnTheElementAndACapsulesAxis)
{
    const Scene s = parseScene(scene3(R"(
      {"center": [0, 0, 0], "radius": 1, "density": 2, "type": "cube", "size": [0.5, 0.3, 0.2]},
      {"center": [2, 0, 0], "radius": 1, "density": 2, "axis": [0.5, 0, 0]})",
                                      R"(, "animation": {"frames": 5, "tracks": [
        {"ball": 0, "keys": [{"frame": 0, "center": [0, 0, 0], "rotation": [1, 0, 0, 0]},
                             {"frame": 4, "center": [0, 0, 0], "rotation": [0, 0, 0, 1]}]},
        {"ball": 1, "keys": [{"frame": 0, "center": [2, 0, 0], "rotation": [1, 0, 0, 0]},
                             {"frame": 4, "center": [2, 0, 0], "rotation": [0.7071067811865476, 0, 0, 0.7071067811865476]}]}]})"),
                               "t.json");
    const std::vector<Ball> mid = s.ballsAtFrame(2);
    // Half way from the identity to a half turn about z: a quarter turn about z.
    const Eigen::Quaterniond quarter(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ()));
    EXPECT_NEAR(std::fabs(mid[0].rotation.dot(quarter)), 1.0, 1e-12);
    const std::vector<Ball> last = s.ballsAtFrame(4);
    EXPECT_LT((last[1].axis - Vec3(0, 0.5, 0)).norm(), 1e-15);
    const std::vector<Ball> eighth = s.ballsAtFrame(2);
    EXPECT_NEAR(eighth[1].axis.norm(), 0.5, 1e-15);
    EXPECT_NEAR(std::atan2(eighth[1].axis.y(), eighth[1].axis.x()), M_PI / 4, 1e-12);
}

struct BadElement {
    const char* rule;
    std::string text;
    const char* message;
};

class ElementRule : public ::testing::TestWithParam<BadElement> {};

TEST_P(ElementRule, RefusedWithFileKeyAndReason)
{
    const BadElement& c = GetParam();
    try {
        parseScene(c.text, "bad.json");
        FAIL() << c.rule << ": accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), std::string("bad.json: ") + c.message) << c.rule;
    }
}

INSTANTIATE_TEST_SUITE_P(
    Rules, ElementRule,
    ::testing::Values(
        BadElement{
            "type needs version 3",
            scene3(R"({"center": [0, 0, 0], "radius": 1, "density": 1, "type": "cube", "size": [1, 1, 1]})", "", 2),
            "balls[0].type: needs \"version\": 3 (this file says version 2)"},
        BadElement{"negative needs version 3", scene3(R"({"center": [0, 0, 0], "radius": 1, "density": -1})", "", 1),
                   "balls[0].density: a negative element needs \"version\": 3 (this file says version 1), got -1"},
        BadElement{"density nonzero", scene3(R"({"center": [0, 0, 0], "radius": 1, "density": 0})"),
                   "balls[0].density: must be > 0, got 0"},
        BadElement{"negative magnitude", scene3(R"({"center": [0, 0, 0], "radius": 1, "density": -1e-200})"),
                   "balls[0].density: its magnitude must be at least 1e-100, got -1e-200"},
        BadElement{"type known", scene3(R"({"center": [0, 0, 0], "radius": 1, "density": 1, "type": "torus"})"),
                   "balls[0].type: must be ball, capsule, plane, ellipsoid or cube, got \"torus\""},
        BadElement{"size required", scene3(R"({"center": [0, 0, 0], "radius": 1, "density": 1, "type": "cube"})"),
                   "balls[0].size: missing required key (a cube needs its size)"},
        BadElement{"size >= 0",
                   scene3(R"({"center": [0, 0, 0], "radius": 1, "density": 1, "type": "cube", "size": [1, -1, 1]})"),
                   "balls[0].size[1]: must be >= 0, got -1"},
        BadElement{
            "ellipsoid stretch > 0",
            scene3(R"({"center": [0, 0, 0], "radius": 1, "density": 1, "type": "ellipsoid", "size": [1, 0, 1]})"),
            "balls[0].size[1]: an ellipsoid's stretch must be > 0"},
        BadElement{"unit quaternion",
                   scene3(R"({"center": [0, 0, 0], "radius": 1, "density": 1, "type": "cube", "size": [1, 1, 1],
                              "rotation": [1, 1, 0, 0]})"),
                   "balls[0].rotation: must be a unit quaternion, but its norm is 1.4142135623730951"},
        BadElement{"quaternion four numbers",
                   scene3(R"({"center": [0, 0, 0], "radius": 1, "density": 1, "rotation": [1, 0, 0]})"),
                   "balls[0].rotation: must be a unit quaternion [w, x, y, z]: an array of four numbers"},
        BadElement{
            "capsule axis or size",
            scene3(R"({"center": [0, 0, 0], "radius": 1, "density": 1, "type": "capsule", "axis": [1, 0, 0],
                              "size": [1, 0, 0]})"),
            "balls[0]: a capsule needs its \"axis\" or its \"size\" (with its rotation), not both and not neither"},
        BadElement{"axis only on capsules",
                   scene3(R"({"center": [0, 0, 0], "radius": 1, "density": 1, "type": "cube", "axis": [1, 0, 0],
                              "size": [1, 1, 1]})"),
                   "balls[0].axis: only a capsule has an axis; a cube has a size"},
        BadElement{"key rotation needs version 3",
                   scene3(R"({"center": [0, 0, 0], "radius": 1, "density": 1})",
                          R"(, "animation": {"frames": 2, "tracks": [{"ball": 0, "keys": [
                               {"frame": 0, "center": [0, 0, 0], "rotation": [1, 0, 0, 0]}]}]})",
                          2),
                   "animation.tracks[0].keys[0].rotation: needs \"version\": 3 (this file says version 2)"},
        BadElement{"every key or none",
                   scene3(R"({"center": [0, 0, 0], "radius": 1, "density": 1})",
                          R"(, "animation": {"frames": 2, "tracks": [{"ball": 0, "keys": [
                               {"frame": 0, "center": [0, 0, 0], "rotation": [1, 0, 0, 0]},
                               {"frame": 1, "center": [0, 0, 0]}]}]})"),
                   "animation.tracks[0].keys[1].rotation: every key of a track has a rotation, or none has"}));

} // namespace
} // namespace mv
