// Sect. 3's leaf estimate: the cube cut by a plane.
#include "volume/leaf_estimate.h"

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

} // namespace
} // namespace mv
