// Capsules: a lone capsule's volume is exact, a cylinder of length 2 |a| between two half spheres of radius
// r0 = s0 R with q f(s0) = T0, so the subdivision (Sect. 3) is checked against it for every kernel, as
// SingleBallSect3 checks a ball: the estimate, its certified bounds, and error control with --certified.
#include "test_support.h"

#include "field/kernel.h"
#include "oracle/reference_cache.h"
#include "oracle/scene_oracle.h"
#include "volume/error_control.h"
#include "volume/octree_volume.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

namespace mv {
namespace {

constexpr double kThreshold = 0.25;

// Tilted, so that the lattice's axes are not the capsule's.
Ball loneCapsule()
{
    return Ball{Vec3(0.1, -0.2, 0.3), 1.0, 1.0, Vec3(0.6, -0.3, 0.45)};
}

double exactCapsuleVolume(const Kernel& kernel, const Ball& b)
{
    const double r = kernel.radiusAtLevel(kThreshold / b.density) * b.radius;
    return std::numbers::pi * r * r * 2 * b.axis.norm() + 4.0 / 3.0 * std::numbers::pi * r * r * r;
}

class LoneCapsule : public ::testing::TestWithParam<std::string> {};

TEST_P(LoneCapsule, EstimateAndBoundsHoldTheExactVolumeAndConverge)
{
    const Kernel& kernel = kernelByName(GetParam());
    const Field field({loneCapsule()}, kernel, kThreshold);
    const double exact = exactCapsuleVolume(kernel, loneCapsule());
    double previousError = INFINITY;
    for (int depth : {5, 6, 7, 8}) {
        SubdivisionOptions o;
        o.depth = depth;
        const VolumeResult r = subdivisionVolume(field, o);
        EXPECT_LE(r.lower, exact) << "depth " << depth;
        EXPECT_GE(r.upper, exact) << "depth " << depth;
        EXPECT_LE(r.lower, r.volume);
        EXPECT_GE(r.upper, r.volume);
        const double error = std::fabs(r.volume - exact) / exact;
        // Past 1e-6 the error is the lattice's placement noise, which need not fall level by level.
        if (previousError > 1e-6)
            EXPECT_LT(error, previousError) << "depth " << depth;
        previousError = error;
        char text[32];
        std::snprintf(text, sizeof text, "%.3g", error);
        RecordProperty(GetParam() + "_depth" + std::to_string(depth) + "_relerror", text);
    }
    EXPECT_LT(previousError, 1e-5);
}

TEST_P(LoneCapsule, EveryCriterionGivesTheSameEstimate)
{
    const Field field({loneCapsule()}, kernelByName(GetParam()), kThreshold);
    SubdivisionOptions o;
    o.depth = 6;
    o.criterion = Criterion::Tight;
    const VolumeResult tight = subdivisionVolume(field, o);
    for (Criterion c : {Criterion::Interval, Criterion::Range}) {
        o.criterion = c;
        EXPECT_EQ(subdivisionVolume(field, o).volume, tight.volume);
    }
}

TEST_P(LoneCapsule, CertifiedErrorControlEnclosesTheExactVolume)
{
    const Kernel& kernel = kernelByName(GetParam());
    const Field field({loneCapsule()}, kernel, kThreshold);
    const double exact = exactCapsuleVolume(kernel, loneCapsule());
    for (bool certified : {false, true}) {
        ErrorControlOptions control;
        control.relError = 1e-3;
        control.certified = certified;
        const ControlledVolume c = refineToRelativeError(field, SubdivisionOptions{}, control);
        EXPECT_TRUE(c.converged) << c.stopReason;
        EXPECT_LE(c.estimate.lower, exact);
        EXPECT_GE(c.estimate.upper, exact);
        EXPECT_LT(std::fabs(c.estimate.volume - exact), 1e-3 * exact);
        if (certified)
            EXPECT_LE(c.estimate.upper - c.estimate.lower, 2e-3 * c.estimate.lower);
    }
}

// A capsule whose axis is zero is the ball it stands for, to the bit.
TEST_P(LoneCapsule, ZeroAxisIsAnOrdinaryBall)
{
    const Kernel& kernel = kernelByName(GetParam());
    Ball b = loneCapsule();
    b.axis = Vec3::Zero();
    SubdivisionOptions o;
    o.depth = 6;
    const Field point({Ball{b.center, b.radius, b.density}}, kernel, kThreshold);
    const Field zero({b}, kernel, kThreshold);
    EXPECT_EQ(subdivisionVolume(point, o).volume, subdivisionVolume(zero, o).volume);
}

// The independent oracle (tests/oracle: ray roots of the segment distance, no engine code) on the lone
// capsule, against its exact volume, and on data/capsules.json, where no closed form exists: error control's
// estimate within the target and its certified bounds holding the oracle's volume.
TEST_P(LoneCapsule, OracleAgreesWithTheExactVolume)
{
    const Kernel& kernel = kernelByName(GetParam());
    const double exact = exactCapsuleVolume(kernel, loneCapsule());
    const double oracle =
        oracle::referenceVolume(oracle::oracleScene(GetParam(), kThreshold, {loneCapsule()}), "capsule-" + GetParam());
    EXPECT_NEAR(oracle, exact, 1e-7 * exact);
}

TEST(CapsuleScene, ErrorControlMatchesTheOracleOnEveryKeyFrame)
{
    const Scene scene = test::loadData("capsules.json");
    for (int frame : {0, 39}) {
        const double truth =
            oracle::referenceVolume(oracle::oracleScene(scene, frame), "capsules@" + std::to_string(frame));
        const Field field(scene.ballsAtFrame(frame), kernelByName(scene.kernel), scene.threshold);
        for (bool certified : {false, true}) {
            ErrorControlOptions control;
            control.relError = 1e-4;
            control.certified = certified;
            const ControlledVolume c = refineToRelativeError(field, SubdivisionOptions{}, control);
            EXPECT_TRUE(c.converged) << c.stopReason;
            EXPECT_LE(c.estimate.lower, truth) << "frame " << frame;
            EXPECT_GE(c.estimate.upper, truth) << "frame " << frame;
            EXPECT_LT(std::fabs(c.estimate.volume - truth), 1e-4 * truth) << "frame " << frame;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Kernels, LoneCapsule, ::testing::Values("murakami", "wyvill", "nishimura", "blender"));

} // namespace
} // namespace mv
