#pragma once
#include "field/field.h"
#include "scene/scene.h"
#include "volume/octree_volume.h"

#include <sstream>
#include <string>
#include <vector>

namespace mv::test {

// The comma-separated fields of one CSV line (the project's CSVs quote nothing).
inline std::vector<std::string> csvFields(const std::string& line)
{
    std::vector<std::string> out;
    std::stringstream in(line);
    for (std::string field; std::getline(in, field, ',');)
        out.push_back(field);
    return out;
}

// Path of a bundled scene in data/.
std::string dataPath(const std::string& name);

Scene loadData(const std::string& name);

// The field of a scene's frame 0 as written.
Field fieldOf(const Scene& scene);

// Least-squares slope of log(y) against log(x): the order of convergence of errors y at cell edges x.
double convergenceOrder(const std::vector<double>& edges, const std::vector<double>& errors);

// Exact volume of one ball alone: a sphere of radius s0 R with q f(s0) = T0 (docs/method.md).
double singleBallVolume(const Kernel& kernel, double radius, double density, double threshold);

// Each ball's hop distance, on frame 0's metaball graph, from the balls the scene's tracks move (Sect. 4.2).
std::vector<int> hopsFromTrackedBalls(const Scene& scene);

// The pass --certified runs at options' depth to prove relError: an unsplit pass there, then a pass that
// splits the cells still too wide for their share (certifiedRefinement).
VolumeResult splitAsCertified(const Field& field, SubdivisionOptions options, double relError = 1e-3);

} // namespace mv::test
