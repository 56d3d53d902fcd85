#pragma once
#include "preserve/animation.h"

#include <vector>

namespace mv {

// Preservation of a hand edit, as one animation step (paper Sect. 2): `before` is the frame as it stood,
// `after` the same balls with some centres moved (a drag in the window). The balls whose centre changed are
// the moving ones; every set is adjusted (mu per set) to keep the volume it had before. Returns that step:
// the adjusted balls, weights and sets. R and q of `after` are ignored (those of `before` are adjusted).
// Throws InputError when the two lists differ in length.
FrameResult preserveEdit(const Scene& scene, const std::vector<Ball>& before, const std::vector<Ball>& after,
                         PreserveOptions options);

// The cheaper measure a live preview of an edit uses while the mouse moves: a lattice four times as coarse
// as the animation's (leafEdge: its leaf edge; 1/64 of the cells) and the linear leaf rule. The tolerance
// holds in that lattice's measure; the series computed when the edit ends uses the full lattice.
PreserveOptions previewOptions(PreserveOptions options, double leafEdge);

} // namespace mv
