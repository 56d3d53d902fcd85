#include "test_support.h"

#include "field/kernel.h"
#include "scene/scene_io.h"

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

double singleBallVolume(const Kernel& kernel, double radius, double density, double threshold)
{
    if (threshold >= density)
        return 0;
    const double r = kernel.radiusAtLevel(threshold / density) * radius;
    return 4.0 / 3.0 * std::numbers::pi * r * r * r;
}

} // namespace mv::test
