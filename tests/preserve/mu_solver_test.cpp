// Paper Sect. 2 Step 4: the search for mu, on volume functions with known roots.
#include "preserve/mu_solver.h"

#include <gtest/gtest.h>

#include <cmath>

namespace mv {
namespace {

const std::vector<double> kEqual10(10, 0.1);

// The volume of n equal balls scaled by s = 1 + mu / n, with V ~ s^4.5 (R and q together).
double smoothVolume(double mu)
{
    return 10.0 * std::pow(1 + mu / 10, 4.5);
}

TEST(MuSolver, BothMethodsReachTheToleranceOnBothSides)
{
    for (SolverMethod method : {SolverMethod::Bisection, SolverMethod::Illinois})
        for (double target : {7.0, 9.99, 10.02, 14.0}) {
            SolverOptions o;
            o.method = method;
            o.tolerance = 1e-6;
            o.volumeExponent = 4.5;
            const SolveResult r = solveMu(smoothVolume, target, smoothVolume(0), kEqual10, o);
            EXPECT_TRUE(r.reached) << toString(method) << " " << target;
            EXPECT_NEAR(r.volume, target, 1e-6 * target);
            EXPECT_DOUBLE_EQ(r.volume, smoothVolume(r.mu));
        }
}

// The faster method needs fewer evaluations than bisection on a smooth volume, even with a wrong model.
TEST(MuSolver, IllinoisNeedsFewerEvaluationsThanBisection)
{
    int bisection = 0, illinois = 0;
    for (double target : {8.0, 9.5, 10.3, 12.0}) {
        SolverOptions o;
        o.tolerance = 1e-4;
        o.volumeExponent = 3; // the model is off: the true exponent is 4.5
        o.method = SolverMethod::Bisection;
        bisection += solveMu(smoothVolume, target, smoothVolume(0), kEqual10, o).evaluations;
        o.method = SolverMethod::Illinois;
        illinois += solveMu(smoothVolume, target, smoothVolume(0), kEqual10, o).evaluations;
    }
    EXPECT_LT(illinois, bisection);
    EXPECT_LE(illinois, 4 * 4);
}

TEST(MuSolver, ReachedAtZeroCostsNothing)
{
    const SolveResult r = solveMu(smoothVolume, 10.0005, 10.0, kEqual10, SolverOptions{});
    EXPECT_TRUE(r.reached);
    EXPECT_EQ(r.evaluations, 0);
    EXPECT_EQ(r.mu, 0);
}

// Sect. 2: q alone saturates (the surface cannot pass the influence sphere). A volume that levels off below
// the target is unreachable; the best mu found is the one with the smallest gap, and it says so.
TEST(MuSolver, UnreachableTargetGivesBestMuAndNotReached)
{
    auto saturating = [](double mu) { return 5.0 - 2.0 / (1 + std::max(0.0, mu)); }; // at most 5
    for (SolverMethod method : {SolverMethod::Bisection, SolverMethod::Illinois}) {
        SolverOptions o;
        o.method = method;
        const SolveResult r = solveMu(saturating, 6.0, saturating(0), kEqual10, o);
        EXPECT_FALSE(r.reached) << toString(method);
        EXPECT_GT(r.volume, 4.9) << toString(method);
        EXPECT_LE(r.evaluations, o.maxEvaluations);
        EXPECT_GT(r.mu, 0);
    }
}

// A volume with small steps (as a lattice estimate has) must still end within the tolerance.
TEST(MuSolver, SteppedVolumeStillConverges)
{
    auto stepped = [](double mu) { return std::floor(smoothVolume(mu) * 1e6) / 1e6; };
    for (SolverMethod method : {SolverMethod::Bisection, SolverMethod::Illinois}) {
        SolverOptions o;
        o.method = method;
        const SolveResult r = solveMu(stepped, 11.0, stepped(0), kEqual10, o);
        EXPECT_TRUE(r.reached) << toString(method);
    }
}

TEST(MuSolver, ScaledBallsFollowTheControl)
{
    const std::vector<Ball> balls = {Ball{Vec3::Zero(), 1.0, 2.0}, Ball{Vec3::Ones(), 2.0, 1.0}};
    const std::vector<double> w = {0.25, 0.75};
    const auto rq = scaledBalls(balls, w, 0.4, Control::RQ);
    EXPECT_DOUBLE_EQ(rq[0].radius, 1.1);
    EXPECT_DOUBLE_EQ(rq[0].density, 2.2);
    EXPECT_DOUBLE_EQ(rq[1].radius, 2.6);
    const auto q = scaledBalls(balls, w, 0.4, Control::Q);
    EXPECT_DOUBLE_EQ(q[1].radius, 2.0);
    EXPECT_DOUBLE_EQ(q[1].density, 1.3);
    const auto r = scaledBalls(balls, w, 0.4, Control::R);
    EXPECT_DOUBLE_EQ(r[1].radius, 2.6);
    EXPECT_DOUBLE_EQ(r[1].density, 1.0);
}

} // namespace
} // namespace mv
