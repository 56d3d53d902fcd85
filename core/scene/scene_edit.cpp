#include "scene/scene_edit.h"

#include "error.h"

#include <string>

namespace mv {

void moveBallAtFrame(Scene& scene, size_t ball, int frame, const Vec3& center)
{
    if (ball >= scene.balls.size())
        throw InputError("ball " + std::to_string(ball) + " out of range: the scene has " +
                         std::to_string(scene.balls.size()) + " balls");
    const Vec3 delta = center - scene.ballsAtFrame(frame)[ball].center;
    for (Track& track : scene.animation.tracks) {
        if (size_t(track.ball) != ball || track.keys.empty())
            continue;
        for (TrackKey& key : track.keys)
            key.center += delta;
    }
    scene.balls[ball].center += delta;
}

} // namespace mv
