// Paper Sect. 4.2: the weights that share a set's volume-compensation duty among its balls.
#include "graph/weights.h"

#include <gtest/gtest.h>

#include <numeric>

namespace mv {
namespace {

// Balls on a line 1.5 apart with R = 1: a path graph 0 - 1 - 2 - ... .
MetaballGraph pathGraph(int n)
{
    std::vector<Ball> balls;
    for (int i = 0; i < n; ++i)
        balls.push_back(Ball{Vec3(1.5 * i, 0, 0), 1.0, 1.0});
    return buildMetaballGraph(balls);
}

std::vector<uint32_t> allBalls(size_t n)
{
    std::vector<uint32_t> ids(n);
    std::iota(ids.begin(), ids.end(), 0u);
    return ids;
}

// A path of 5 with ball 0 moving, c = [4, 4, 2, 1]. Walks from 0 of length s, counted by hand:
//   s = 0: ball 0 once.  s = 1: ball 1.  s = 2: 0 -> 1 -> 0 and 0 -> 1 -> 2.
//   s = 3: 0-1-0-1, 0-1-2-1 (ball 1 twice), 0-1-2-3 (ball 3 once).
// d = 4 [1,0,0,0,0] + 4 [0,1,0,0,0] + 2 [1,0,1,0,0] + 1 [0,2,0,1,0] = [6, 6, 2, 1, 0].
TEST(Weights, WalkCountsOnAPathMatchHandCounts)
{
    const MetaballGraph g = pathGraph(5);
    std::vector<char> moving(5, 0);
    moving[0] = 1;
    const std::vector<double> w = weightsOfSet(g, allBalls(5), moving, {WeightScheme::Walks, {4, 4, 2, 1}});
    const std::vector<double> d = {6, 6, 2, 1, 0};
    for (size_t k = 0; k < 5; ++k)
        EXPECT_NEAR(w[k], d[k] / 15.0, 1e-15) << k;
}

// A triangle 0-1-2 with a tail 2-3, ball 0 moving, c = [4, 4, 2, 1]:
//   A m = [0,1,1,0]; A^2 m = [2,1,1,1]; A^3 m = [2,3,4,1].
// d = 4 [1,0,0,0] + 4 [0,1,1,0] + 2 [2,1,1,1] + [2,3,4,1] = [10, 9, 10, 3].
TEST(Weights, WalkCountsOnATriangleWithATail)
{
    std::vector<Ball> balls = {Ball{Vec3(0, 0, 0), 1, 1}, Ball{Vec3(1.5, 0, 0), 1, 1}, Ball{Vec3(0.75, 1.2, 0), 1, 1},
                               Ball{Vec3(0.75, 2.7, 0), 1, 1}};
    const MetaballGraph g = buildMetaballGraph(balls);
    ASSERT_EQ(g.edges.size(), 4u);
    std::vector<char> moving(4, 0);
    moving[0] = 1;
    const std::vector<double> w = weightsOfSet(g, allBalls(4), moving, {WeightScheme::Walks, {4, 4, 2, 1}});
    const std::vector<double> d = {10, 9, 10, 3};
    for (size_t k = 0; k < 4; ++k)
        EXPECT_NEAR(w[k], d[k] / 32.0, 1e-15) << k;
}

// Two moving balls: duties add (d_j = sum over moving i of g_ij).
TEST(Weights, DutiesOfSeveralMovingBallsAdd)
{
    const MetaballGraph g = pathGraph(5);
    std::vector<char> moving(5, 0);
    moving[0] = moving[4] = 1;
    const std::vector<double> w = weightsOfSet(g, allBalls(5), moving, {WeightScheme::Walks, {4, 4, 2, 1}});
    // [6,6,2,1,0] + its mirror [0,1,2,6,6].
    const std::vector<double> d = {6, 7, 4, 7, 6};
    for (size_t k = 0; k < 5; ++k)
        EXPECT_NEAR(w[k], d[k] / 30.0, 1e-15) << k;
}

TEST(Weights, GlobalModeGivesEqualWeights)
{
    const MetaballGraph g = pathGraph(7);
    std::vector<char> moving(7, 0);
    moving[2] = 1;
    const std::vector<double> w = weightsOfSet(g, allBalls(7), moving, {WeightScheme::Equal, {4, 4, 2, 1}});
    for (double v : w)
        EXPECT_DOUBLE_EQ(v, 1.0 / 7);
}

// The prose of Sect. 4.2: duties 4 : 4 : 2 : 1 by shortest-path class, exactly, with hop distances.
TEST(Weights, HopsGiveFourFourTwoOneByDistanceClass)
{
    // A 5 x 5 grid of balls 1.5 apart: four neighbours each, many walks, hop distance = Manhattan distance.
    std::vector<Ball> balls;
    for (int y = 0; y < 5; ++y)
        for (int x = 0; x < 5; ++x)
            balls.push_back(Ball{Vec3(1.5 * x, 1.5 * y, 0), 1.0, 1.0});
    const MetaballGraph g = buildMetaballGraph(balls);
    std::vector<char> moving(25, 0);
    moving[0] = 1;
    const std::vector<double> w = weightsOfSet(g, allBalls(25), moving, {WeightScheme::Hops, {4, 4, 2, 1}});
    const std::vector<int> hops = hopDistances(g, allBalls(25), moving);
    const double unit = w[0] / 4;
    ASSERT_GT(unit, 0);
    const double expected[] = {4, 4, 2, 1};
    for (int i = 0; i < 25; ++i) {
        const int h = (i % 5) + (i / 5);
        EXPECT_EQ(hops[size_t(i)], h);
        EXPECT_NEAR(w[size_t(i)] / unit, h < 4 ? expected[h] : 0.0, 1e-12) << i;
    }
    // Walk counts only roughly follow the prose: on the same grid the two length-1 balls differ from ball 0.
    const std::vector<double> walks = weightsOfSet(g, allBalls(25), moving, {WeightScheme::Walks, {4, 4, 2, 1}});
    EXPECT_NE(walks[1], walks[0]);
}

// A set whose volume changed though no ball moved: every ball is treated as moving.
TEST(Weights, NoMovingBallMeansAllMoving)
{
    const MetaballGraph g = pathGraph(6);
    const std::vector<char> none(6, 0);
    const std::vector<char> all(6, 1);
    const WeightOptions o{WeightScheme::Walks, {4, 4, 2, 1}};
    EXPECT_EQ(weightsOfSet(g, allBalls(6), none, o), weightsOfSet(g, allBalls(6), all, o));
}

// Long walks on a big set: normalizing as it goes keeps everything finite where A^s itself would overflow.
TEST(Weights, LongWalksStayFinite)
{
    std::vector<Ball> balls;
    for (int i = 0; i < 400; ++i)
        balls.push_back(Ball{Vec3(0.05 * (i % 20), 0.05 * (i / 20), 0), 1.0, 1.0}); // all overlap: degree 399
    const MetaballGraph g = buildMetaballGraph(balls);
    std::vector<char> moving(400, 0);
    moving[7] = 1;
    const std::vector<double> c(400, 1.0); // the paper's "fluid" sequence: 399^399 overflows any double
    const std::vector<double> w = weightsOfSet(g, allBalls(400), moving, {WeightScheme::Walks, c});
    double sum = 0;
    for (double v : w) {
        ASSERT_TRUE(std::isfinite(v));
        sum += v;
    }
    EXPECT_NEAR(sum, 1.0, 1e-12);
    // On the complete graph every other ball is alike: (A^s m)_j = ((n-1)^s - (-1)^s) / n for j != i, so the
    // moving ball's share exceeds the others' by the alternating part only, which vanishes relative to n^s.
    EXPECT_NEAR(w[0], w[399], 1e-15);
    EXPECT_NEAR(w[7] / w[0], 1.0, 1e-6);
}

} // namespace
} // namespace mv
