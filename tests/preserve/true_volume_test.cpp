// Sect. 5 against the independent oracle: at --tolerance tau each set's
// true volume stays within tau of its target through pinch-offs and merges, and local preservation leaves
// the balls beyond the last nonzero coefficient untouched, bit for bit, on every frame.
#include "preserve/animation.h"

#include "fixtures/scene_family.h"
#include "oracle/reference_cache.h"
#include "oracle/scene_oracle.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace mv {
namespace {

// A set's balls after the frame's adjustment.
std::vector<Ball> setBalls(const FrameResult& f, const SetResult& s)
{
    std::vector<Ball> balls;
    for (uint32_t i : s.balls)
        balls.push_back(f.balls[i].ball);
    return balls;
}

// Every set of the sampled frames: its oracle volume (its influence spheres meet no other set's, so its
// balls alone give it) within tau of its target.
void expectTrueVolumesWithinTolerance(const Scene& scene, const std::vector<FrameResult>& frames,
                                      const std::vector<int>& sampled, double tau, const std::string& what)
{
    double worst = 0;
    for (int k : sampled) {
        const FrameResult& f = frames[size_t(k)];
        for (const SetResult& s : f.sets) {
            const double truth =
                oracle::referenceVolume(oracle::oracleScene(scene.kernel, scene.threshold, setBalls(f, s)));
            worst = std::max(worst, std::fabs(truth - s.target) / s.target);
            EXPECT_LE(std::fabs(truth - s.target), tau * s.target)
                << what << " frame " << k << ", a set of " << s.balls.size() << " balls: true " << truth << ", target "
                << s.target;
        }
    }
    std::printf("%s: the worst true relative error of a set against its target is %.2e (tau %.0e)\n", what.c_str(),
                worst, tau);
}

PreserveOptions options(PreserveMode mode, double tau)
{
    PreserveOptions o;
    o.mode = mode;
    o.solver.tolerance = tau;
    o.coefficients = {4, 4, 2, 0.2};
    return o;
}

// A pinch-off: three balls of the first column of a 10 x 4 sheet fall 4.5 and come apart. Both modes keep
// the true volume of every set within tau = 1e-4 of its target on the checked frames.
TEST(TrueVolumeSect5, PinchOffStaysWithinTheToleranceInBothModes)
{
    const Scene scene = test::fallingSheet(10, 4, test::sheetColumn(4, 0, 3));
    for (PreserveMode mode : {PreserveMode::Global, PreserveMode::Local}) {
        const std::vector<FrameResult> frames = runAnimation(scene, options(mode, 1e-4));
        ASSERT_EQ(frames.size(), 31u);
        EXPECT_GE(frames.back().sets.size(), 2u); // it did pinch off
        expectTrueVolumesWithinTolerance(scene, frames, {0, 10, 15, 20, 25, 30}, 1e-4, toString(mode));
    }
}

// Sect. 2's ten balls that move to one point and merge: the merged body's true volume is the ten's.
TEST(TrueVolumeSect5, TenMergeStaysWithinTheTolerance)
{
    const Scene scene = test::loadData("ten-merge.json");
    PreserveOptions o = preserveOptionsOf(scene);
    const std::vector<FrameResult> frames = runAnimation(scene, o);
    const int last = int(frames.size()) - 1;
    expectTrueVolumesWithinTolerance(scene, frames, {0, last / 2, last}, o.solver.tolerance, "ten-merge");
}

// Sect. 4.2: with c = [4, 4, 2, 0.2], G has no term past 3 hops, so a ball more than 3 hops from every
// moving ball keeps R and q exactly, on every frame, the pinch-off frames included.
void expectFarBallsUntouched(const Scene& scene)
{
    const std::vector<FrameResult> frames = runAnimation(scene, options(PreserveMode::Local, 1e-4));
    const std::vector<int> hops = test::hopsFromTrackedBalls(scene);
    int far = 0;
    for (int h : hops)
        far += h > 3;
    ASSERT_GE(far, 8);
    EXPECT_GE(frames.back().sets.size(), 2u);
    for (const FrameResult& f : frames)
        for (size_t i = 0; i < hops.size(); ++i)
            if (hops[i] > 3) {
                EXPECT_EQ(f.balls[i].ball.radius, scene.balls[i].radius) << "frame " << f.frame << " ball " << i;
                EXPECT_EQ(f.balls[i].ball.density, scene.balls[i].density) << "frame " << f.frame << " ball " << i;
            }
}

TEST(LocalitySect4_2, AFallingColumnLeavesFarBallsUntouched)
{
    expectFarBallsUntouched(test::fallingSheet(10, 4, test::sheetColumn(4, 0, 4)));
}

TEST(LocalitySect4_2, AFallingRowLeavesFarBallsUntouched)
{
    expectFarBallsUntouched(test::fallingSheet(6, 12, test::sheetRow(6, 12, 0)));
}

} // namespace
} // namespace mv
