// Negative elements in the metaball graph (Sect. 4.1) and in preservation (Sect. 2 Step 4): a negative
// element joins no liquid, carves the sets it meets, and keeps its own R and q; elements of every type turn
// and move through an animation whose sets keep their volume.
#include "preserve/animation.h"

#include "graph/metaball_graph.h"
#include "oracle/reference_cache.h"
#include "oracle/scene_oracle.h"
#include "preserve/carving.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <cmath>

namespace mv {
namespace {

// A hundredth of the smallest tolerance compared against (1e-4): turned elements cost the oracle most, and
// the default reference tolerance would take it minutes a scene.
constexpr double kOracleTolerance = 1e-6;

Ball cube(const Vec3& centre)
{
    Ball b{centre, 1.0, 2.0};
    b.shape = Shape::Cube;
    b.size = Vec3(0.4, 0.3, 0.2);
    return b;
}

TEST(CarvingSect4_1, ANegativeElementJoinsNoSets)
{
    // Two positive balls that do not overlap each other, and a negative one that overlaps both.
    const std::vector<Ball> balls = {Ball{Vec3(0, 0, 0), 1.0, 1.0}, Ball{Vec3(2.5, 0, 0), 1.0, 1.0},
                                     Ball{Vec3(1.25, 0, 0), 1.0, -0.5}};
    const Partition sets = connectedComponents(balls);
    ASSERT_EQ(sets.size(), 3u);
    EXPECT_EQ(buildMetaballGraph(balls, 100).edges.size(), 0u);
    // But it carves both.
    EXPECT_EQ(carversOf({balls[0]}, balls).size(), 1u);
    EXPECT_EQ(carversOf({balls[1]}, balls).size(), 1u);
    EXPECT_EQ(carversOf({Ball{Vec3(9, 0, 0), 1.0, 1.0}}, balls).size(), 0u);
}

Scene carvedScene()
{
    Scene s;
    s.kernel = "blender";
    s.threshold = 0.6;
    Ball turning = cube(Vec3(0, 0, 0));
    s.balls = {turning, Ball{Vec3(0.9, 0, 0), 0.9, 2.0}, Ball{Vec3(0, 0.9, 0), 0.9, 2.0},
               Ball{Vec3(-0.6, -0.6, 0), 0.7, -1.5}};
    s.animation.frames = 12;
    const Eigen::Quaterniond start = Eigen::Quaterniond::Identity();
    const Eigen::Quaterniond end(Eigen::AngleAxisd(1.2, Vec3(0.3, 0.4, 0.8).normalized()));
    s.animation.tracks.push_back(Track{0, {TrackKey{0, Vec3(0, 0, 0), start}, TrackKey{11, Vec3(0, 0, 0.1), end}}});
    s.animation.tracks.push_back(Track{1, {TrackKey{0, Vec3(0.9, 0, 0)}, TrackKey{11, Vec3(2.6, 0, 0)}}});
    return s;
}

TEST(CarvingSect2, SetsKeepTheirVolumeAndCarversKeepTheirParameters)
{
    const Scene scene = carvedScene();
    PreserveOptions o = preserveOptionsOf(scene);
    const std::vector<FrameResult> frames = runAnimation(scene, o);
    ASSERT_EQ(frames.size(), 12u);
    const Ball& carver = scene.balls[3];
    for (const FrameResult& f : frames) {
        for (const SetResult& r : f.sets)
            EXPECT_LE(std::fabs(r.volume - r.target), o.solver.tolerance * std::max(r.target, 1e-300))
                << "frame " << f.frame;
        EXPECT_EQ(f.balls[3].ball.radius, carver.radius);
        EXPECT_EQ(f.balls[3].ball.density, carver.density);
        EXPECT_EQ(f.balls[3].weight, 0);
    }
    // The ball that leaves becomes a set of its own; the turning cube's set was solved along the way.
    EXPECT_GT(frames.back().sets.size(), frames.front().sets.size());
    EXPECT_LT(std::fabs(frames.back().totalVolume - frames.front().totalVolume),
              o.solver.tolerance * frames.front().totalVolume);
    // The cube turned with its key.
    EXPECT_NEAR(std::fabs(frames.back().balls[0].ball.rotation.dot(scene.animation.tracks[0].keys[1].rotation.value())),
                1.0, 1e-12);
}

TEST(CarvingSect2, WithoutPreservationTheCarvedBodyDrifts)
{
    const Scene scene = carvedScene();
    PreserveOptions o = preserveOptionsOf(scene);
    o.mode = PreserveMode::None;
    const std::vector<FrameResult> frames = runAnimation(scene, o);
    EXPECT_GT(std::fabs(frames.back().totalVolume - frames.front().totalVolume), 1e-2 * frames.front().totalVolume);
}

// The bundled scene of every type: the cube turns, a ball leaves as a drop and the negative ball moves; the
// true volume (the oracle's, sharing no code with the engine) of the last frame stays within the tolerance of
// the first's, where without preservation it drifts.
TEST(CarvingSect2, EveryElementSceneKeepsItsTrueVolume)
{
    const Scene scene = test::loadData("elements.json");
    const auto trueVolume = [&](const FrameResult& f, const char* name) {
        std::vector<Ball> balls;
        for (const BallResult& b : f.balls)
            balls.push_back(b.ball);
        return oracle::cachedRayVolume(oracle::oracleScene(scene.kernel, scene.threshold, balls), kOracleTolerance,
                                       oracle::referencesFile(),
                                       std::string("elements ") + name + "@" + std::to_string(f.frame));
    };
    const std::vector<FrameResult> kept = runAnimation(scene, preserveOptionsOf(scene));
    const double first = trueVolume(kept.front(), "kept"), last = trueVolume(kept.back(), "kept");
    EXPECT_LE(std::fabs(last - first), scene.preserve.tolerance * first);
    PreserveOptions none = preserveOptionsOf(scene);
    none.mode = PreserveMode::None;
    const std::vector<FrameResult> drifting = runAnimation(scene, none);
    EXPECT_GT(std::fabs(trueVolume(drifting.back(), "unkept") - first), 10 * scene.preserve.tolerance * first);
}

} // namespace
} // namespace mv
