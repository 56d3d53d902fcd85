#include "scene/scene_edit.h"

#include "error.h"
#include "scene/scene_io.h"

#include <string>

namespace mv {

namespace {

void checkBall(const Scene& scene, size_t ball)
{
    if (ball >= scene.balls.size())
        throw InputError("ball " + std::to_string(ball) + " out of range: the scene has " +
                         std::to_string(scene.balls.size()) + " balls");
}

} // namespace

void moveBallAtFrame(Scene& scene, size_t ball, int frame, const Vec3& center)
{
    checkBall(scene, ball);
    const Vec3 delta = center - scene.ballsAtFrame(frame)[ball].center;
    if (const auto& p = scene.animation.positions)
        scene.animation.positions = p->withBallShifted(ball, delta);
    for (Track& track : scene.animation.tracks) {
        if (size_t(track.ball) != ball || track.keys.empty())
            continue;
        for (TrackKey& key : track.keys)
            key.center += delta;
    }
    scene.balls[ball].center += delta;
}

const char* ballValueName(BallValue which)
{
    switch (which) {
    case BallValue::X: return "x";
    case BallValue::Y: return "y";
    case BallValue::Z: return "z";
    case BallValue::Radius: return "R";
    case BallValue::Density: return "q";
    }
    return "?";
}

void setBallValue(Scene& scene, size_t ball, int frame, BallValue which, double value)
{
    const bool positive = which == BallValue::Radius || which == BallValue::Density;
    if (const std::string problem = numberProblem(value, positive); !problem.empty())
        throw InputError("ball " + std::to_string(ball) + ": " + ballValueName(which) + " " + problem);
    checkBall(scene, ball);
    if (positive) {
        (which == BallValue::Radius ? scene.balls[ball].radius : scene.balls[ball].density) = value;
        return;
    }
    Vec3 centre = scene.ballsAtFrame(frame)[ball].center;
    centre[int(which) - int(BallValue::X)] = value;
    moveBallAtFrame(scene, ball, frame, centre);
}

} // namespace mv
