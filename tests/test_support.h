#pragma once
#include "field/field.h"
#include "scene/scene.h"

#include <string>

namespace mv::test {

// Path of a bundled scene in data/.
std::string dataPath(const std::string& name);

Scene loadData(const std::string& name);

// The field of a scene's frame 0 as written.
Field fieldOf(const Scene& scene);

// Exact volume of one ball alone: a sphere of radius s0 R with q f(s0) = T0 (NOTES.md).
double singleBallVolume(const Kernel& kernel, double radius, double density, double threshold);

} // namespace mv::test
