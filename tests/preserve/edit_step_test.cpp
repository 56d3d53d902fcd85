// A drag in the window, preserved as one step of Sect. 2: the moved ball's set keeps its volume.
#include "preserve/edit_step.h"

#include "error.h"
#include "preserve/set_volume.h"
#include "test_support.h"

#include <gtest/gtest.h>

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

TEST(PreserveEdit, RefusesListsOfDifferentLengths)
{
    const Scene scene = test::loadData("fig3-five-balls.json");
    std::vector<Ball> before = scene.ballsAtFrame(0);
    std::vector<Ball> after(before.begin(), before.begin() + 3);
    EXPECT_THROW(preserveEdit(scene, before, after, preserveOptionsOf(scene)), InputError);
}

} // namespace
} // namespace mv
