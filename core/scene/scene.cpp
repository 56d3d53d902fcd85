#include "scene/scene.h"

#include "error.h"

#include <algorithm>
#include <cmath>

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

// The track's rotation at a frame, spherical-linear between keys; nullopt for a track that does not turn.
std::optional<Eigen::Quaterniond> rotationOnTrack(const Track& track, int frame)
{
    const auto& keys = track.keys;
    if (!keys.front().rotation)
        return std::nullopt;
    if (frame <= keys.front().frame)
        return keys.front().rotation;
    for (size_t k = 1; k < keys.size(); ++k)
        if (frame <= keys[k].frame) {
            const TrackKey& a = keys[k - 1];
            const double t = double(frame - a.frame) / double(keys[k].frame - a.frame);
            return a.rotation->slerp(t, *keys[k].rotation);
        }
    return keys.back().rotation;
}

// The element turned to a new rotation: a capsule's axis keeps its place in the element's frame.
void turn(Ball& b, const Eigen::Quaterniond& rotation)
{
    if (b.isCapsule())
        b.axis = rotation * (b.rotation.conjugate() * b.axis);
    b.rotation = rotation;
}

bool isTurned(const Ball& b)
{
    return b.shape != Shape::Ball && b.rotation.coeffs() != Eigen::Quaterniond::Identity().coeffs();
}

} // namespace

double Ball::reach() const
{
    switch (shape) {
    case Shape::Plane: return radius + std::hypot(size.x(), size.y());
    case Shape::Cube: return radius + size.norm();
    case Shape::Ellipsoid: return radius * size.maxCoeff();
    case Shape::Ball:
    case Shape::Capsule: break;
    }
    return radius + axis.norm();
}

bool needsElementLoops(const Ball& ball)
{
    return ball.shape != Shape::Ball || ball.isNegative();
}

bool anyElement(const std::vector<Ball>& balls)
{
    return std::any_of(balls.begin(), balls.end(), [](const Ball& b) { return needsElementLoops(b); });
}

bool Scene::needsElements() const
{
    const bool turning = std::any_of(animation.tracks.begin(), animation.tracks.end(),
                                     [](const Track& t) { return !t.keys.empty() && t.keys.front().rotation; });
    return turning || anyElement(balls) || std::any_of(balls.begin(), balls.end(), isTurned);
}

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
    for (const Track& track : animation.tracks) {
        if (track.keys.empty())
            continue;
        Ball& b = result[size_t(track.ball)];
        b.center = centerOnTrack(track, frame);
        if (const auto rotation = rotationOnTrack(track, frame))
            turn(b, *rotation);
    }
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
