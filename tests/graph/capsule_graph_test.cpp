// Condition I (Sect. 4.1) with capsules: two balls are joined when their skeletons, centre or segment, are
// closer than R_i + R_j. The graph is checked against every pair's distance found by dense sampling.
#include "graph/metaball_graph.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace mv {
namespace {

double sampledSkeletonDistance(const Ball& a, const Ball& b)
{
    const int n = a.isCapsule() && b.isCapsule() ? 300 : 3000;
    double best = INFINITY;
    for (int i = 0; i <= (a.isCapsule() ? n : 0); ++i)
        for (int j = 0; j <= (b.isCapsule() ? n : 0); ++j) {
            const Vec3 x = a.center + (a.isCapsule() ? -1 + 2.0 * i / n : 0.0) * a.axis;
            const Vec3 y = b.center + (b.isCapsule() ? -1 + 2.0 * j / n : 0.0) * b.axis;
            best = std::min(best, (x - y).norm());
        }
    return best;
}

TEST(CapsuleGraph, ConditionIMatchesBruteForce)
{
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> u(-4, 4), axis(-1.5, 1.5), radius(0.3, 1.0);
    std::vector<Ball> balls;
    for (int i = 0; i < 60; ++i) {
        Ball b{Vec3(u(rng), u(rng), u(rng)), radius(rng), 1.0};
        if (i % 3 != 0)
            b.axis = Vec3(axis(rng), axis(rng), axis(rng));
        if (i % 7 == 0)
            b.axis = Vec3(axis(rng), 0, 0); // along a coordinate axis, and some parallel to each other
        balls.push_back(b);
    }
    const MetaballGraph g = buildMetaballGraph(balls);
    int edges = 0, checked = 0;
    for (uint32_t i = 0; i < balls.size(); ++i)
        for (uint32_t j = i + 1; j < balls.size(); ++j) {
            const double reach = balls[i].radius + balls[j].radius, d = sampledSkeletonDistance(balls[i], balls[j]);
            const bool joined = std::binary_search(g.edges.begin(), g.edges.end(), std::make_pair(i, j));
            edges += joined;
            if (std::fabs(d - reach) < 0.02)
                continue; // the sampled distance is within its own error of R_i + R_j
            ++checked;
            EXPECT_EQ(joined, d < reach) << i << " " << j << " distance " << d << " reach " << reach;
        }
    EXPECT_GT(edges, 30);
    EXPECT_GT(checked, 1700);
}

TEST(CapsuleGraph, CapsulesJoinWhereTheirSpheresWouldNot)
{
    // Two long capsules side by side: centres 3 apart, far past R + R = 1, their segments 0.5 apart.
    const std::vector<Ball> balls{Ball{Vec3(0, 0, 0), 0.5, 1.0, Vec3(2, 0, 0)},
                                  Ball{Vec3(3, 0.5, 0), 0.5, 1.0, Vec3(2, 0, 0)}, Ball{Vec3(0, 3, 0), 0.5, 1.0}};
    const MetaballGraph g = buildMetaballGraph(balls);
    ASSERT_EQ(g.edges.size(), 1u);
    EXPECT_EQ(g.edges[0], std::make_pair(0u, 1u));
    EXPECT_EQ(connectedComponents(balls).size(), 2u);
}

} // namespace
} // namespace mv
