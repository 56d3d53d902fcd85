// Editing a ball's centre at a frame (the window's balls table and drag).
#include "scene/scene_edit.h"

#include "error.h"

#include <gtest/gtest.h>

namespace mv {
namespace {

Scene twoBalls()
{
    Scene s;
    s.balls = {Ball{Vec3(0, 0, 0), 1.0, 1.0}, Ball{Vec3(2, 0, 0), 1.0, 1.0}};
    s.animation.frames = 11;
    s.animation.tracks = {Track{1, {TrackKey{0, Vec3(2, 0, 0)}, TrackKey{10, Vec3(2, 0, -4)}}}};
    return s;
}

TEST(MoveBallAtFrame, UntrackedBallTakesTheCentre)
{
    Scene s = twoBalls();
    moveBallAtFrame(s, 0, 5, Vec3(1, 2, 3));
    EXPECT_EQ(s.balls[0].center, Vec3(1, 2, 3));
    EXPECT_EQ(s.ballsAtFrame(7)[0].center, Vec3(1, 2, 3));
}

TEST(MoveBallAtFrame, TrackedBallIsThereAtThatFrameAndKeepsItsMotion)
{
    Scene s = twoBalls();
    moveBallAtFrame(s, 1, 5, Vec3(3, 1, -2));
    EXPECT_TRUE(s.ballsAtFrame(5)[1].center.isApprox(Vec3(3, 1, -2)));
    // The motion between keys is unchanged: frame 10 is still 4 below frame 0.
    const Vec3 drop = s.ballsAtFrame(10)[1].center - s.ballsAtFrame(0)[1].center;
    EXPECT_TRUE(drop.isApprox(Vec3(0, 0, -4)));
    EXPECT_EQ(s.balls[0].center, Vec3(0, 0, 0)); // the other ball did not move
}

TEST(MoveBallAtFrame, RefusesABallOutOfRange)
{
    Scene s = twoBalls();
    EXPECT_THROW(moveBallAtFrame(s, 2, 0, Vec3::Zero()), InputError);
}

} // namespace
} // namespace mv
