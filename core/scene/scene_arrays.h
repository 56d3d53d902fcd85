#pragma once
#include "scene/scene.h"

#include <cstddef>
#include <string>
#include <vector>

namespace mv {

// A scene as arrays, the way a program holds its balls: what a scene file holds, without the JSON. The
// pointers are read only while sceneFromArrays runs.
struct SceneArrays {
    size_t balls = 0;
    const double* centers = nullptr;   // balls x 3, C order (scene units)
    const double* radii = nullptr;     // balls, R_i
    const double* densities = nullptr; // balls, q_i
    const double* axes = nullptr;      // balls x 3, capsules' half-axes; nullptr: every ball is a point ball
    std::string name;
    std::string kernel = "murakami";
    double threshold = 0.25; // T0
    int frames = 1;
    std::vector<Track> tracks;
    PreserveSettings preserve;
};

// The scene, checked by the rules a scene file is read by (numberProblem, axisProblem, keyFrameProblem,
// frameCountProblem, coefficientProblem, the kernels and kMaxBalls). Throws InputError "ARRAY[INDEX]: reason"
// naming the array and the element, e.g. "radii[3]: must be > 0, got -1" or "centers[2, 1]: must be finite".
Scene sceneFromArrays(const SceneArrays& arrays);

} // namespace mv
