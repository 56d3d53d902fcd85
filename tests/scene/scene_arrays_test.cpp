// A scene from arrays: the scene reader's rules, with the arrays named in the messages.
#include "scene/scene_arrays.h"

#include "error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

namespace mv {
namespace {

struct Arrays {
    std::vector<double> centers{0, 0, 0, 1.5, 0, 0};
    std::vector<double> radii{1, 1}, densities{1, 1};
    SceneArrays a;

    Arrays()
    {
        a.balls = 2;
        a.centers = centers.data();
        a.radii = radii.data();
        a.densities = densities.data();
    }
};

std::string problemWith(const std::function<void(Arrays&)>& change)
{
    Arrays arrays;
    change(arrays);
    try {
        sceneFromArrays(arrays.a);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(SceneFromArrays, HoldsTheArrays)
{
    Arrays arrays;
    arrays.a.tracks = {Track{1, {TrackKey{0, Vec3(1.5, 0, 0)}, TrackKey{9, Vec3(4, 0, 0)}}}};
    arrays.a.frames = 10;
    const Scene s = sceneFromArrays(arrays.a);
    ASSERT_EQ(s.balls.size(), 2u);
    EXPECT_EQ(s.balls[1].center, Vec3(1.5, 0, 0));
    EXPECT_EQ(s.ballsAtFrame(9)[1].center, Vec3(4, 0, 0));
}

TEST(SceneFromArrays, ABadValueIsNamedByItsArrayAndElement)
{
    EXPECT_EQ(problemWith([](Arrays& x) { x.radii[1] = -1; }), "radii[1]: must be > 0, got -1");
    EXPECT_EQ(problemWith([](Arrays& x) { x.centers[4] = NAN; }), "centers[1, 1]: must be finite");
    EXPECT_EQ(problemWith([](Arrays& x) { x.densities[0] = 1e200; }), "densities[0]: must be at most 1e+100 in "
                                                                      "magnitude, got 1e+200");
    EXPECT_EQ(problemWith([](Arrays& x) { x.a.kernel = "blinn"; }),
              "kernel: unknown kernel \"blinn\" (known: murakami, wyvill, nishimura, blender)");
    EXPECT_EQ(problemWith([](Arrays& x) { x.a.preserve.coefficients = {0, 1}; }), "coefficients[0]: c_0 must be > 0");
    EXPECT_EQ(problemWith([](Arrays& x) { x.a.frames = 0; }),
              "frames: must be an integer >= 1 (and at most 100000000), got 0");
    EXPECT_EQ(problemWith([](Arrays& x) {
                  x.a.tracks = {Track{0, {TrackKey{3, {}}, TrackKey{3, {}}}}};
              }),
              "tracks[0].frames[1]: frames must be strictly increasing: 3 follows 3");
}

} // namespace
} // namespace mv
