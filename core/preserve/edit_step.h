#pragma once
#include "preserve/animation.h"

#include <cstdint>
#include <vector>

namespace mv {

// Preservation of a hand edit, as one animation step (paper Sect. 2): `before` is the frame as it stood, and
// each edit gives the same balls with some centres moved (a drag in the window). The balls whose centre
// changed are the moving ones; every set is adjusted (mu per set) to keep the volume it had before. The
// volumes before are measured once, when the edit begins, so a drag's mouse moves pay for their own solves
// only; every edit is solved from `before`, so the result does not depend on the path the mouse took.
class EditStep {
public:
    EditStep(const Scene& scene, const std::vector<Ball>& before, PreserveOptions options);
    // The step to `after`: the adjusted balls, weights and sets. R and q of `after` are ignored (those of
    // `before` are adjusted). Throws InputError when after's length is not before's.
    FrameResult to(const std::vector<Ball>& after) const;

private:
    static Scene frozen(const Scene& scene, const std::vector<Ball>& before);

    PreservingAnimation animation_;
};

// One edit alone: EditStep(scene, before, options).to(after).
FrameResult preserveEdit(const Scene& scene, const std::vector<Ball>& before, const std::vector<Ball>& after,
                         PreserveOptions options);

// The cells a live preview's measure visits on a whole frame, at most: a few milliseconds of subdivision, so
// that a drag's re-solve costs about the same on every scene.
constexpr uint64_t kPreviewCells = 150'000;

// The cheaper measure a live preview of an edit uses while the mouse moves: the linear leaf rule on a lattice
// four times as coarse as the animation's (leafEdge: its leaf edge; 1/64 of the cells), or coarser where
// measuring the whole frame on it would visit more than kPreviewCells cells (one measurement of frame finds
// out). The tolerance holds in that lattice's measure; the series computed when the edit ends uses the full
// lattice.
PreserveOptions previewOptions(PreserveOptions options, double leafEdge, const Scene& scene,
                               const std::vector<Ball>& frame);

} // namespace mv
