#pragma once
#include "enum_names.h"
#include "scene/particle_positions.h"

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace mv {

using Vec3 = Eigen::Vector3d;

// One metaball: contributes density * f(dist(p, skeleton) / radius) to the field. The skeleton is the centre,
// or for a capsule the segment center - axis .. center + axis (scene format version 2).
struct Ball {
    Vec3 center = Vec3::Zero();
    double radius = 1.0;      // R_i, influence radius (scene units)
    double density = 1.0;     // q_i, maximum density
    Vec3 axis = Vec3::Zero(); // a_i, a capsule's half-axis (scene units); zero for a point ball

    bool isCapsule() const { return axis != Vec3::Zero(); }
    // The radius about the centre of a sphere that holds the influence region: R, plus |a| for a capsule.
    double reach() const { return radius + axis.norm(); }
};

// Whether some ball is a capsule.
bool anyCapsule(const std::vector<Ball>& balls);

struct TrackKey {
    int frame = 0;
    Vec3 center = Vec3::Zero();
};

// A ball's keyframed centre: linear between keys, held before the first and after the last.
struct Track {
    int ball = 0;
    std::vector<TrackKey> keys; // frames strictly increasing
};

struct Animation {
    int frames = 1; // frame 0 is the scene as written
    std::vector<Track> tracks;
    // Every ball's centre at every frame, from a simulation, instead of tracks; nullptr for none. Shared, not
    // copied, between copies of the scene. A scene with positions has no tracks and positions->frames() frames.
    std::shared_ptr<const ParticlePositions> positions;
};

enum class PreserveMode { None, Global, Local };

template <>
struct EnumNames<PreserveMode> {
    static constexpr std::array names = {std::pair{PreserveMode::None, "none"},
                                         std::pair{PreserveMode::Global, "global"},
                                         std::pair{PreserveMode::Local, "local"}};
};

struct PreserveSettings {
    PreserveMode mode = PreserveMode::Global;
    std::vector<double> coefficients{4, 4, 2, 1}; // c_0, c_1, ... for local mode; the rest are 0
    double tolerance = 1e-4;                      // relative volume error per set and frame
};

// How the window shows the scene, kept in the file so that each scene opens as it was saved: the octree
// picture's depth, the subdivision's criterion and leaf rule (their names as the command line spells them), and
// the certified width of the window's volume. No command-line result depends on them.
constexpr int kMostOctreeDepth = 10; // deeper pictures are more cells than a window draws

struct WindowSettings {
    int octreeDepth = 6;
    std::string criterion = "tight";
    std::string leaf = "quadratic";
    double volumeRelError = 1e-3;
    bool operator==(const WindowSettings&) const = default;
};

struct Scene {
    std::string name;
    std::string kernel = "murakami";
    double threshold = 0.25; // T0
    std::vector<Ball> balls;
    Animation animation;
    PreserveSettings preserve;
    std::optional<WindowSettings> window; // absent: the window's defaults

    // Whether some ball is a capsule: such a scene is written as version 2.
    bool hasCapsules() const;
    // Centres of every ball at a frame, from the positions or else the tracks (frame 0 is not always the file's
    // centres: a track's first key wins). Past the positions' last frame the balls hold its centres.
    std::vector<Ball> ballsAtFrame(int frame) const;
};

// Gives the scene's balls their centres from positions at every frame, in place of its tracks; the scene then
// has positions->frames() frames. Throws InputError "NAME: reason" when the array holds another number of
// balls than the scene, or "NAME[frame, ball, axis]: reason" for a value no centre may have (numberProblem);
// `name` stands for the array (a file, "positions").
void usePositions(Scene& scene, std::shared_ptr<const ParticlePositions> positions, const std::string& name);

} // namespace mv
