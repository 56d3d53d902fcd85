#include "scene/scene_arrays.h"

#include "error.h"
#include "field/kernel.h"
#include "graph/duty_coefficients.h"
#include "number_text.h"
#include "scene/scene_io.h"

#include <cmath>
#include <set>

namespace mv {

namespace {

[[noreturn]] void fail(const std::string& name, const std::string& reason)
{
    throw InputError(name + ": " + reason);
}

double checked(double value, bool positive, const std::string& name)
{
    if (const std::string problem = numberProblem(value, positive); !problem.empty())
        fail(name, problem + (std::isfinite(value) ? ", got " + exactNumber(value) : ""));
    return value;
}

std::string element(const char* array, size_t i)
{
    return std::string(array) + "[" + std::to_string(i) + "]";
}

std::string element(const char* array, size_t i, int k)
{
    return std::string(array) + "[" + std::to_string(i) + ", " + std::to_string(k) + "]";
}

Vec3 point(const double* xyz, const char* array, size_t i)
{
    Vec3 p;
    for (int k = 0; k < 3; ++k)
        p[k] = checked(xyz[3 * i + size_t(k)], false, element(array, i, k));
    return p;
}

void checkTracks(const std::vector<Track>& tracks, size_t balls)
{
    std::set<int> seen;
    for (size_t t = 0; t < tracks.size(); ++t) {
        const Track& track = tracks[t];
        const std::string name = element("tracks", t);
        if (track.ball < 0 || size_t(track.ball) >= balls)
            fail(name + ".ball", "ball " + std::to_string(track.ball) + " is out of range (the scene has " +
                                     std::to_string(balls) + " balls)");
        if (!seen.insert(track.ball).second)
            fail(name + ".ball", "ball " + std::to_string(track.ball) + " already has a track");
        if (track.keys.empty())
            fail(name + ".keys", "must hold at least one key");
        for (size_t k = 0; k < track.keys.size(); ++k) {
            const std::optional<int> previous = k ? std::optional<int>(track.keys[k - 1].frame) : std::nullopt;
            if (const std::string problem = keyFrameProblem(track.keys[k].frame, previous); !problem.empty())
                fail(element((name + ".frames").c_str(), k), problem);
            for (int c = 0; c < 3; ++c)
                checked(track.keys[k].center[c], false, element((name + ".centers").c_str(), k, c));
        }
    }
}

void checkPreserve(const PreserveSettings& p)
{
    if (const auto problem = coefficientProblem(p.coefficients))
        fail(p.coefficients.empty() ? std::string("coefficients") : element("coefficients", problem->index),
             problem->reason);
    checked(p.tolerance, true, "tolerance");
}

} // namespace

Scene sceneFromArrays(const SceneArrays& a)
{
    Scene scene;
    if (a.balls > kMaxBalls)
        fail("centers",
             std::to_string(a.balls) + " balls, past the " + std::to_string(kMaxBalls) + " a scene may hold");
    if (!findKernel(a.kernel))
        fail("kernel", "unknown kernel \"" + a.kernel + "\" (known: " + kernelNames() + ")");
    scene.name = a.name;
    scene.kernel = a.kernel;
    scene.threshold = checked(a.threshold, true, "threshold");
    scene.balls.resize(a.balls);
    for (size_t i = 0; i < a.balls; ++i) {
        Ball& b = scene.balls[i];
        b.center = point(a.centers, "centers", i);
        b.radius = checked(a.radii[i], true, element("radii", i));
        b.density = checked(a.densities[i], true, element("densities", i));
        if (a.axes) {
            b.axis = point(a.axes, "axes", i);
            if (const std::string problem = axisProblem(b.axis); !problem.empty())
                fail(element("axes", i), problem);
        }
    }
    if (const std::string problem = frameCountProblem(a.frames); !problem.empty())
        fail("frames", problem + ", got " + std::to_string(a.frames));
    scene.animation.frames = a.frames;
    checkTracks(a.tracks, a.balls);
    scene.animation.tracks = a.tracks;
    checkPreserve(a.preserve);
    scene.preserve = a.preserve;
    return scene;
}

} // namespace mv
