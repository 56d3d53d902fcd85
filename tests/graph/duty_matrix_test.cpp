// G = sum c_s A^s (Sect. 4.2), shown by the window's matrices panel.
#include "graph/duty_matrix.h"

#include "graph/connection_matrix.h"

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

} // namespace
} // namespace mv
