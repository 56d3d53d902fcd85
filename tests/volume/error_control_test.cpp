// --rel-error (Sect. 3 with error control): the true error, against the independent oracle, stays
// within the target, the estimate covers it, and the failures of the single-lattice control are gone.
#include "test_support.h"

#include "field/kernel.h"
#include "fixtures/scene_family.h"
#include "oracle/reference_cache.h"
#include "oracle/scene_oracle.h"
#include "volume/error_control.h"
#include "work_meter.h"

#include <gtest/gtest.h>

#include <cmath>

namespace mv {
namespace {

double oracleVolume(const std::string& kernel, double threshold, const std::vector<Ball>& balls,
                    const std::string& name)
{
    return oracle::referenceVolume(oracle::oracleScene(kernel, threshold, balls), name);
}

ControlledVolume controlled(const Field& field, double target, bool certified = false)
{
    ErrorControlOptions c;
    c.relError = target;
    c.certified = certified;
    return refineToRelativeError(field, SubdivisionOptions{}, c);
}

void expectHonest(const Field& field, double truth, double target, const std::string& what)
{
    const ControlledVolume v = controlled(field, target);
    const double error = std::fabs(v.estimate.volume - truth) / truth;
    EXPECT_TRUE(v.converged) << what << " " << target;
    EXPECT_LE(error, target) << what << " " << target;
    EXPECT_LE(error, 2 * v.estimate.estimatedError / v.estimate.volume) << what << " " << target;
    EXPECT_LE(v.estimate.lower, truth) << what;
    EXPECT_GE(v.estimate.upper, truth) << what;
}

// The hexagonal sheet whose centres lie on z = 0. A single axis-aligned lattice would put z = 0 on a cell face
// at every depth, where the change between depths hides the error; the error estimate must still be honest.
TEST(ErrorControlSect3, TheAlignedHexagonalSheetIsWithinTheTarget)
{
    const std::vector<Ball> sheet = test::hexagonalSheet();
    const Field field(sheet, kernelByName("murakami"), 0.3);
    const double truth = oracleVolume("murakami", 0.3, sheet, "hex-sheet-murakami");
    for (double target : {1e-3, 1e-4, 1e-5})
        expectHonest(field, truth, target, "hex sheet");
    // The same sheet turned onto MetaVol's own first lattice, the worst case for it: the second lattice sees it.
    const std::vector<Ball> aligned = [&] {
        std::vector<Ball> b = sheet;
        for (Ball& ball : b)
            ball.center = generalPlacement(0).axes * ball.center;
        return b;
    }();
    for (double target : {1e-4, 1e-5})
        expectHonest(Field(aligned, kernelByName("murakami"), 0.3), truth, target, "sheet on lattice 0");
}

// The bundled scenes and lines, lattices and clusters of every kernel (the benchmark's family without its
// slow members): the true error is within the target and the estimate within a factor of two of it.
TEST(ErrorControlSect3, TrueErrorWithinTheTargetOnSmallScenes)
{
    for (const test::FamilyScene& s : test::sceneFamily(false)) {
        if (s.balls.size() > 40 || s.name.rfind("drops", 0) == 0)
            continue; // the benchmark covers the larger ones (metavol_error_estimate_bench)
        const Field field(s.balls, kernelByName(s.kernel), s.threshold);
        const oracle::OracleScene reference = oracle::oracleScene(s.kernel, s.threshold, s.reference);
        const double truth =
            s.copies * oracle::cachedRayVolume(reference, s.referenceTolerance, oracle::referencesFile(), s.name);
        for (double target : {1e-3, 1e-5})
            if (target >= 100 * s.referenceTolerance) // else the reference could decide the comparison
                expectHonest(field, truth, target, s.name);
    }
}

// Never zero, converged and wrong: two unit balls 1000 apart are smaller than one cell at depth 7, so the
// first depth is the one that resolves every ball.
TEST(ErrorControlSect3, BallsFarApartAreResolved)
{
    const Kernel& k = kernelByName("murakami");
    const std::vector<Ball> balls = {{Vec3::Zero(), 1, 1}, {Vec3(1000, 0, 0), 1, 1}};
    const double exact = 2 * test::singleBallVolume(k, 1, 1, 0.5);
    const ControlledVolume v = controlled(Field(balls, k, 0.5), 1e-4);
    EXPECT_TRUE(v.converged);
    EXPECT_NEAR(v.estimate.volume, exact, 1e-4 * exact);
    EXPECT_GE(resolutionDepth(Field(balls, k, 0.5), generalPlacement(0)), 12);
}

// A liquid far smaller than the ball (q = 1, T0 = 0.9999999: radius 2.2e-4 R): 0 under a positive upper bound
// is not converged, so refinement goes on until the liquid is seen.
TEST(ErrorControlSect3, ATinyLiquidIsNotReportedAsZero)
{
    const Kernel& k = kernelByName("murakami");
    const double exact = test::singleBallVolume(k, 1, 1, 0.9999999);
    ASSERT_NEAR(exact, 4.68e-11, 0.01e-11);
    const ControlledVolume v = controlled(Field({Ball{Vec3(0.1, 0.2, 0.3), 1, 1}}, k, 0.9999999), 1e-3);
    EXPECT_TRUE(v.converged);
    EXPECT_NEAR(v.estimate.volume, exact, 1e-3 * exact);
}

// An empty liquid is known exactly: no cell is left undetermined, the bounds are [0, 0].
TEST(ErrorControlSect3, AnEmptyLiquidIsZeroExactly)
{
    const ControlledVolume v = controlled(Field({Ball{Vec3::Zero(), 1, 1}}, kernelByName("murakami"), 1.5), 1e-4);
    EXPECT_TRUE(v.converged);
    EXPECT_EQ(v.estimate.volume, 0.0);
    EXPECT_EQ(v.estimate.upper, 0.0);
}

// When the cell budget stops refinement first, the run says so and gives its honest estimate.
TEST(ErrorControlSect3, ABudgetStopIsNotConverged)
{
    const Field field = test::fieldOf(test::loadData("sheet-38.json"));
    ErrorControlOptions c;
    c.relError = 1e-7;
    SubdivisionOptions o;
    o.cellBudget = 200000;
    const ControlledVolume v = refineToRelativeError(field, o, c);
    EXPECT_FALSE(v.converged);
    EXPECT_NE(v.stopReason.find("budget"), std::string::npos);
    EXPECT_GT(v.estimate.estimatedError, 1e-7 * v.estimate.volume);
}

// --certified: the bounds themselves meet the target, and hold the oracle's volume.
TEST(CertifiedControlSect3, StopsOnBoundsThatHoldTheTruth)
{
    for (const char* file : {"sheet-38.json", "fig3-five-balls.json", "sphere-nishimura.json"}) {
        const Scene scene = test::loadData(file);
        const double truth = oracle::referenceVolume(oracle::oracleScene(scene), file);
        const ControlledVolume v = controlled(test::fieldOf(scene), 1e-3, true);
        EXPECT_TRUE(v.converged) << file;
        EXPECT_TRUE(v.certified) << file;
        EXPECT_LE(v.estimate.upper - v.estimate.lower, 2e-3 * v.estimate.lower) << file;
        EXPECT_LE(v.estimate.lower, truth) << file;
        EXPECT_GE(v.estimate.upper, truth) << file;
        EXPECT_LE(std::fabs(v.estimate.volume - truth), 1e-3 * truth) << file;
    }
}

// Budgets on real cost under certified control: every pass, split ones included, is predicted
// before it starts, so a run under any term budget either converges or stops between passes with the reason,
// never part-way through a pass.
TEST(CertifiedControlSect3, ATermBudgetStopsBetweenPassesNeverInOne)
{
    for (const char* file : {"ten-balls-one-point.json", "drops-38.json"}) {
        const Field field = test::fieldOf(test::loadData(file));
        ErrorControlOptions c;
        c.relError = 1e-3;
        c.certified = true;
        WorkMeter unlimited(uint64_t(1e15));
        SubdivisionOptions o;
        o.meter = &unlimited;
        ASSERT_TRUE(refineToRelativeError(field, o, c).converged) << file;
        const double whole = double(unlimited.terms());
        for (double share : {0.1, 0.3, 0.5, 0.7, 0.9}) {
            WorkMeter meter(uint64_t(share * whole));
            o.meter = &meter;
            ControlledVolume v;
            EXPECT_NO_THROW(v = refineToRelativeError(field, o, c)) << file << " " << share;
            if (!v.converged)
                EXPECT_NE(v.stopReason.find("work budget"), std::string::npos) << file << " " << share;
        }
    }
}

} // namespace
} // namespace mv
