#pragma once
#include "scene/scene.h"
#include "volume/lattice.h"

#include <cstddef>
#include <vector>

namespace mv {

// What floating point can lose when F, its gradient and its Hessian enclosure are summed over a cell's n
// balls in lattice coordinates. The certified bounds and the certified cell states widen by these amounts,
// so that they hold for the scene as written, not only for its rounded image (docs/method.md, "Rounding").
// The constants use the kernels' bounds |f_u| <= 4, |g| <= 8 and |dg| <= 64 on [0, 1), which kernel_test
// checks for every kernel.
struct RoundingBound {
    double maxDensity = 0; // q_max over the balls
    double minRadius = 1;  // R_min over the balls
    double threshold = 0;  // T0
    double position = 0;   // bound on the error of a ball's centre moved into lattice coordinates

    // |computed F - F| at a point, the threshold included, and the difference between the field of the
    // balls as moved into the lattice and as written.
    double value(size_t n) const;
    // |computed dF/dx_a - dF/dx_a|, per component.
    double gradient(size_t n) const;
};

RoundingBound roundingBound(const std::vector<Ball>& scene, const std::vector<Ball>& local, const LatticeBasis& basis,
                            double threshold);

} // namespace mv
