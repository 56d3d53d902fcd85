#pragma once
#include "enum_names.h"
#include <Eigen/Core>
#include <string>
#include <vector>

namespace mv {

using Vec3 = Eigen::Vector3d;

// One metaball: contributes density * f(|p - center| / radius) to the field.
struct Ball {
    Vec3 center = Vec3::Zero();
    double radius = 1.0;  // R_i, influence radius (scene units)
    double density = 1.0; // q_i, maximum density
};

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

struct Scene {
    std::string name;
    std::string kernel = "murakami";
    double threshold = 0.25; // T0
    std::vector<Ball> balls;
    Animation animation;
    PreserveSettings preserve;

    // Centres of every ball at a frame, from the tracks (frame 0 is not always the file's centres:
    // a track's first key wins).
    std::vector<Ball> ballsAtFrame(int frame) const;
};

} // namespace mv
