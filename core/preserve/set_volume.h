#pragma once
#include "field/kernel.h"
#include "scene/scene.h"
#include "volume/octree_volume.h"

#include <vector>

namespace mv {

// How the solver measures a set: on one fixed lattice of leaf edge eps for the whole animation, so that a set
// that did not change gives exactly the same cells and volume from frame to frame.
struct SetVolumeOptions {
    double eps = 0.05;                         // leaf edge of the lattice (scene units), > 0
    Criterion criterion = Criterion::Tight;    // Sect. 3.2
    LeafRule leaf = LeafRule::Quadratic;       // continuous in the parameters, so the solver sees no steps
    uint64_t cellBudget = kDefaultCellBudget;  // visited cells per measurement
};

struct SetVolume {
    double volume = 0;        // the extrapolated measure
    double plainVolume = 0;   // the lattice's own estimate
    uint64_t cells = 0;       // visited
    double seconds = 0;
};

// Volume of the field of these balls alone (a set's influence spheres meet no other set's, so the other
// balls add nothing there), on the eps lattice: the same balls give the same cells, wherever the root lies.
// The measure is the lattice estimate Richardson-extrapolated with the 2 eps estimate of the same pass,
// V + (V - V_2eps) / (2^p - 1) for the rule's order p: the rule's bias changes with a set's shape, and what the
// solver keeps constant should be the volume, not the bias. With the quadratic rule the measure follows the true
// volume closely (ten-merge's true drift at the default lattice: 1.0e-4 against 1.7e-4 with the linear rule).
SetVolume setVolume(const std::vector<Ball>& balls, const Kernel& kernel, double threshold,
                    const SetVolumeOptions& options);

} // namespace mv
