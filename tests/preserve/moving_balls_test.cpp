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
