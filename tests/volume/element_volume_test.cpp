// Volumes of Blender's element types and of negative elements (Sect. 3 on fields of any element type):
// error control's estimate and its certified bounds against the closed forms of a lone element, turned
// off the lattice's axes, for every kernel: a plane, cube or capsule alone is the Minkowski sum of its
// rectangle, box or segment and the ball of r0 (Steiner's formula), an ellipsoid the stretched ball.
#include "test_support.h"

#include "field/field.h"
#include "field/kernel.h"
#include "oracle/reference_cache.h"
#include "oracle/scene_oracle.h"
#include "volume/error_control.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace mv {
namespace {

// A hundredth of the smallest tolerance compared against (1e-4): turned elements cost the oracle most, and
// the default reference tolerance would take it minutes a scene.
constexpr double kOracleTolerance = 1e-6;

constexpr double kThreshold = 0.25;
constexpr double kPi = std::numbers::pi;

Ball turnedElement(Shape shape, const Vec3& size)
{
    Ball b{Vec3(0.1, -0.2, 0.3), 1.0, 1.3};
    b.shape = shape;
    b.size = size;
    b.rotation = Eigen::Quaterniond(0.9, 0.1, 0.2, 0.3).normalized();
    if (shape == Shape::Capsule) {
        b.shape = Shape::Ball;
        b.axis = b.rotation * Vec3(size.x(), 0, 0);
    }
    return b;
}

// Steiner's formula for the box of edges a, b, c grown by r.
double grownBox(double a, double b, double c, double r)
{
    return a * b * c + 2 * (a * b + b * c + c * a) * r + kPi * (a + b + c) * r * r + 4.0 / 3.0 * kPi * r * r * r;
}

double exactVolume(const Kernel& kernel, const Ball& b)
{
    const double r = kernel.radiusAtLevel(kThreshold / b.density) * b.radius;
    const Vec3 e = 2 * b.size;
    switch (b.type()) {
    case Shape::Cube: return grownBox(e.x(), e.y(), e.z(), r);
    case Shape::Plane: return grownBox(e.x(), e.y(), 0, r);
    case Shape::Capsule: return grownBox(2 * b.axis.norm(), 0, 0, r);
    case Shape::Ellipsoid: return 4.0 / 3.0 * kPi * r * r * r * b.size.prod();
    case Shape::Ball: break;
    }
    return 4.0 / 3.0 * kPi * r * r * r;
}

struct Case {
    std::string kernel;
    Shape shape;
    Vec3 size;
};

class LoneElement : public ::testing::TestWithParam<Case> {};

TEST_P(LoneElement, EstimateAndCertifiedBoundsHoldTheExactVolume)
{
    const Case& c = GetParam();
    const Kernel& kernel = kernelByName(c.kernel);
    const Ball b = turnedElement(c.shape, c.size);
    // A far negative element puts the field on the element loops even for the capsule and adds nothing here.
    const Field field({b, Ball{Vec3(30, 0, 0), 1.0, -1.0}}, kernel, kThreshold);
    const double exact = exactVolume(kernel, b);
    for (double relError : {1e-3, 1e-4}) {
        for (bool certified : {false, true}) {
            ErrorControlOptions control;
            control.relError = relError;
            control.certified = certified;
            const ControlledVolume v = refineToRelativeError(field, SubdivisionOptions{}, control);
            EXPECT_TRUE(v.converged) << v.stopReason;
            EXPECT_LE(std::fabs(v.estimate.volume - exact), relError * exact) << relError << " " << certified;
            EXPECT_LE(std::fabs(v.estimate.volume - exact), v.estimate.estimatedError) << relError;
            if (certified) {
                EXPECT_LE(v.estimate.lower, exact) << relError;
                EXPECT_GE(v.estimate.upper, exact) << relError;
            }
        }
    }
}

std::vector<Case> cases()
{
    std::vector<Case> out;
    for (const char* k : {"murakami", "wyvill", "nishimura", "blender"}) {
        out.push_back({k, Shape::Cube, Vec3(0.5, 0.3, 0.2)});
        out.push_back({k, Shape::Plane, Vec3(0.6, 0.25, 0)});
        out.push_back({k, Shape::Ellipsoid, Vec3(1.6, 0.7, 1.0)});
        out.push_back({k, Shape::Capsule, Vec3(0.5, 0, 0)});
    }
    return out;
}

INSTANTIATE_TEST_SUITE_P(Types, LoneElement, ::testing::ValuesIn(cases()),
                         [](const auto& info) { return info.param.kernel + "_" + toString(info.param.shape); });

// A negative ball on a positive one of the same centre and R leaves the sphere of a lone ball of density
// q1 - q2: the densities add.
TEST(NegativeElement, CoincidentNegativeBallLowersTheDensity)
{
    const Kernel& kernel = kernelByName("blender");
    const Ball positive{Vec3(0.1, 0.2, 0.3), 1.0, 2.0}, negative{Vec3(0.1, 0.2, 0.3), 1.0, -1.2};
    const double exact = exactVolume(kernel, Ball{positive.center, 1.0, 0.8});
    ErrorControlOptions control;
    control.relError = 1e-4;
    control.certified = true;
    const ControlledVolume v =
        refineToRelativeError(Field({positive, negative}, kernel, kThreshold), SubdivisionOptions{}, control);
    EXPECT_LE(v.estimate.lower, exact);
    EXPECT_GE(v.estimate.upper, exact);
}

TEST(NegativeElement, OnlyNegativeElementsHoldNoLiquid)
{
    const Field field({Ball{Vec3::Zero(), 1.0, -2.0}, Ball{Vec3(0.5, 0, 0), 1.0, -1.0}}, kernelByName("murakami"),
                      kThreshold);
    ErrorControlOptions control;
    control.relError = 1e-3;
    const ControlledVolume v = refineToRelativeError(field, SubdivisionOptions{}, control);
    EXPECT_EQ(v.estimate.volume, 0);
    EXPECT_EQ(v.estimate.upper, 0);
}

// The independent oracle (tests/oracle: ray roots of each element's distance in its frame, no engine code) on
// the bundled scene of every type with a negative element, at its first and last frames: the certified
// bounds hold its volume at 1e-3 and 1e-4, and the estimate lies within the target and covers the truth.
TEST(EveryElementScene, CertifiedBoundsAndEstimateHoldTheOracle)
{
    const Scene scene = test::loadData("elements.json");
    for (int frame : {0, scene.animation.frames - 1}) {
        const double truth = oracle::cachedRayVolume(oracle::oracleScene(scene, frame), kOracleTolerance,
                                                     oracle::referencesFile(), "elements@" + std::to_string(frame));
        const Field field(scene.ballsAtFrame(frame), kernelByName(scene.kernel), scene.threshold);
        for (double relError : {1e-3, 1e-4})
            for (bool certified : {false, true}) {
                ErrorControlOptions control;
                control.relError = relError;
                control.certified = certified;
                const ControlledVolume c = refineToRelativeError(field, SubdivisionOptions{}, control);
                EXPECT_TRUE(c.converged) << c.stopReason;
                EXPECT_LE(c.estimate.lower, truth) << "frame " << frame << " " << relError;
                EXPECT_GE(c.estimate.upper, truth) << "frame " << frame << " " << relError;
                EXPECT_LE(std::fabs(c.estimate.volume - truth), relError * truth) << "frame " << frame;
                EXPECT_LE(std::fabs(c.estimate.volume - truth), c.estimate.estimatedError) << "frame " << frame;
            }
    }
}

} // namespace
} // namespace mv
