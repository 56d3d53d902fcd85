// The moving balls of Sect. 4.2: those whose centre changed since the previous frame. The animation's frames
// and the window's lecture caption both count them with movingBalls.
#include "preserve/moving_balls.h"

#include "preserve/animation.h"
#include "test_support.h"

#include <gtest/gtest.h>

namespace mv {
namespace {

TEST(MovingBallsSect4_2, AreThoseWhoseCentreChanged)
{
    std::vector<Ball> before(3), after(3);
    for (size_t i = 0; i < 3; ++i)
        before[i].center = after[i].center = Vec3(double(i), 0, 0);
    after[1].center.z() = 1e-12;
    after[2].radius = 2; // a new radius alone does not make a ball move
    EXPECT_EQ(movingBalls(before, after), (std::vector<char>{0, 1, 0}));
    EXPECT_EQ(movingBalls({}, after), (std::vector<char>{0, 0, 0}));
}

// A set moved whole keeps its field up to the motion: one translation for every ball, to the rounding of
// interpolated tracks, and R, q and axes as they were.
TEST(MovingBallsSect4_2, ASetMovedByOneTranslationIsMovedRigidly)
{
    std::vector<Ball> before(3);
    for (size_t i = 0; i < 3; ++i)
        before[i].center = Vec3(double(i), 1, 2);
    std::vector<Ball> after = before;
    const Vec3 shift(0.25, -0.5, 1e-3);
    for (Ball& b : after)
        b.center += shift;
    const std::vector<uint32_t> all{0, 1, 2};
    EXPECT_TRUE(movedRigidly(all, before, after));
    after[2].center.x() += 1e-15; // a track's rounding
    EXPECT_TRUE(movedRigidly(all, before, after));
    after[2].center.x() += 1e-9; // a ball moving apart from the others changes the set's shape
    EXPECT_FALSE(movedRigidly(all, before, after));
    EXPECT_TRUE(movedRigidly({0, 1}, before, after)); // the balls not asked about do not count
    after = before;
    after[1].radius *= 1.001;
    EXPECT_FALSE(movedRigidly(all, before, after));
    after = before;
    after[0].density *= 1.001;
    EXPECT_FALSE(movedRigidly(all, before, after));
    after = before;
    after[0].axis = Vec3(0, 0, 0.5);
    EXPECT_FALSE(movedRigidly(all, before, after));
}

TEST(MovingBallsSect4_2, AreTheOnesTheAnimationMarksOnDrops38)
{
    const Scene scene = test::loadData("drops-38.json");
    PreserveOptions o = preserveOptionsOf(scene);
    o.mode = PreserveMode::None;
    PreservingAnimation animation(scene, o);
    int frames = 0, marked = 0;
    while (!animation.finished() && frames < 5) {
        const FrameResult f = animation.next();
        if (f.frame > 0) {
            const std::vector<char> moving = movingBalls(scene.ballsAtFrame(f.frame - 1), scene.ballsAtFrame(f.frame));
            ASSERT_EQ(moving.size(), f.balls.size());
            for (size_t i = 0; i < moving.size(); ++i) {
                EXPECT_EQ(bool(moving[i]), f.balls[i].moving) << "frame " << f.frame << " ball " << i;
                marked += moving[i];
            }
        }
        ++frames;
    }
    EXPECT_GT(marked, 0); // drops-38's drops fall from the first frames on
}

} // namespace
} // namespace mv
