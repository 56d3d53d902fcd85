// The oracle on Blender's other element types and on negative elements (tests/oracle/ray_volume.h), against
// closed forms: with the blender kernel f(u) = (1 - u)^3 a lone element of density q at threshold T is the set
// D < r0, r0 = R sqrt(1 - (T / q)^(1/3)), its skeleton grown by r0. Needs only the oracle and GoogleTest.
#include "oracle/ray_volume.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

namespace mv::oracle {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kThreshold = 0.6;
constexpr double kDensity = 2.0;
constexpr double kRadius = 1.1;

// r0 of a lone blender element.
double grownBy(double radius, double density, double threshold)
{
    return radius * std::sqrt(1 - std::cbrt(threshold / density));
}

// Steiner's formula: the box of edges a, b, c grown by r.
double grownBox(double a, double b, double c, double r)
{
    return a * b * c + 2 * (a * b + b * c + c * a) * r + kPi * (a + b + c) * r * r + 4.0 / 3.0 * kPi * r * r * r;
}

OracleScene lone(const OracleBall& element)
{
    return {"blender", kThreshold, {element}};
}

OracleBall element(ElementType type, std::array<double, 3> size, std::array<double, 4> rotation = {1, 0, 0, 0},
                   std::array<double, 3> center = {})
{
    OracleBall b;
    b.center = center;
    b.radius = kRadius;
    b.density = kDensity;
    b.type = type;
    b.size = size;
    b.rotation = rotation;
    return b;
}

// Arbitrary turns (normalised by the oracle) and a centre off every axis.
constexpr std::array<double, 4> kTurn = {0.8, 0.3, -0.4, 0.33};
constexpr std::array<double, 4> kOtherTurn = {0.1, -0.7, 0.2, 0.6};
constexpr std::array<double, 3> kOffAxis = {0.37, -0.21, 0.55};

// What rounding of the roots adds to the quadrature's error, which its estimate does not count: a ray's
// roots are exact to a few ulps of the coordinates.
constexpr double kRounding = 1e-12;

// The volume against the closed form, and the quadrature's own error estimate covering the true error.
void expectClosedForm(const OracleScene& scene, double exact, double relTolerance, const std::string& what)
{
    const OracleResult r = rayVolume(scene, relTolerance);
    const double error = std::fabs(r.volume - exact);
    std::printf("  %-26s V %.15g closed form %.15g |error| %.2e estimate %.2e rays %llu\n", what.c_str(), r.volume,
                exact, error, r.errorEstimate, (unsigned long long)r.rays);
    EXPECT_NEAR(r.volume, exact, relTolerance * exact) << what;
    EXPECT_LE(error, r.errorEstimate + kRounding * exact) << what;
}

// Each type straight, turned, and turned another way with its centre off the axes: the same volume.
void expectEveryPose(ElementType type, std::array<double, 3> size, double exact, double relTolerance)
{
    expectClosedForm(lone(element(type, size)), exact, relTolerance, "straight");
    expectClosedForm(lone(element(type, size, kTurn)), exact, relTolerance, "turned");
    expectClosedForm(lone(element(type, size, kOtherTurn, kOffAxis)), exact, relTolerance, "turned, off the axes");
}

TEST(ElementOracle, ALoneCubeIsItsBoxGrownByR0)
{
    const double r0 = grownBy(kRadius, kDensity, kThreshold);
    expectEveryPose(ElementType::Cube, {0.5, 0.3, 0.2}, grownBox(1.0, 0.6, 0.4, r0), 1e-7);
}

TEST(ElementOracle, ALonePlaneIsItsRectangleGrownByR0)
{
    const double r0 = grownBy(kRadius, kDensity, kThreshold);
    expectEveryPose(ElementType::Plane, {0.5, 0.3, 0.0}, grownBox(1.0, 0.6, 0.0, r0), 1e-7);
}

TEST(ElementOracle, ALoneCapsuleIsACylinderAndTwoHalfBalls)
{
    const double r0 = grownBy(kRadius, kDensity, kThreshold), sx = 0.7;
    const double exact = kPi * r0 * r0 * 2 * sx + 4.0 / 3.0 * kPi * r0 * r0 * r0;
    expectEveryPose(ElementType::Capsule, {sx, 0, 0}, exact, 1e-7);
    // The world half-axis form of the same capsule, turned the same way: local x is R e_x.
    const double w = 0.8, x = 0.3, y = -0.4, z = 0.33, n2 = w * w + x * x + y * y + z * z;
    OracleBall b = element(ElementType::Capsule, {}, {1, 0, 0, 0}, kOffAxis);
    b.halfAxis = {sx * (1 - 2 * (y * y + z * z) / n2), sx * 2 * (x * y + w * z) / n2, sx * 2 * (x * z - w * y) / n2};
    expectClosedForm(lone(b), exact, 1e-7, "half-axis form");
}

TEST(ElementOracle, ALoneEllipsoidIsTheBallOfR0Stretched)
{
    const double r0 = grownBy(kRadius, kDensity, kThreshold);
    expectEveryPose(ElementType::Ellipsoid, {1.5, 1.0, 0.5}, 4.0 / 3.0 * kPi * r0 * r0 * r0 * 1.5 * 1.0 * 0.5, 1e-7);
}

// The kernels' f(u), written out again here (paper Eqs. 2-4 and Blender's), for the r0 of the others.
double kernelProfile(const std::string& kernel, double u)
{
    if (kernel == "murakami")
        return (1 - u) * (1 - u);
    if (kernel == "wyvill")
        return ((-4.0 / 9 * u + 17.0 / 9) * u - 22.0 / 9) * u + 1;
    if (kernel == "nishimura")
        return u <= 1.0 / 9 ? 1 - 3 * u : 1.5 * (1 - std::sqrt(u)) * (1 - std::sqrt(u));
    return (1 - u) * (1 - u) * (1 - u);
}

class ElementOracleKernels : public ::testing::TestWithParam<std::string> {};

// The same grown box with each kernel's r0 = R sqrt(u0), f(u0) = T / q (by bisection: f decreases).
TEST_P(ElementOracleKernels, ALoneTurnedCubeIsItsBoxGrownByTheKernelsR0)
{
    double below = 0, above = 1;
    for (int it = 0; it < 200; ++it) {
        const double m = 0.5 * (below + above);
        (kernelProfile(GetParam(), m) > kThreshold / kDensity ? below : above) = m;
    }
    const double r0 = kRadius * std::sqrt(0.5 * (below + above));
    OracleBall cube = element(ElementType::Cube, {0.5, 0.3, 0.2}, kTurn, kOffAxis);
    expectClosedForm({GetParam(), kThreshold, {cube}}, grownBox(1.0, 0.6, 0.4, r0), 1e-6, GetParam());
}

INSTANTIATE_TEST_SUITE_P(Kernels, ElementOracleKernels,
                         ::testing::Values("murakami", "wyvill", "nishimura", "blender"));

OracleBall ball(std::array<double, 3> center, double radius, double density)
{
    OracleBall b;
    b.center = center;
    b.radius = radius;
    b.density = density;
    return b;
}

double sphereVolume(double r)
{
    return 4.0 / 3.0 * kPi * r * r * r;
}

TEST(ElementOracle, ANegativeBallOnAPositiveOneLeavesTheBallOfTheirDifference)
{
    const OracleScene scene{"blender", 0.3, {ball(kOffAxis, 1.2, 2.0), ball(kOffAxis, 1.2, -1.2)}};
    expectClosedForm(scene, sphereVolume(grownBy(1.2, 0.8, 0.3)), 1e-8, "q 2 - 1.2");
}

// Far to the side, and far along the same rays (its shadow covers the ball's, its influence region misses it).
TEST(ElementOracle, AFarNegativeElementChangesNothing)
{
    for (const std::array<double, 3>& at : {std::array<double, 3>{6, 1, -2}, std::array<double, 3>{0.2, 0.3, 4}}) {
        OracleBall carver = element(ElementType::Cube, {0.4, 0.4, 0.4}, kTurn, at);
        carver.density = -3;
        const OracleScene scene{"blender", kThreshold, {ball({}, 1, kDensity), carver}};
        expectClosedForm(scene, sphereVolume(grownBy(1, kDensity, kThreshold)), 1e-8, "far negative cube");
    }
}

TEST(ElementOracle, AnOverlappingNegativeElementLowersTheVolume)
{
    const double alone = sphereVolume(grownBy(1, kDensity, kThreshold));
    for (ElementType type : {ElementType::Ball, ElementType::Ellipsoid, ElementType::Cube}) {
        OracleBall carver = element(type, {0.4, 0.3, 0.5}, kTurn, {0.7, 0.1, 0.2});
        carver.density = -1.5;
        const OracleResult r = rayVolume({"blender", kThreshold, {ball({}, 1, kDensity), carver}}, 1e-7);
        std::printf("  carved by type %d: V %.12g alone %.12g estimate %.2e\n", int(type), r.volume, alone,
                    r.errorEstimate);
        EXPECT_GT(r.volume, 0);
        EXPECT_LT(r.volume + 100 * r.errorEstimate, alone);
    }
}

TEST(ElementOracle, NegativeElementsAloneHoldNoLiquid)
{
    OracleBall cube = element(ElementType::Cube, {0.5, 0.3, 0.2}, kTurn);
    cube.density = -2;
    const OracleResult r = rayVolume({"blender", kThreshold, {ball({}, 1, -2), cube}}, 1e-8);
    EXPECT_EQ(r.volume, 0);
    EXPECT_EQ(r.errorEstimate, 0);
    const RayLength ray = rayLength({"blender", kThreshold, {ball({}, 1, -2), cube}}, 0, 0);
    EXPECT_EQ(ray.length, 0);
    EXPECT_LE(ray.positiveBound, -kThreshold);
}

// A negative ball inside a positive one with the same centre hollows it: a spherical shell, whose radii are
// the roots of the radial field (1 - r^2)^3 - (1 - (r / Rn)^2)^3 = T, found here by bisection.
TEST(ElementOracle, ANegativeBallInsideAPositiveOneLeavesAShell)
{
    const double rn = 0.5, t = 0.1;
    auto radial = [&](double r) {
        const double a = 1 - r * r, b = std::max(0.0, 1 - r * r / (rn * rn));
        return a * a * a - b * b * b - t;
    };
    double inside = rn, outside = 0; // the field rises from -T at the centre to its peak at rn
    for (int it = 0; it < 200; ++it) {
        const double m = 0.5 * (inside + outside);
        (radial(m) > 0 ? inside : outside) = m;
    }
    const double inner = 0.5 * (inside + outside), outer = grownBy(1, 1, t);
    const OracleScene scene{"blender", t, {ball(kOffAxis, 1, 1), ball(kOffAxis, rn, -1)}};
    const RayLength through = rayLength(scene, kOffAxis[0], kOffAxis[1]);
    EXPECT_EQ(through.roots, 4);
    EXPECT_NEAR(through.length, 2 * (outer - inner), 1e-13);
    expectClosedForm(scene, sphereVolume(outer) - sphereVolume(inner), 1e-8, "shell");
}

} // namespace
} // namespace mv::oracle
