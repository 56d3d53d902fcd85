#pragma once
#include "field/kernel.h"
#include "scene/scene.h"
#include "volume/octree_volume.h"

#include <vector>

namespace mv {

// How the solver measures a set: on one eps lattice of space, fixed for the whole animation (a general,
// tilted placement), so that a set that did not change gives exactly the same cells and volume from frame
// to frame and the measure moves continuously with R, q and the centres.
struct SetVolumeOptions {
    double eps = 0.05;                        // leaf edge of the lattice (scene units), > 0
    Criterion criterion = Criterion::Tight;   // Sect. 3.2
    LeafRule leaf = LeafRule::Quadratic;      // continuous in the parameters, so the solver sees no steps
    uint64_t cellBudget = kDefaultCellBudget; // visited cells per measurement
    WorkMeter* meter = nullptr;               // the run's kernel terms (SubdivisionOptions::meter)
    BlockCache* blocks = nullptr;             // earlier measurements' blocks (SubdivisionOptions::blocks)
};

struct SetVolume {
    double volume = 0;  // the lattice's estimate
    uint64_t cells = 0; // visited
    double seconds = 0;
};

// Volume of the field of these balls alone (a set's influence spheres meet no other set's, so the other
// balls add nothing there), on the eps lattice.
SetVolume volumeOfSet(const std::vector<Ball>& balls, const Kernel& kernel, double threshold,
                      const SetVolumeOptions& options);

// The lattice for an animation: error control on frame 0 to an estimated relative error of `relError`,
// whose finest edge becomes eps. estimatedError gets the relative error reached there.
SetVolumeOptions chooseSetLattice(const std::vector<Ball>& frame0, const Kernel& kernel, double threshold,
                                  double relError, uint64_t cellBudget, double& estimatedError,
                                  WorkMeter* meter = nullptr);

} // namespace mv
