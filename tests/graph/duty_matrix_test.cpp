// G = sum c_s A^s (Sect. 4.2), shown by the window's matrices panel.
#include "graph/duty_matrix.h"

#include "graph/connection_matrix.h"
#include "graph/weights.h"

#include <gtest/gtest.h>

namespace mv {
namespace {

// Fig. 3: edges V1-V2, V2-V4, V3-V5 (0-based: 0-1, 1-3, 2-4).
MetaballGraph fig3()
{
    MetaballGraph g;
    g.balls = 5;
    g.edges = {{0, 1}, {1, 3}, {2, 4}};
    g.neighbours = {{1}, {0, 3}, {4}, {1}, {2}};
    return g;
}

TEST(DutyMatrix, AllOnesUpToNMinusOneIsTheConnectionMatrixOfFig3)
{
    const auto g = dutyMatrix(fig3(), {1, 1, 1, 1, 1});
    const double c[5][5] = {{4, 3, 0, 3, 0}, {3, 7, 0, 3, 0}, {0, 0, 3, 0, 2}, {3, 3, 0, 4, 0}, {0, 0, 2, 0, 3}};
    for (int i = 0; i < 5; ++i)
        for (int j = 0; j < 5; ++j)
            EXPECT_DOUBLE_EQ(g[i][j], c[i][j]) << i << "," << j;
}

TEST(DutyMatrix, CoefficientsWeighThePowers)
{
    // c = [4, 4, 2]: G = 4 I + 4 A + 2 A^2; in Fig. 3, A^2 from ball 0 reaches 0 (back) and 3 (via 1).
    const auto g = dutyMatrix(fig3(), {4, 4, 2});
    EXPECT_DOUBLE_EQ(g[0][0], 4 + 2 * 1);
    EXPECT_DOUBLE_EQ(g[0][1], 4);
    EXPECT_DOUBLE_EQ(g[0][3], 2);
    EXPECT_DOUBLE_EQ(g[0][2], 0);
    EXPECT_DOUBLE_EQ(g[1][1], 4 + 2 * 2);
}

// Sect. 4.2 with more coefficients than balls: the G the matrices panel shows stops at A^(N-1), as the solver's
// weights do, so the row of a moving ball, normalised, is the weights the solver uses.
TEST(DutyMatrix, WithMoreCoefficientsThanBallsGivesTheSolversWeights)
{
    MetaballGraph chain; // 0 - 1 - 2
    chain.balls = 3;
    chain.edges = {{0, 1}, {1, 2}};
    chain.neighbours = {{1}, {0, 2}, {1}};
    const std::vector<double> c{4, 4, 2, 1, 1};
    const auto g = dutyMatrix(chain, c);
    const std::vector<double> w = weightsOfSet(chain, {0, 1, 2}, {1, 0, 0}, {WeightScheme::Walks, c});
    const double sum = g[0][0] + g[0][1] + g[0][2];
    ASSERT_EQ(w.size(), 3u);
    for (size_t j = 0; j < 3; ++j)
        EXPECT_DOUBLE_EQ(g[0][j] / sum, w[j]) << j;
    // c_3 A^3 and c_4 A^4 are left out: G = 4 I + 4 A + 2 A^2, so ball 0's row is (4 + 2, 4, 2).
    EXPECT_DOUBLE_EQ(g[0][0], 6);
    EXPECT_DOUBLE_EQ(g[0][1], 4);
    EXPECT_DOUBLE_EQ(g[0][2], 2);
}

} // namespace
} // namespace mv
