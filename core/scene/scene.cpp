#include "scene/scene.h"

#include <algorithm>

namespace mv {

namespace {

Vec3 centerOnTrack(const Track& track, int frame)
{
    const auto& keys = track.keys;
    if (frame <= keys.front().frame)
        return keys.front().center;
    if (frame >= keys.back().frame)
        return keys.back().center;
    for (size_t k = 1; k < keys.size(); ++k) {
        if (frame <= keys[k].frame) {
            const TrackKey& a = keys[k - 1];
            const TrackKey& b = keys[k];
            const double t = double(frame - a.frame) / double(b.frame - a.frame);
            return a.center + t * (b.center - a.center);
        }
    }
    return keys.back().center;
}

} // namespace

bool anyCapsule(const std::vector<Ball>& balls)
{
    return std::any_of(balls.begin(), balls.end(), [](const Ball& b) { return b.isCapsule(); });
}

bool Scene::hasCapsules() const
{
    return anyCapsule(balls);
}

std::vector<Ball> Scene::ballsAtFrame(int frame) const
{
    std::vector<Ball> result = balls;
    for (const Track& track : animation.tracks)
        if (!track.keys.empty())
            result[size_t(track.ball)].center = centerOnTrack(track, frame);
    return result;
}

} // namespace mv
