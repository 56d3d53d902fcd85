#include "scene/scene.h"

#include "error.h"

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
    if (const auto& p = animation.positions) {
        const size_t k = std::min(size_t(std::max(frame, 0)), p->frames() - 1);
        for (size_t i = 0; i < result.size(); ++i)
            result[i].center = p->center(k, i);
        return result;
    }
    for (const Track& track : animation.tracks)
        if (!track.keys.empty())
            result[size_t(track.ball)].center = centerOnTrack(track, frame);
    return result;
}

} // namespace mv

namespace mv {

void usePositions(Scene& scene, std::shared_ptr<const ParticlePositions> positions, const std::string& name)
{
    if (positions->balls() != scene.balls.size())
        throw InputError(name + ": holds " + std::to_string(positions->balls()) + " balls per frame (shape (" +
                         std::to_string(positions->frames()) + ", " + std::to_string(positions->balls()) +
                         ", 3)), the scene has " + std::to_string(scene.balls.size()));
    if (const auto bad = positions->firstBadValue())
        throw InputError(name + *bad);
    scene.animation.frames = int(positions->frames());
    scene.animation.tracks.clear();
    scene.animation.positions = std::move(positions);
}

} // namespace mv
