#include "preserve/set_volume.h"

#include "error.h"
#include "field/field.h"

#include <cmath>

namespace mv {

SetVolume setVolume(const std::vector<Ball>& balls, const Kernel& kernel, double threshold,
                    const SetVolumeOptions& options)
{
    if (!(options.eps > 0))
        throw InputError("the lattice's leaf edge must be > 0, got " + std::to_string(options.eps));
    SetVolume out;
    if (balls.empty())
        return out;
    const Box bounds = influenceBounds(balls);
    Vec3 shift;
    for (int a = 0; a < 3; ++a)
        shift[a] = -std::floor(bounds.lo[a] / options.eps) * options.eps;
    std::vector<Ball> moved = balls;
    for (Ball& b : moved)
        b.center += shift;
    const Field field(std::move(moved), kernel, threshold);
    SubdivisionOptions s;
    s.eps = options.eps;
    s.criterion = options.criterion;
    s.leaf = options.leaf;
    s.cellBudget = options.cellBudget;
    const VolumeResult r = subdivisionVolume(field, s);
    out.volume = r.volume;
    out.cells = r.cells.visited;
    out.seconds = r.seconds;
    return out;
}

} // namespace mv
