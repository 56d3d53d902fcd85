#include "preserve/edit_step.h"

#include "error.h"

namespace mv {

FrameResult preserveEdit(const Scene& scene, const std::vector<Ball>& before, const std::vector<Ball>& after,
                         PreserveOptions options)
{
    if (before.size() != after.size())
        throw InputError("preserveEdit: " + std::to_string(before.size()) + " balls before, " +
                         std::to_string(after.size()) + " after");
    // The edit as a two-frame animation: frame 0 is `before`, frame 1 moves the edited centres.
    Scene step = scene;
    step.balls = before;
    step.animation = Animation{};
    step.animation.frames = 2;
    for (size_t i = 0; i < before.size(); ++i)
        if (before[i].center != after[i].center)
            step.animation.tracks.push_back(
                Track{int(i), {TrackKey{0, before[i].center}, TrackKey{1, after[i].center}}});
    options.frames = 2;
    PreservingAnimation animation(step, options);
    animation.next();
    return animation.next();
}

PreserveOptions previewOptions(PreserveOptions options, double leafEdge)
{
    constexpr double kPreviewLatticeFactor = 4.0;
    options.eps = kPreviewLatticeFactor * leafEdge;
    options.measureLeaf = LeafRule::Linear;
    return options;
}

} // namespace mv
