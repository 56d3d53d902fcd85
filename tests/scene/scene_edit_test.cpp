// Editing a ball's centre at a frame (the window's balls table and drag).
#include "scene/scene_edit.h"

#include "error.h"

#include <gtest/gtest.h>

#include <cmath>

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

TEST(SetBallValue, SetsRadiusDensityAndACoordinateAtTheFrame)
{
    Scene s = twoBalls();
    setBallValue(s, 0, 3, BallValue::Radius, 1.5);
    setBallValue(s, 0, 3, BallValue::Density, 0.5);
    setBallValue(s, 1, 5, BallValue::Z, -7);
    EXPECT_EQ(s.balls[0].radius, 1.5);
    EXPECT_EQ(s.balls[0].density, 0.5);
    EXPECT_DOUBLE_EQ(s.ballsAtFrame(5)[1].center.z(), -7);
    EXPECT_DOUBLE_EQ(s.ballsAtFrame(5)[1].center.x(), 2); // the other coordinates stay
}

// The window takes what a scene file would take, and names the ball and the value when it refuses.
TEST(SetBallValue, RefusesWhatTheSceneFileRefuses)
{
    Scene s = twoBalls();
    const Scene before = s;
    for (double bad : {0.0, -1.0, 1e-300, std::nan(""), 1e200}) {
        EXPECT_THROW(setBallValue(s, 0, 0, BallValue::Radius, bad), InputError) << bad;
        EXPECT_THROW(setBallValue(s, 0, 0, BallValue::Density, bad), InputError) << bad;
    }
    EXPECT_THROW(setBallValue(s, 0, 0, BallValue::X, 1e200), InputError);
    EXPECT_NO_THROW(setBallValue(s, 0, 0, BallValue::X, -1.0));
    try {
        setBallValue(s, 1, 0, BallValue::Radius, -2);
        ADD_FAILURE() << "R = -2 was taken";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "ball 1: R must be > 0");
    }
    EXPECT_EQ(s.balls[0].radius, before.balls[0].radius);
    EXPECT_THROW(setBallValue(s, 2, 0, BallValue::Radius, 1.0), InputError);
}

} // namespace
} // namespace mv
