// The oracle itself (tests/oracle/ray_volume.h): exact on shapes whose volume is known, the same whichever
// way the rays run, and blind to no liquid however small.
#include "test_support.h"

#include "field/kernel.h"
#include "fixtures/scene_family.h"
#include "oracle/scene_oracle.h"

#include <gtest/gtest.h>

#include <cmath>

namespace mv {
namespace {

class OracleSpheres : public ::testing::TestWithParam<std::string> {};

// The single-ball volumes of docs/method.md, to 1e-9 (asked for 1e-10, the quadrature meets the roots'
// rounding and takes minutes).
TEST_P(OracleSpheres, ExactOnOneBall)
{
    const Kernel& k = kernelByName(GetParam());
    for (double t0 : {0.25, 0.7, 0.95}) {
        const double exact = test::singleBallVolume(k, 1.3, 1.0, t0);
        const oracle::OracleResult r =
            oracle::rayVolume(oracle::oracleScene(GetParam(), t0, {Ball{Vec3(0.2, -0.1, 0.4), 1.3, 1.0}}), 1e-9);
        EXPECT_NEAR(r.volume, exact, 1e-9 * exact) << t0;
    }
}

INSTANTIATE_TEST_SUITE_P(Kernels, OracleSpheres, ::testing::Values("murakami", "wyvill", "nishimura"));

// Rays run along z: a scene turned any way has the same volume. (A turned scene's silhouettes cross the
// shadow breaks, so the quadrature needs many more rays for the same tolerance: 1e-6 takes seconds.)
TEST(Oracle, TheSameVolumeWhicheverWayTheRaysRun)
{
    const Scene scene = test::loadData("fig3-five-balls.json");
    const double straight = oracle::rayVolume(oracle::oracleScene(scene), 1e-9).volume;
    for (const Vec3& angles : {Vec3(0.3, 1.1, 0.7), Vec3(0, M_PI / 2, 0)}) {
        const std::vector<Ball> turned = test::transformed(scene.balls, angles.x(), angles.y(), angles.z());
        const double v = oracle::rayVolume(oracle::oracleScene(scene.kernel, scene.threshold, turned), 1e-6).volume;
        EXPECT_NEAR(v, straight, 1e-6 * straight);
    }
}

// Liquid far smaller than its ball, and a pair far apart, are all found (no quadrature node needs to fall in
// them: the search between probes is bounded by F's Lipschitz constant).
TEST(Oracle, FindsTinyAndDistantLiquid)
{
    const Kernel& k = kernelByName("murakami");
    const double tiny = test::singleBallVolume(k, 1, 1, 0.999);
    EXPECT_NEAR(
        oracle::rayVolume(oracle::oracleScene("murakami", 0.999, {Ball{Vec3(0.1, 0.2, 0.3), 1, 1}}), 1e-8).volume, tiny,
        1e-6 * tiny);
    const double two = 2 * test::singleBallVolume(k, 1, 1, 0.5);
    EXPECT_NEAR(
        oracle::rayVolume(
            oracle::oracleScene("murakami", 0.5, {Ball{Vec3::Zero(), 1, 1}, Ball{Vec3(1000, 3, 0), 1, 1}}), 1e-10)
            .volume,
        two, 1e-10 * two);
}

// An element crosses to the oracle with its type, size and rotation (w, x, y, z), a capsule with its world axis.
TEST(Oracle, ASceneElementCrossesWithItsTypeSizeAndRotation)
{
    Ball cube;
    cube.center = Vec3(0.1, 0.2, 0.3);
    cube.density = -1.5;
    cube.shape = Shape::Cube;
    cube.size = Vec3(0.5, 0.3, 0.2);
    cube.rotation = Eigen::Quaterniond(0.8, 0.3, -0.4, 0.33).normalized();
    Ball capsule;
    capsule.axis = Vec3(0.4, 0, 0.1);
    const oracle::OracleScene scene = oracle::oracleScene("blender", 0.6, {cube, capsule});
    ASSERT_EQ(scene.balls.size(), 2u);
    const oracle::OracleBall& c = scene.balls[0];
    EXPECT_EQ(c.type, oracle::ElementType::Cube);
    EXPECT_EQ(c.density, -1.5);
    EXPECT_EQ(c.size, (std::array<double, 3>{0.5, 0.3, 0.2}));
    EXPECT_EQ(c.rotation,
              (std::array<double, 4>{cube.rotation.w(), cube.rotation.x(), cube.rotation.y(), cube.rotation.z()}));
    EXPECT_GT(c.rotation[0], 0.7); // w first
    EXPECT_EQ(scene.balls[1].type, oracle::ElementType::Capsule);
    EXPECT_EQ(scene.balls[1].halfAxis, (std::array<double, 3>{0.4, 0, 0.1}));
}

} // namespace
} // namespace mv
