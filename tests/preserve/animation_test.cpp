// Paper Sect. 2 Steps 2 to 4, Sect. 4 and Sect. 5: volume preservation through whole animations.
#include "preserve/animation.h"

#include "graph/partition_union.h"
#include "test_support.h"

#include "oracle/reference_cache.h"
#include "oracle/scene_oracle.h"
#include "volume/error_control.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <map>

namespace mv {
namespace {

PreserveOptions optionsFor(const Scene& scene, PreserveMode mode)
{
    PreserveOptions o = preserveOptionsOf(scene);
    o.mode = mode;
    return o;
}

void expectEveryFrameReached(const std::vector<FrameResult>& frames, double tolerance, const char* name)
{
    for (const FrameResult& f : frames)
        for (size_t s = 0; s < f.sets.size(); ++s) {
            const SetResult& r = f.sets[s];
            EXPECT_TRUE(r.reached) << name << " frame " << f.frame << " set " << s;
            EXPECT_LE(std::fabs(r.volume - r.target), tolerance * r.target) << name << " frame " << f.frame;
        }
}

double largestDrift(const std::vector<FrameResult>& frames)
{
    double worst = 0;
    for (const FrameResult& f : frames)
        worst = std::max(worst, std::fabs(f.totalVolume - frames.front().totalVolume) / frames.front().totalVolume);
    return worst;
}

// Sect. 5 with Fig. 7's global preservation: every set meets the tolerance in every frame, the total stays,
// and the sheet shrinks evenly: all q end equal (the paper: 0.94 everywhere).
TEST(Animation, Drops38GlobalPreservesAndEndsWithEqualQ)
{
    const Scene scene = test::loadData("drops-38.json");
    const std::vector<FrameResult> frames = runAnimation(scene, optionsFor(scene, PreserveMode::Global));
    ASSERT_EQ(frames.size(), 60u);
    expectEveryFrameReached(frames, scene.preserve.tolerance, "drops-38 global");
    EXPECT_LT(largestDrift(frames), 1e-3);
    const FrameResult& last = frames.back();
    EXPECT_GE(last.sets.size(), 4u);              // the sheet and three drops
    const double q0 = last.balls[0].ball.density; // a ball of the sheet
    EXPECT_LT(q0, 0.999);                         // the sheet shrank
    for (const BallResult& b : last.balls) {
        EXPECT_NEAR(b.ball.density, q0, 1e-3 * q0);
        if (!b.moving && b.ball.center.z() == 0.0)
            EXPECT_DOUBLE_EQ(b.ball.density, q0); // one weight, one mu: the sheet's balls stay identical
    }
}

// Sect. 5: the liquid's true volume stays, not only the lattice's measure of it. Frame 0 and the last frame
// measured by the independent oracle agree within the tolerance.
TEST(Animation, Drops38TrueVolumeStaysWithinTheTolerance)
{
    const Scene scene = test::loadData("drops-38.json");
    const std::vector<FrameResult> frames = runAnimation(scene, optionsFor(scene, PreserveMode::Global));
    ASSERT_EQ(frames.size(), 60u);
    const auto trueVolume = [&](const FrameResult& f) {
        std::vector<Ball> balls;
        for (const BallResult& b : f.balls)
            balls.push_back(b.ball);
        return oracle::referenceVolume(oracle::oracleScene(scene.kernel, scene.threshold, balls));
    };
    const double first = trueVolume(frames.front()), last = trueVolume(frames.back());
    EXPECT_LE(std::fabs(last - first), scene.preserve.tolerance * first);
}

// Step 4: a drop that fell clear of the sheet moves whole, so its field is the last frame's moved and its
// volume is known: its set costs no measurement and keeps its volume, R and q.
TEST(Animation, Drops38ADropMovingWholeIsNotMeasuredAgain)
{
    const Scene scene = test::loadData("drops-38.json");
    const std::vector<FrameResult> frames = runAnimation(scene, optionsFor(scene, PreserveMode::Global));
    int checked = 0;
    for (size_t k = 1; k < frames.size(); ++k)
        for (const SetResult& r : frames[k].sets) {
            const uint32_t id = r.balls.front();
            if (r.balls.size() != 1 || !frames[k].balls[id].moving)
                continue;
            for (const SetResult& before : frames[k - 1].sets)
                if (before.balls == r.balls) {
                    EXPECT_EQ(r.evaluations, 0) << "frame " << k;
                    EXPECT_EQ(r.volume, before.volume) << "frame " << k;
                    EXPECT_EQ(frames[k].balls[id].ball.radius, frames[k - 1].balls[id].ball.radius);
                    EXPECT_EQ(frames[k].balls[id].ball.density, frames[k - 1].balls[id].ball.density);
                    ++checked;
                }
        }
    EXPECT_GT(checked, 30); // three drops, falling apart from frame 15 on
}

// Sect. 4.2 and Fig. 8: local preservation with c = [4, 4, 2, 0.2]. The change of q fades with the hop
// distance from the drops, and balls beyond the last non-zero coefficient keep their R and q exactly.
TEST(Animation, Drops38LocalGradesWithDistanceAndFarBallsKeepTheirParameters)
{
    const Scene scene = test::loadData("drops-38.json");
    PreserveOptions o = optionsFor(scene, PreserveMode::Local);
    o.coefficients = {4, 4, 2, 0.2};
    const std::vector<FrameResult> frames = runAnimation(scene, o);
    expectEveryFrameReached(frames, scene.preserve.tolerance, "drops-38 local");
    EXPECT_LT(largestDrift(frames), 1e-3);

    // Hop distance on frame 0's graph from the balls that ever move.
    const std::vector<int> hops = test::hopsFromTrackedBalls(scene);
    std::map<int, std::pair<double, int>> changeByClass;
    const FrameResult& last = frames.back();
    int far = 0;
    for (size_t i = 0; i < hops.size(); ++i) {
        const double change = std::fabs(last.balls[i].ball.density - scene.balls[i].density);
        changeByClass[hops[i]].first += change;
        ++changeByClass[hops[i]].second;
        if (hops[i] >= 4) {
            ++far;
            EXPECT_EQ(last.balls[i].ball.density, scene.balls[i].density) << "ball " << i;
            EXPECT_EQ(last.balls[i].ball.radius, scene.balls[i].radius) << "ball " << i;
        }
    }
    EXPECT_GE(far, 10);
    double previous = INFINITY;
    for (const auto& [h, sum] : changeByClass) {
        const double mean = sum.first / sum.second;
        EXPECT_LE(mean, previous * (1 + 1e-9)) << "hop class " << h;
        previous = mean;
    }
    EXPECT_GT(changeByClass[1].first / changeByClass[1].second, 0.01); // the neighbours of the drops did shrink
}

// --mode none: nothing is adjusted and the drift is large.
TEST(Animation, Drops38WithoutPreservationDrifts)
{
    const Scene scene = test::loadData("drops-38.json");
    const std::vector<FrameResult> frames = runAnimation(scene, optionsFor(scene, PreserveMode::None));
    EXPECT_GT(largestDrift(frames), 1e-2);
    for (const BallResult& b : frames.back().balls)
        EXPECT_EQ(b.ball.density, 1.0);
}

// Sect. 2: ten separate balls move to one point. R and q together give the volume back; q alone cannot.
TEST(Animation, TenMergeReachedWithRQButNotWithQAlone)
{
    const Scene scene = test::loadData("ten-merge.json");
    PreserveOptions o = optionsFor(scene, PreserveMode::Global);
    const std::vector<FrameResult> rq = runAnimation(scene, o);
    expectEveryFrameReached(rq, scene.preserve.tolerance, "ten-merge rq");
    EXPECT_LT(largestDrift(rq), 1e-3);
    EXPECT_EQ(rq.back().sets.size(), 1u);

    o.solver.control = Control::Q;
    o.frames = 34; // past the merge; the rest adds nothing
    const std::vector<FrameResult> q = runAnimation(scene, o);
    int unreached = 0;
    for (const FrameResult& f : q)
        for (const SetResult& s : f.sets)
            unreached += s.reached ? 0 : 1;
    EXPECT_GT(unreached, 0);
    EXPECT_GT(largestDrift(q), 0.1);
    for (const BallResult& b : q.back().balls)
        EXPECT_EQ(b.ball.radius, 1.0); // q alone never touches R
}

// Fig. 3: V4 moves; S2 = {V3, V5} is another isolated surface and is never adjusted.
TEST(Animation, Fig3OnlyTheMovingSurfaceIsAdjusted)
{
    const Scene scene = test::loadData("fig3-animation.json");
    const std::vector<FrameResult> frames = runAnimation(scene, optionsFor(scene, PreserveMode::Global));
    expectEveryFrameReached(frames, scene.preserve.tolerance, "fig3");
    bool solvedS1 = false;
    for (const FrameResult& f : frames) {
        ASSERT_EQ(f.sets.size(), 2u);
        EXPECT_EQ(f.sets[1].balls, (std::vector<uint32_t>{2, 4}));
        EXPECT_FALSE(f.sets[1].solved);
        EXPECT_EQ(f.sets[1].volume, frames.front().sets[1].volume); // the same lattice cells every frame
        solvedS1 |= f.sets[0].solved;
        for (uint32_t i : {2u, 4u}) {
            EXPECT_EQ(f.balls[i].ball.radius, 1.0);
            EXPECT_EQ(f.balls[i].ball.density, 1.0);
        }
    }
    EXPECT_TRUE(solvedS1);
}

// Fig. 6a and 6b: the sets solved at the frame where V4 changes sides are the unions of docs/method.md.
TEST(Animation, Fig6UnionsAtTheSwitchingFrame)
{
    for (const auto& [file, expected] : {std::pair<const char*, Partition>{"fig6a.json", {{0, 1, 3}, {2, 4}}},
                                         std::pair<const char*, Partition>{"fig6b.json", {{0, 1, 2, 3, 4}}}}) {
        const Scene scene = test::loadData(file);
        PreserveOptions o = optionsFor(scene, PreserveMode::Global);
        o.frames = 7;
        const std::vector<FrameResult> frames = runAnimation(scene, o);
        Partition sets;
        for (const SetResult& s : frames[6].sets)
            sets.push_back(s.balls);
        EXPECT_EQ(sets, expected) << file;
        expectEveryFrameReached(frames, scene.preserve.tolerance, file);
    }
}

// Step 4 then Sect. 4.1 again: a set that grows into a neighbour's influence is joined with it and solved again.
TEST(Animation, GrownRadiiJoinSetsAndTheyAreSolvedTogether)
{
    Scene scene;
    scene.threshold = 0.25;
    // Ball 1 closes in on ball 0: their volume drops and they grow until ball 0 reaches ball 2, 2.03 away.
    scene.balls = {Ball{Vec3(0, 0, 0), 1, 1}, Ball{Vec3(1.9, 0, 0), 1, 1}, Ball{Vec3(-2.03, 0, 0), 1, 1}};
    scene.animation.frames = 2;
    scene.animation.tracks = {Track{1, {TrackKey{0, Vec3(1.9, 0, 0)}, TrackKey{1, Vec3(0.5, 0, 0)}}}};
    PreserveOptions o = preserveOptionsOf(scene);
    o.eps = 0.02;
    const std::vector<FrameResult> frames = runAnimation(scene, o);
    ASSERT_EQ(frames[0].sets.size(), 2u);
    const FrameResult& f = frames[1];
    ASSERT_EQ(f.sets.size(), 1u);
    EXPECT_EQ(f.sets[0].balls, (std::vector<uint32_t>{0, 1, 2}));
    EXPECT_GE(f.sets[0].merges, 1);
    EXPECT_TRUE(f.sets[0].reached);
    EXPECT_NEAR(f.sets[0].target, frames[0].totalVolume, 1e-12 * frames[0].totalVolume);
}

// The carried targets: a union set's target is the sum of the previous sets' targets, so the total target
// never moves. The measured targets: the previous frame's reached volumes.
TEST(Animation, TargetRules)
{
    const Scene scene = test::loadData("fig6b.json");
    PreserveOptions o = optionsFor(scene, PreserveMode::Global);
    const std::vector<FrameResult> carried = runAnimation(scene, o);
    for (const FrameResult& f : carried)
        EXPECT_NEAR(f.totalTarget, carried.front().totalVolume, 1e-12 * f.totalTarget);
    o.target = TargetRule::Measured;
    const std::vector<FrameResult> measured = runAnimation(scene, o);
    for (size_t t = 1; t < measured.size(); ++t)
        EXPECT_NEAR(measured[t].totalTarget, measured[t - 1].totalVolume, 1e-12 * measured[t].totalTarget);
}

// Any thread count gives the same numbers.
TEST(Animation, SameResultsForAnyThreadCount)
{
    const Scene scene = test::loadData("fig3-animation.json");
    PreserveOptions o = optionsFor(scene, PreserveMode::Local);
    o.frames = 8;
    std::vector<FrameResult> one, two;
    {
        tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
        one = runAnimation(scene, o);
    }
    {
        tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
        two = runAnimation(scene, o);
    }
    ASSERT_EQ(one.size(), two.size());
    for (size_t t = 0; t < one.size(); ++t) {
        ASSERT_EQ(one[t].sets.size(), two[t].sets.size());
        for (size_t s = 0; s < one[t].sets.size(); ++s) {
            EXPECT_EQ(one[t].sets[s].volume, two[t].sets[s].volume);
            EXPECT_EQ(one[t].sets[s].mu, two[t].sets[s].mu);
        }
        for (size_t i = 0; i < one[t].balls.size(); ++i)
            EXPECT_EQ(one[t].balls[i].ball.radius, two[t].balls[i].ball.radius);
    }
}

// The per-frame hook sees every frame in order with its balls (where an exporter writes a mesh).
TEST(Animation, FrameHookSeesEveryFrame)
{
    const Scene scene = test::loadData("fig6a.json");
    int seen = 0;
    runAnimation(scene, preserveOptionsOf(scene), [&](const FrameResult& f) {
        EXPECT_EQ(f.frame, seen++);
        EXPECT_EQ(f.balls.size(), scene.balls.size());
    });
    EXPECT_EQ(seen, scene.animation.frames);
}

} // namespace
} // namespace mv
