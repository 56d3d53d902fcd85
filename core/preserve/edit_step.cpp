#include "preserve/edit_step.h"

#include "field/kernel.h"
#include "preserve/set_solve.h"

#include <algorithm>
#include <cmath>

namespace mv {

namespace {

PreserveOptions twoFrames(PreserveOptions options)
{
    options.frames = 2;
    return options;
}

} // namespace

// The edit as a two-frame animation whose frame 0 is `before`; each edit is a trial of frame 1.
Scene EditStep::frozen(const Scene& scene, const std::vector<Ball>& before)
{
    Scene step = scene;
    step.balls = before;
    step.animation = Animation{};
    step.animation.frames = 2;
    return step;
}

EditStep::EditStep(const Scene& scene, const std::vector<Ball>& before, PreserveOptions options)
    : animation_(frozen(scene, before), twoFrames(std::move(options)))
{
    animation_.next();
}

FrameResult EditStep::to(const std::vector<Ball>& after) const
{
    return animation_.trial(after);
}

FrameResult preserveEdit(const Scene& scene, const std::vector<Ball>& before, const std::vector<Ball>& after,
                         PreserveOptions options)
{
    return EditStep(scene, before, std::move(options)).to(after);
}

PreserveOptions previewOptions(PreserveOptions options, double leafEdge, const Scene& scene,
                               const std::vector<Ball>& frame)
{
    constexpr double kPreviewLatticeFactor = 4.0;
    options.measureLeaf = LeafRule::Linear;
    const SetVolumeOptions probe = volumeOptionsForSet(options, kPreviewLatticeFactor * leafEdge);
    const double cells = double(volumeOfSet(frame, kernelByName(scene.kernel), scene.threshold, probe).cells);
    // Visited cells lie mostly along the surface, so they fall at least as fast as eps^-2: the square root
    // brings a frame past the budget to it or below.
    options.eps = probe.eps * std::max(1.0, std::sqrt(cells / double(kPreviewCells)));
    return options;
}

} // namespace mv
