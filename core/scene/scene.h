#pragma once
#include "enum_names.h"
#include "scene/particle_positions.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace mv {

using Vec3 = Eigen::Vector3d;

// Blender's metaball element types. The field of each is q f(D / R), D the distance from p, in the element's
// frame, to its skeleton: a point (ball), a segment (capsule), a rectangle (plane) or a box (cube); an
// ellipsoid's D is the distance to its centre with each local axis k first divided by its stretch size_k.
enum class Shape { Ball, Capsule, Plane, Ellipsoid, Cube };

template <>
struct EnumNames<Shape> {
    static constexpr std::array names = {std::pair{Shape::Ball, "ball"}, std::pair{Shape::Capsule, "capsule"},
                                         std::pair{Shape::Plane, "plane"}, std::pair{Shape::Ellipsoid, "ellipsoid"},
                                         std::pair{Shape::Cube, "cube"}};
};

// One metaball element: contributes density * f(D / radius) to the field (Shape). A ball with a non-zero
// axis is a capsule, its skeleton the segment center - axis .. center + axis (scene format version 2); a plane,
// ellipsoid or cube (version 3) has a size and a rotation instead. A negative density carves the liquid.
struct Ball {
    Vec3 center = Vec3::Zero();
    double radius = 1.0;       // R_i, influence radius (scene units)
    double density = 1.0;      // q_i, maximum density; < 0 for a negative element
    Vec3 axis = Vec3::Zero();  // a_i, a capsule's half-axis (scene units); zero for every other shape
    Shape shape = Shape::Ball; // Ball (a point, or a capsule when axis is non-zero), Plane, Ellipsoid or Cube
    // A plane's half sizes x, y (z is 0) and a cube's x, y, z; an ellipsoid's stretch along its axes (> 0).
    Vec3 size = Vec3::Zero();
    // The element's frame: local axis k is rotation * e_k. A capsule's axis is in world space already; its
    // rotation only turns it when an animation key turns the element.
    Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();

    bool isCapsule() const { return axis != Vec3::Zero(); }
    bool isNegative() const { return density < 0; }
    // The element type, Capsule for a ball with an axis.
    Shape type() const { return shape == Shape::Ball && isCapsule() ? Shape::Capsule : shape; }
    // The radius about the centre of a sphere that holds the influence region.
    double reach() const;
    // The smallest scale of the influence region's shape, which cells must resolve: R, or for an ellipsoid
    // its least radius of curvature, R min(size)^2 / max(size), at the ends of its longest axis.
    double featureRadius() const
    {
        return shape == Shape::Ellipsoid ? radius * size.minCoeff() * size.minCoeff() / size.maxCoeff() : radius;
    }
};

// Whether some element needs more than the point and capsule loops: a plane, ellipsoid or cube, or a negative
// density (scene format version 3).
bool needsElementLoops(const Ball& ball);
bool anyElement(const std::vector<Ball>& balls);

// Whether some ball is a capsule.
bool anyCapsule(const std::vector<Ball>& balls);

struct TrackKey {
    TrackKey() = default;
    TrackKey(int f, const Vec3& c, std::optional<Eigen::Quaterniond> r = std::nullopt)
        : frame(f), center(c), rotation(std::move(r))
    {
    }
    int frame = 0;
    Vec3 center = Vec3::Zero();
    // The element's rotation from this key on (version 3): every key of a track has one or none has.
    std::optional<Eigen::Quaterniond> rotation;
};

// A ball's keyframed centre, and rotation: linear (the rotation spherical-linear) between keys, held before
// the first and after the last. A turned capsule's axis turns with it.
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
    // Whether the scene needs version 3: an element of Blender's other types, a negative element, a rotated
    // element or a track that turns one.
    bool needsElements() const;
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
