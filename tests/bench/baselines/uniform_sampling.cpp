#include "bench/baselines/uniform_sampling.h"

#include "error.h"
#include "wall_clock.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <chrono>
#include <cmath>
#include <string>

namespace mv {

UniformSamplingResult uniformSamplingVolume(const Field& field, const UniformSamplingOptions& options)
{
    const auto start = Clock::now();
    UniformSamplingResult r;
    const Box bounds = field.bounds();
    if (bounds.empty())
        return r;
    const Vec3 extent = bounds.size();
    if (options.cellEdge > 0) {
        r.cellEdge = options.cellEdge;
    } else {
        if (options.resolution < 1)
            throw InputError("uniform sampling: resolution " + std::to_string(options.resolution) + " must be >= 1");
        r.cellEdge = extent.maxCoeff() / options.resolution;
    }
    double count = 1;
    for (int a = 0; a < 3; ++a) {
        const double n = std::max(1.0, std::ceil(extent[a] / r.cellEdge));
        count *= n;
        if (n > 2e9 || count > double(options.sampleBudget))
            throw BudgetRefused("uniform sampling: a cell edge of " + std::to_string(r.cellEdge) + " needs " +
                                std::to_string(count) + " or more evaluations, past the budget of " +
                                std::to_string(options.sampleBudget));
        r.cells[a] = int(n);
    }
    // The grid is centred on the bounds, so the cells that stick out do so evenly on both sides.
    const Vec3 size(r.cells[0] * r.cellEdge, r.cells[1] * r.cellEdge, r.cells[2] * r.cellEdge);
    r.grid.lo = bounds.center() - 0.5 * size;
    r.grid.hi = r.grid.lo + size;
    const double h = r.cellEdge;
    const Vec3 lo = r.grid.lo;
    const int nx = r.cells[0], ny = r.cells[1];

    r.inside = tbb::parallel_reduce(
        tbb::blocked_range<int>(0, r.cells[2]), uint64_t(0),
        [&](const tbb::blocked_range<int>& slabs, uint64_t inside) {
            for (int k = slabs.begin(); k != slabs.end(); ++k)
                for (int j = 0; j < ny; ++j)
                    for (int i = 0; i < nx; ++i) {
                        const Vec3 p(lo.x() + (i + 0.5) * h, lo.y() + (j + 0.5) * h, lo.z() + (k + 0.5) * h);
                        if (field.value(p) > 0)
                            ++inside;
                    }
            return inside;
        },
        [](uint64_t a, uint64_t b) { return a + b; });
    r.evaluations = uint64_t(nx) * uint64_t(ny) * uint64_t(r.cells[2]);
    r.volume = double(r.inside) * h * h * h;
    r.seconds = secondsSince(start);
    return r;
}

} // namespace mv
