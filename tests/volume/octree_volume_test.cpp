// Paper Sect. 3: volume of an implicit surface by recursive subdivision.
#include "test_support.h"

#include "error.h"
#include "field/kernel.h"
#include "volume/error_control.h"
#include "volume/octree_volume.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>

namespace mv {
namespace {

Field oneBall(const std::string& kernel, double radius = 1.0, double density = 1.0, double threshold = 0.25)
{
    return Field({Ball{Vec3(0.1, -0.2, 0.3), radius, density}}, kernelByName(kernel), threshold);
}

class SingleBallSect3 : public ::testing::TestWithParam<std::string> {};

// Sect. 3 with NOTES.md's exact radius: the estimate lies within the reported bounds, the bounds enclose
// the exact volume, and the error shrinks as the cells shrink.
TEST_P(SingleBallSect3, MatchesExactSphereWithinBoundsAndConverges)
{
    const Field field = oneBall(GetParam());
    const double exact = test::singleBallVolume(field.kernel(), 1.0, 1.0, 0.25);
    double previousError = INFINITY, previousWidth = INFINITY;
    for (int depth : {4, 5, 6, 7, 8}) {
        for (LeafRule leaf : {LeafRule::Half, LeafRule::Linear}) {
            SubdivisionOptions o;
            o.depth = depth;
            o.leaf = leaf;
            const VolumeResult r = subdivisionVolume(field, o);
            EXPECT_LE(r.lower, exact) << "depth " << depth;
            EXPECT_GE(r.upper, exact) << "depth " << depth;
            EXPECT_LE(r.lower, r.volume);
            EXPECT_GE(r.upper, r.volume);
            if (leaf == LeafRule::Linear) {
                const double error = std::fabs(r.volume - exact) / exact;
                EXPECT_LT(error, previousError) << "depth " << depth;
                previousError = error;
                const double width = r.upper - r.lower;
                EXPECT_LT(width, 0.6 * previousWidth) << "depth " << depth;
                previousWidth = width;
            }
        }
    }
    EXPECT_LT(previousError, 1e-4);
}

INSTANTIATE_TEST_SUITE_P(Kernels, SingleBallSect3, ::testing::Values("murakami", "wyvill", "nishimura"));

// Sect. 3: the linear leaf rule converges an order faster than the paper's half rule.
TEST(LeafRuleSect3, LinearBeatsHalfOnTheSheet)
{
    const Field field = test::fieldOf(test::loadData("sheet-38.json"));
    SubdivisionOptions o;
    o.depth = 11;
    const double reference = subdivisionVolume(field, o).volume;
    o.depth = 8;
    const double linear = subdivisionVolume(field, o).volume;
    o.leaf = LeafRule::Half;
    const double half = subdivisionVolume(field, o).volume;
    EXPECT_LT(std::fabs(linear - reference) * 10, std::fabs(half - reference));
}

// Two far-apart balls: the volume is the sum of the two spheres.
TEST(TwoBallsSect3, FarApartGiveTheSum)
{
    const Kernel& k = kernelByName("murakami");
    const Field field({Ball{Vec3(0, 0, 0), 1.0, 1.0}, Ball{Vec3(5, 1, 0), 1.5, 2.0}}, k, 0.3);
    const double exact = test::singleBallVolume(k, 1.0, 1.0, 0.3) + test::singleBallVolume(k, 1.5, 2.0, 0.3);
    SubdivisionOptions o;
    o.depth = 9;
    const VolumeResult r = subdivisionVolume(field, o);
    EXPECT_LE(r.lower, exact);
    EXPECT_GE(r.upper, exact);
    EXPECT_NEAR(r.volume, exact, 2e-4 * exact);
}

// Sect. 3.2 versus Fig. 2 and Sect. 3.1: same estimate at one depth, and tight visits the fewest cells.
TEST(CriteriaSect32, SameEstimateTightVisitsFewest)
{
    const Field field = test::fieldOf(test::loadData("sheet-38.json"));
    SubdivisionOptions o;
    o.depth = 7;
    o.criterion = Criterion::Tight;
    const VolumeResult tight = subdivisionVolume(field, o);
    o.criterion = Criterion::Range;
    const VolumeResult range = subdivisionVolume(field, o);
    o.criterion = Criterion::Interval;
    const VolumeResult interval = subdivisionVolume(field, o);
    EXPECT_DOUBLE_EQ(tight.volume, range.volume);
    EXPECT_DOUBLE_EQ(tight.volume, interval.volume);
    EXPECT_DOUBLE_EQ(tight.lower, interval.lower);
    EXPECT_LT(tight.cells.visited, range.cells.visited);
    EXPECT_LT(tight.cells.visited, interval.cells.visited);
}

// The thread count changes no bit of the result.
TEST(ParallelSect3, ThreadCountDoesNotChangeABit)
{
    const Field field = test::fieldOf(test::loadData("blob-1000.json"));
    SubdivisionOptions o;
    o.depth = 8;
    VolumeResult one, two;
    {
        tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
        one = subdivisionVolume(field, o);
    }
    {
        tbb::global_control c(tbb::global_control::max_allowed_parallelism, 2);
        two = subdivisionVolume(field, o);
    }
    EXPECT_EQ(one.volume, two.volume);
    EXPECT_EQ(one.lower, two.lower);
    EXPECT_EQ(one.upper, two.upper);
    EXPECT_EQ(one.cells.visited, two.cells.visited);
    EXPECT_EQ(one.evaluations, two.evaluations);
}

// A job past its budget is refused with a message, never silently cut.
TEST(BudgetSect3, PassingTheCellBudgetThrows)
{
    const Field field = test::fieldOf(test::loadData("sheet-38.json"));
    SubdivisionOptions o;
    o.depth = 9;
    o.cellBudget = 5000;
    EXPECT_THROW(subdivisionVolume(field, o), BudgetError);
    o.depth = 30;
    o.cellBudget = kDefaultCellBudget;
    EXPECT_GT(predictVisitedCells(field, o), double(kDefaultCellBudget));
}

// --rel-error: the estimated error reaches the target and the true error is of that order.
TEST(ErrorControlSect3, ReachesTargetOnOneBall)
{
    const Field field = oneBall("murakami");
    const double exact = test::singleBallVolume(field.kernel(), 1.0, 1.0, 0.25);
    ErrorControlOptions c;
    c.relError = 1e-4;
    const ControlledVolume v = refineToRelativeError(field, SubdivisionOptions{}, c);
    EXPECT_TRUE(v.converged);
    EXPECT_LE(v.estimatedError, 1e-4 * v.result.volume);
    EXPECT_LT(std::fabs(v.result.volume - exact) / exact, 3e-4);
}

// An empty liquid (T0 above the field's maximum) is volume 0, exactly.
TEST(EmptyLiquidSect3, ThresholdAboveMaximumGivesZero)
{
    const Field field = oneBall("murakami", 1.0, 1.0, 1.5);
    SubdivisionOptions o;
    o.depth = 6;
    const VolumeResult r = subdivisionVolume(field, o);
    EXPECT_EQ(r.volume, 0.0);
    EXPECT_EQ(r.upper, 0.0);
}

} // namespace
} // namespace mv
