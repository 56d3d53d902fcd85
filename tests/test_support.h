#pragma once
#include "field/field.h"
#include "scene/scene.h"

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

// Exact volume of one ball alone: a sphere of radius s0 R with q f(s0) = T0 (NOTES.md).
double singleBallVolume(const Kernel& kernel, double radius, double density, double threshold);

} // namespace mv::test
