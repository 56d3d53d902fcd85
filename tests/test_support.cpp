#include "test_support.h"

#include "field/kernel.h"
#include "graph/metaball_graph.h"
#include "graph/weights.h"
#include "scene/scene_io.h"
#include "volume/error_control.h"

#include <cmath>
#include <numbers>

namespace mv::test {

std::string dataPath(const std::string& name)
{
    return std::string(METAVOL_DATA_DIR) + "/" + name;
}

Scene loadData(const std::string& name)
{
    return readScene(dataPath(name));
}

Field fieldOf(const Scene& scene)
{
    return Field(scene.balls, kernelByName(scene.kernel), scene.threshold);
}

double convergenceOrder(const std::vector<double>& edges, const std::vector<double>& errors)
{
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    const double n = double(edges.size());
    for (size_t k = 0; k < edges.size(); ++k) {
        const double x = std::log(edges[k]), y = std::log(errors[k]);
        sx += x;
        sy += y;
        sxx += x * x;
        sxy += x * y;
    }
    return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

double singleBallVolume(const Kernel& kernel, double radius, double density, double threshold)
{
    if (threshold >= density)
        return 0;
    const double r = kernel.radiusAtLevel(threshold / density) * radius;
    return 4.0 / 3.0 * std::numbers::pi * r * r * r;
}

std::vector<int> hopsFromTrackedBalls(const Scene& scene)
{
    std::vector<char> moving(scene.balls.size(), 0);
    for (const Track& t : scene.animation.tracks)
        moving[size_t(t.ball)] = 1;
    std::vector<uint32_t> all(scene.balls.size());
    for (uint32_t i = 0; i < all.size(); ++i)
        all[i] = i;
    return hopDistances(buildMetaballGraph(scene.ballsAtFrame(0)), all, moving);
}

VolumeResult splitAsCertified(const Field& field, SubdivisionOptions options, double relError)
{
    options.refinement = {};
    const VolumeResult unsplit = subdivisionVolume(field, options);
    options.refinement =
        certifiedRefinement(relError, unsplit.lower, double(unsplit.cells.undetermined), unsplit.leafEdge);
    return subdivisionVolume(field, options);
}

} // namespace mv::test
