#include "ui/frame/view_parameters.h"

#include <algorithm>

namespace mv::ui {

ViewParameters previewParameters(ViewParameters p, bool octreeShown, bool solved)
{
    constexpr int kPreviewMeshFactor = 2;
    constexpr int kLeastMesh = 16;
    p.subdivision.certify = false;
    p.subdivision.leaf = LeafRule::Linear;
    p.meshResolution = std::max(kLeastMesh, p.meshResolution / kPreviewMeshFactor);
    p.checkMesh = false;
    p.recordOctree = octreeShown;
    p.measureVolume = !solved;
    p.relError = 0;
    return p;
}

ViewParameters fullFrameParameters(ViewParameters p)
{
    p.measureVolume = false;
    return p;
}

PreserveOptions preserveOptionsFor(const Scene& scene, const ViewParameters& parameters)
{
    PreserveOptions options = preserveOptionsOf(scene);
    options.localWeights = parameters.weights;
    options.solver.control = parameters.control;
    return options;
}

} // namespace mv::ui
