// Sect. 3's leaf estimate: the cube cut by a plane, and the quadratic rule's integral over that cut.
#include "volume/leaf_estimate.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <random>

namespace mv {
namespace {

double sampledFraction(const Vec3& n, double alpha, int m)
{
    long inside = 0;
    for (int i = 0; i < m; ++i)
        for (int j = 0; j < m; ++j)
            for (int k = 0; k < m; ++k) {
                const Vec3 u((i + 0.5) / m, (j + 0.5) / m, (k + 0.5) / m);
                inside += n.dot(u) < alpha;
            }
    return double(inside) / (double(m) * m * m);
}

TEST(CubeHalfspaceFraction, MatchesDenseSamplingForRandomPlanes)
{
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> d(-1, 1);
    for (int t = 0; t < 200; ++t) {
        Vec3 n(d(rng), d(rng), d(rng));
        if (t % 5 == 0)
            n[t % 3] = 0;
        if (t % 7 == 0)
            n[(t + 1) % 3] *= 1e-9;
        const double alpha = d(rng) * 1.5;
        EXPECT_NEAR(cubeHalfspaceFraction(n, alpha), sampledFraction(n, alpha, 120), 0.02) << t;
    }
}

TEST(CubeHalfspaceFraction, SymmetricAndExactOnSimpleCases)
{
    EXPECT_DOUBLE_EQ(cubeHalfspaceFraction(Vec3(1, 0, 0), 0.3), 0.3);
    EXPECT_DOUBLE_EQ(cubeHalfspaceFraction(Vec3(1, 1, 1), 1.5), 0.5);
    EXPECT_NEAR(cubeHalfspaceFraction(Vec3(1, 1, 1), 0.5), 0.125 / 6, 1e-15); // the corner simplex
    for (double a : {0.1, 0.4, 0.77, 1.3}) {
        const Vec3 n(0.3, -0.5, 0.9);
        EXPECT_NEAR(cubeHalfspaceFraction(n, a) + cubeHalfspaceFraction(-n, -a), 1.0, 1e-12);
    }
    EXPECT_EQ(cubeHalfspaceFraction(Vec3(0, 0, 0), 0.1), 1.0);
    EXPECT_EQ(cubeHalfspaceFraction(Vec3(0, 0, 0), -0.1), 0.0);
}

// The integral of (1/2) x^T H x over the plane's section of the box, by a dense grid of the plane.
double sampledSectionIntegral(double a, const Vec3& g, const Eigen::Matrix3d& h, const Vec3& half, int m)
{
    const Vec3 n = g.normalized();
    const Vec3 u = (std::fabs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(n).normalized();
    const Vec3 v = n.cross(u);
    const Vec3 foot = (-a / g.squaredNorm()) * g;
    const double reach = half.norm(), step = 2 * reach / m;
    double sum = 0;
    for (int i = 0; i < m; ++i)
        for (int j = 0; j < m; ++j) {
            const Vec3 x = foot + (-reach + (i + 0.5) * step) * u + (-reach + (j + 0.5) * step) * v;
            if ((x.cwiseAbs().array() <= half.array()).all())
                sum += 0.5 * x.dot(h * x) * step * step;
        }
    return sum;
}

TEST(PlaneSectionQuadraticIntegral, ExactOnAnAxisAlignedSection)
{
    // The plane z = 0.5 cuts the box |x| <= 1, |y| <= 2, |z| <= 3 in the rectangle [-1, 1] x [-2, 2].
    const Vec3 half(1, 2, 3);
    const Eigen::Matrix3d h = Eigen::Vector3d(0.7, -1.3, 2.0).asDiagonal();
    const double expected = 0.5 * (0.7 * 8.0 / 3 - 1.3 * 32.0 / 3 + 2.0 * 0.25 * 8);
    EXPECT_NEAR(planeSectionQuadraticIntegral(-0.5, Vec3(0, 0, 1), h, half), expected, 1e-12);
    EXPECT_NEAR(planeSectionQuadraticIntegral(0.5, Vec3(0, 0, -1), h, half), expected, 1e-12);
    EXPECT_EQ(planeSectionQuadraticIntegral(-3.5, Vec3(0, 0, 1), h, half), 0.0); // the plane misses the box
}

TEST(PlaneSectionQuadraticIntegral, MatchesDenseSamplingForRandomPlanes)
{
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> d(-1, 1);
    for (int t = 0; t < 60; ++t) {
        Vec3 g(d(rng), d(rng), d(rng));
        if (t % 6 == 0)
            g[t % 3] = 0; // sections parallel to an axis
        const Vec3 half(0.5 + 0.5 * std::fabs(d(rng)), 0.5 + 0.5 * std::fabs(d(rng)), 0.5 + 0.5 * std::fabs(d(rng)));
        const double a = d(rng) * 0.8 * g.norm();
        Eigen::Matrix3d h;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j <= i; ++j)
                h(i, j) = h(j, i) = d(rng);
        const double exact = planeSectionQuadraticIntegral(a, g, h, half);
        const double sampled = sampledSectionIntegral(a, g, h, half, 800);
        EXPECT_NEAR(exact, sampled, 0.01 * std::max(1.0, std::fabs(sampled))) << t;
    }
}

} // namespace
} // namespace mv
