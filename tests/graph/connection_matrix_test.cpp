// Paper Sect. 4.1, Fig. 3: the metaball graph, its adjacency matrix and the connection matrix C.
#include "graph/connection_matrix.h"

#include "error.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <random>

namespace mv {
namespace {

TEST(ConnectionMatrix, Fig3MatchesThePrintedMatrices)
{
    const Scene scene = test::loadData("fig3-five-balls.json");
    const MetaballGraph g = buildMetaballGraph(scene.balls);
    const std::vector<std::vector<int>> a = {
        {0, 1, 0, 0, 0}, {1, 0, 0, 1, 0}, {0, 0, 0, 0, 1}, {0, 1, 0, 0, 0}, {0, 0, 1, 0, 0}};
    EXPECT_EQ(adjacencyMatrix(g), a);
    const std::vector<std::vector<int>> c = {
        {4, 3, 0, 3, 0}, {3, 7, 0, 3, 0}, {0, 0, 3, 0, 2}, {3, 3, 0, 4, 0}, {0, 0, 2, 0, 3}};
    const BigMatrix computed = connectionMatrix(g);
    ASSERT_EQ(computed.size(), 5u);
    for (size_t i = 0; i < 5; ++i)
        for (size_t j = 0; j < 5; ++j)
            EXPECT_EQ(computed[i][j], c[i][j]) << i << "," << j;
}

TEST(ConnectionMatrix, Fig3SetsAreS1AndS2)
{
    const Scene scene = test::loadData("fig3-five-balls.json");
    const Partition p = connectedComponents(buildMetaballGraph(scene.balls));
    // {V1, V2, V4} and {V3, V5} in the paper's 1-based names.
    EXPECT_EQ(p, (Partition{{0, 1, 3}, {2, 4}}));
}

TEST(ConnectionMatrix, Fig3BlockFormIsBlockDiagonal)
{
    const Scene scene = test::loadData("fig3-five-balls.json");
    const MetaballGraph g = buildMetaballGraph(scene.balls);
    const Partition p = connectedComponents(g);
    const std::vector<uint32_t> order = setOrder(p);
    EXPECT_EQ(order, (std::vector<uint32_t>{0, 1, 3, 2, 4}));
    const BigMatrix b = permuteSymmetric(connectionMatrix(g), order);
    for (size_t r = 0; r < 5; ++r)
        for (size_t c = 0; c < 5; ++c)
            EXPECT_EQ(b[r][c] != 0, (r < 3) == (c < 3)) << r << "," << c;
    EXPECT_EQ(b[1][1], 7);
}

// 64 balls that all overlap: A = J - I, so (A^s)_ii = (63^s + 63 (-1)^s) / 64 and (A^s)_ij = (63^s - (-1)^s) / 64.
// C's entries reach about 63^63, far past 2^64, and must still be exact.
TEST(ConnectionMatrix, ExactBeyondMachineWordsForSixtyFourBalls)
{
    std::vector<Ball> balls;
    for (int i = 0; i < 64; ++i)
        balls.push_back(Ball{Vec3(0.01 * i, 0, 0), 1.0, 1.0});
    const MetaballGraph g = buildMetaballGraph(balls);
    ASSERT_EQ(g.edges.size(), 64u * 63u / 2);
    BigInt diagonal = 0, offDiagonal = 0, power = 1;
    for (int s = 0; s < 64; ++s) {
        const int sign = s % 2 == 0 ? 1 : -1;
        diagonal += (power + 63 * sign) / 64;
        offDiagonal += (power - sign) / 64;
        power *= 63;
    }
    const BigMatrix c = connectionMatrix(g);
    EXPECT_GT(offDiagonal, BigInt(std::numeric_limits<uint64_t>::max()));
    for (size_t i = 0; i < 64; ++i)
        for (size_t j = 0; j < 64; ++j)
            EXPECT_EQ(c[i][j], i == j ? diagonal : offDiagonal) << i << "," << j;
}

// A path of 64 balls: the two ends are joined by one walk only, of length 63.
TEST(ConnectionMatrix, PathEndsJoinedByOneWalk)
{
    std::vector<Ball> balls;
    for (int i = 0; i < 64; ++i)
        balls.push_back(Ball{Vec3(1.5 * i, 0, 0), 1.0, 1.0});
    const BigMatrix c = connectionMatrix(buildMetaballGraph(balls));
    EXPECT_EQ(c[0][63], 1);
    EXPECT_EQ(c[0][2], c[2][0]);
    EXPECT_EQ(c[0][62], 1); // the path is bipartite: the next walk to ball 62 has length 64, past A^63
}

TEST(ConnectionMatrix, RefusesMoreThanSixtyFourBalls)
{
    std::vector<Ball> balls(65);
    for (int i = 0; i < 65; ++i)
        balls[size_t(i)].center = Vec3(10.0 * i, 0, 0);
    const MetaballGraph g = buildMetaballGraph(balls);
    EXPECT_THROW(connectionMatrix(g), InputError);
    EXPECT_THROW(adjacencyMatrix(g), InputError);
}

// Sect. 4.1: c_ij > 0 exactly when i and j are in one set, on random graphs.
TEST(ConnectionMatrix, NonZeroExactlyWithinSets)
{
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> pos(0, 8), rad(0.4, 1.2);
    for (int trial = 0; trial < 20; ++trial) {
        std::vector<Ball> balls(20);
        for (Ball& b : balls)
            b = Ball{Vec3(pos(rng), pos(rng), pos(rng)), rad(rng), 1.0};
        const MetaballGraph g = buildMetaballGraph(balls);
        const std::vector<uint32_t> setOf = setIndex(connectedComponents(g), balls.size());
        const BigMatrix c = connectionMatrix(g);
        for (size_t i = 0; i < balls.size(); ++i)
            for (size_t j = 0; j < balls.size(); ++j)
                EXPECT_EQ(c[i][j] != 0, setOf[i] == setOf[j]);
    }
}

} // namespace
} // namespace mv
