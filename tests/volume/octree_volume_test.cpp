// Paper Sect. 3: volume of an implicit surface by recursive subdivision.
#include "test_support.h"

#include "error.h"
#include "field/kernel.h"
#include "oracle/reference_cache.h"
#include "oracle/scene_oracle.h"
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

// Sect. 3 with the exact radius of docs/method.md: the estimate lies within the reported bounds, the bounds enclose
// the exact volume, and the error shrinks as the cells shrink.
TEST_P(SingleBallSect3, MatchesExactSphereWithinBoundsAndConverges)
{
    const Field field = oneBall(GetParam());
    const double exact = test::singleBallVolume(field.kernel(), 1.0, 1.0, 0.25);
    double previousError = INFINITY, previousWidth = INFINITY, quadraticError = INFINITY;
    for (int depth : {4, 5, 6, 7, 8}) {
        double linearError = INFINITY;
        for (LeafRule leaf : {LeafRule::Half, LeafRule::Linear, LeafRule::Quadratic}) {
            SubdivisionOptions o;
            o.depth = depth;
            o.leaf = leaf;
            const VolumeResult r = subdivisionVolume(field, o);
            EXPECT_LE(r.cellsLower, r.lower) << "depth " << depth;
            EXPECT_LE(r.lower, exact) << "depth " << depth;
            EXPECT_GE(r.upper, exact) << "depth " << depth;
            EXPECT_GE(r.cellsUpper, r.upper) << "depth " << depth;
            if (leaf != LeafRule::Half) {
                EXPECT_LE(r.lower, r.volume);
                EXPECT_GE(r.upper, r.volume);
            }
            const double error = std::fabs(r.volume - exact) / exact;
            if (leaf == LeafRule::Linear) {
                EXPECT_LT(error, previousError) << "depth " << depth;
                previousError = linearError = error;
                // The certified bounds narrow at order 2: four times per level.
                const double width = r.upper - r.lower;
                EXPECT_LT(width, 0.35 * previousWidth) << "depth " << depth;
                previousWidth = width;
            }
            if (leaf == LeafRule::Quadratic) {
                // An order faster than linear from the first depth that resolves the sphere.
                if (depth >= 5)
                    EXPECT_LT(error * 10, linearError) << "depth " << depth;
                quadraticError = error;
            }
        }
    }
    EXPECT_LT(previousError, 1e-4);
    EXPECT_LT(quadraticError, 1e-7);
}

INSTANTIATE_TEST_SUITE_P(Kernels, SingleBallSect3, ::testing::Values("murakami", "wyvill", "nishimura", "blender"));

// Sect. 3 against the oracle: the linear leaf rule is closer than the paper's half rule and converges at
// order 2, the quadratic rule closer still at order 3 (over depths 5 to 7).
TEST(LeafRuleSect3, EachRuleBeatsTheSimplerOneOnTheSheet)
{
    const Scene scene = test::loadData("sheet-38.json");
    const Field field = test::fieldOf(scene);
    const double truth = oracle::referenceVolume(oracle::oracleScene(scene), "sheet-38");
    double errors[3][3] = {};
    const LeafRule rules[3] = {LeafRule::Half, LeafRule::Linear, LeafRule::Quadratic};
    std::vector<double> edges;
    for (int d = 0; d < 3; ++d) {
        SubdivisionOptions o;
        o.depth = 5 + d;
        for (int k = 0; k < 3; ++k) {
            o.leaf = rules[k];
            const VolumeResult r = subdivisionVolume(field, o);
            errors[k][d] = std::fabs(r.volume - truth);
            if (k == 0)
                edges.push_back(r.leafEdge);
        }
    }
    // At every depth each rule is at least five times closer than the simpler one: each leaf rule is one
    // order faster to converge (checked below), so the factor grows with depth.
    for (int d = 0; d < 3; ++d) {
        EXPECT_LT(errors[1][d] * 5, errors[0][d]) << "depth " << 5 + d;
        EXPECT_LT(errors[2][d] * 5, errors[1][d]) << "depth " << 5 + d;
    }
    for (int k = 1; k < 3; ++k)
        EXPECT_NEAR(test::convergenceOrder(edges, {errors[k][0], errors[k][1], errors[k][2]}), k + 1, 0.6)
            << toString(rules[k]);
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
TEST(CriteriaSect3_2, SameEstimateTightVisitsFewest)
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

// A job that passes its cell budget while running stops with a message, never silently cut.
TEST(BudgetSect3, PassingTheCellBudgetThrows)
{
    const Field field = test::fieldOf(test::loadData("sheet-38.json"));
    SubdivisionOptions o;
    o.depth = 9;
    o.cellBudget = 5000;
    EXPECT_THROW(subdivisionVolume(field, o), BudgetExhausted);
    o.depth = 30;
    o.cellBudget = kDefaultCellBudget;
    EXPECT_GT(predictVisitedCells(field, o), double(kDefaultCellBudget));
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

namespace mv {
namespace {

// Sect. 3's pseudocode as written, with every ball in every cell: no culling, no index, one thread.
void bruteForce(const Field& field, const Box& box, int level, int depth, LeafRule leaf, std::vector<uint32_t>& all,
                double& inside, double& estimate, uint64_t& undetermined)
{
    const Range r = inclusion(field, box, all.data(), all.size(), Criterion::Tight);
    const CellState state = classify(r);
    if (state == CellState::Inside) {
        inside += box.volume();
        estimate += box.volume();
        return;
    }
    if (state == CellState::Outside)
        return;
    if (level == depth) {
        ++undetermined;
        estimate += box.volume() * leafFraction(field, box, all.data(), all.size(), leaf);
        return;
    }
    const Vec3 mid = box.center();
    for (int c = 0; c < 8; ++c) {
        Box child = box;
        for (int a = 0; a < 3; ++a)
            ((c >> a) & 1 ? child.lo[a] : child.hi[a]) = mid[a];
        bruteForce(field, child, level + 1, depth, leaf, all, inside, estimate, undetermined);
    }
}

// Culling, the spatial index and the parallel sum give the brute-force numbers.
TEST(CullingSect3, SameNumbersAsBruteForce)
{
    for (const char* name : {"fig3-five-balls.json", "sheet-38.json"}) {
        for (LeafRule leaf : {LeafRule::Linear, LeafRule::Quadratic}) {
            const Field field = test::fieldOf(test::loadData(name));
            SubdivisionOptions o;
            o.depth = 6;
            o.leaf = leaf;
            o.certify = false; // the pseudocode has no certified bounds to keep the estimate within
            const VolumeResult r = subdivisionVolume(field, o);
            std::vector<uint32_t> all(field.balls().size());
            for (uint32_t i = 0; i < all.size(); ++i)
                all[i] = i;
            // The pseudocode on the same lattice: the balls in its coordinates, the root [0, edge]^3.
            const Field local(ballsInLattice(field.balls(), r.lattice), field.kernel(), field.threshold());
            double inside = 0, estimate = 0;
            uint64_t undetermined = 0;
            bruteForce(local, Box{Vec3::Zero(), Vec3::Constant(r.lattice.rootEdge)}, 0, 6, leaf, all, inside, estimate,
                       undetermined);
            EXPECT_EQ(r.cells.undetermined, undetermined) << name;
            EXPECT_NEAR(r.cellsLower, inside, 1e-12 * inside) << name;
            EXPECT_NEAR(r.volume, estimate, 1e-12 * estimate) << name << " " << toString(leaf);
        }
    }
}

// One pass gives the estimates of depth - 1 .. depth - 3 exactly as their own runs would.
TEST(CoarserEstimatesSect3, MatchSeparateRuns)
{
    const Field field = test::fieldOf(test::loadData("fig3-five-balls.json"));
    SubdivisionOptions o;
    o.depth = 7;
    const VolumeResult r = subdivisionVolume(field, o);
    for (int k = 1; k <= kCoarseLevels; ++k) {
        o.depth = 7 - k;
        EXPECT_NEAR(r.coarser[k - 1], subdivisionVolume(field, o).volume, 1e-12 * r.volume) << k;
    }
    for (Criterion c : {Criterion::Range, Criterion::Interval}) {
        o.depth = 6;
        o.criterion = c;
        const VolumeResult other = subdivisionVolume(field, o);
        o.criterion = Criterion::Tight;
        EXPECT_NEAR(other.coarser[0], subdivisionVolume(field, o).coarser[0], 1e-12 * r.volume);
    }
}

} // namespace
} // namespace mv
