// A drag in the window, preserved as one step of Sect. 2: the moved ball's set keeps its volume.
#include "preserve/edit_step.h"

#include "error.h"
#include "field/kernel.h"
#include "preserve/set_volume.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace mv {
namespace {

TEST(PreserveEdit, ADraggedBallKeepsItsSetsVolumeWithinTolerance)
{
    const Scene scene = test::loadData("fig3-five-balls.json");
    const std::vector<Ball> before = scene.ballsAtFrame(0);
    std::vector<Ball> after = before;
    after[3].center += Vec3(0.3, 0.0, 0.2); // pull the end ball of the three-ball set a little away
    PreserveOptions options = preserveOptionsOf(scene);
    const FrameResult r = preserveEdit(scene, before, after, options);
    ASSERT_EQ(r.balls.size(), before.size());
    EXPECT_TRUE(r.balls[3].moving);
    EXPECT_FALSE(r.balls[2].moving);
    EXPECT_EQ(r.balls[3].ball.center, after[3].center);
    for (const SetResult& set : r.sets) {
        EXPECT_TRUE(set.reached);
        EXPECT_LE(std::abs(set.relativeError()), options.solver.tolerance * 1.0001);
    }
    // The set that changed was adjusted: its balls are no longer the file's R.
    const SetResult& moved = r.sets[r.balls[3].set];
    EXPECT_TRUE(moved.solved);
    EXPECT_NE(r.balls[3].ball.radius, before[3].radius);
}

// A drag measures the volumes before it once and solves every move from them: each move's step is the one a
// fresh edit to the same place gives, bit for bit, whatever moves came before it.
TEST(PreserveEdit, EachMoveOfADragIsSolvedAsIfItWereTheOnlyOne)
{
    const Scene scene = test::loadData("fig3-five-balls.json");
    const std::vector<Ball> before = scene.ballsAtFrame(0);
    const PreserveOptions options = preserveOptionsOf(scene);
    const EditStep drag(scene, before, options);
    std::vector<Ball> after = before;
    for (int move = 1; move <= 3; ++move) {
        after[3].center = before[3].center + Vec3(0.1 * move, 0.0, 0.05 * move);
        const FrameResult step = drag.to(after);
        const FrameResult alone = preserveEdit(scene, before, after, options);
        ASSERT_EQ(step.sets.size(), alone.sets.size());
        for (size_t s = 0; s < step.sets.size(); ++s) {
            EXPECT_EQ(step.sets[s].mu, alone.sets[s].mu) << "move " << move << ", set " << s;
            EXPECT_EQ(step.sets[s].volume, alone.sets[s].volume);
            EXPECT_EQ(step.sets[s].target, alone.sets[s].target);
        }
        for (size_t b = 0; b < step.balls.size(); ++b)
            EXPECT_EQ(step.balls[b].ball.radius, alone.balls[b].ball.radius);
    }
}

// A trial frame leaves the animation where it was: the next frame is the one its tracks give.
TEST(PreserveEdit, ATrialFrameDoesNotAdvanceTheAnimation)
{
    const Scene scene = test::loadData("drops-38.json");
    const PreserveOptions options = preserveOptionsOf(scene);
    PreservingAnimation tried(scene, options), plain(scene, options);
    EXPECT_THROW(tried.trial(scene.ballsAtFrame(1)), std::logic_error); // no frame before it yet
    tried.next();
    plain.next();
    std::vector<Ball> elsewhere = scene.ballsAtFrame(1);
    elsewhere[0].center += Vec3(0.2, 0.0, 0.0);
    (void)tried.trial(elsewhere);
    const FrameResult a = tried.next(), b = plain.next();
    ASSERT_EQ(a.balls.size(), b.balls.size());
    for (size_t i = 0; i < a.balls.size(); ++i) {
        EXPECT_EQ(a.balls[i].ball.center, b.balls[i].ball.center);
        EXPECT_EQ(a.balls[i].ball.radius, b.balls[i].ball.radius);
    }
    EXPECT_EQ(a.totalTarget, b.totalTarget);
}

// The preview's lattice is four times as coarse as the animation's on a small scene, and coarser on a big
// one, so that measuring the whole frame visits at most kPreviewCells cells.
TEST(PreserveEdit, ThePreviewLatticeVisitsAtMostItsBudgetOfCells)
{
    for (const char* name : {"fig3-five-balls.json", "blob-1000.json"}) {
        const Scene scene = test::loadData(name);
        const std::vector<Ball> frame = scene.ballsAtFrame(0);
        PreserveOptions options = preserveOptionsOf(scene);
        const double leaf = 0.05;
        const PreserveOptions preview = previewOptions(options, leaf, scene, frame);
        EXPECT_EQ(preview.measureLeaf, LeafRule::Linear);
        EXPECT_GE(preview.eps, 4 * leaf) << name;
        SetVolumeOptions measure;
        measure.eps = preview.eps;
        measure.leaf = preview.measureLeaf;
        const SetVolume v = volumeOfSet(frame, kernelByName(scene.kernel), scene.threshold, measure);
        EXPECT_LE(v.cells, kPreviewCells) << name;
        if (std::string(name) == "fig3-five-balls.json")
            EXPECT_EQ(preview.eps, 4 * leaf);
        else
            EXPECT_GT(preview.eps, 4 * leaf); // its lattice at 4 * leaf visits more than the budget
    }
}

TEST(PreserveEdit, RefusesListsOfDifferentLengths)
{
    const Scene scene = test::loadData("fig3-five-balls.json");
    std::vector<Ball> before = scene.ballsAtFrame(0);
    std::vector<Ball> after(before.begin(), before.begin() + 3);
    EXPECT_THROW(preserveEdit(scene, before, after, preserveOptionsOf(scene)), InputError);
}

} // namespace
} // namespace mv
