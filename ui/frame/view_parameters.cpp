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

ViewParameters withWindowSettings(ViewParameters p, const std::optional<WindowSettings>& settings)
{
    const WindowSettings w = settings.value_or(WindowSettings{});
    const ViewParameters defaults;
    // The reader has checked the names; a scene built in memory with another falls back to the default.
    p.subdivision.depth = w.octreeDepth;
    p.subdivision.criterion = fromString<Criterion>(w.criterion).value_or(defaults.subdivision.criterion);
    p.subdivision.leaf = fromString<LeafRule>(w.leaf).value_or(defaults.subdivision.leaf);
    p.relError = w.volumeRelError;
    return p;
}

WindowSettings windowSettingsOf(const ViewParameters& p)
{
    WindowSettings w;
    w.octreeDepth = p.subdivision.depth;
    w.criterion = toString(p.subdivision.criterion);
    w.leaf = toString(p.subdivision.leaf);
    w.volumeRelError = p.relError;
    return w;
}

PreserveOptions preserveOptionsFor(const Scene& scene, const ViewParameters& parameters)
{
    PreserveOptions options = preserveOptionsOf(scene);
    options.localWeights = parameters.weights;
    options.solver.control = parameters.control;
    return options;
}

} // namespace mv::ui
