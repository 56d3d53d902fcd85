#include "mesh/sample_grid.h"

#include "error.h"

#include <cmath>
#include <string>

namespace mv {

Box SampleGrid::box() const
{
    const Vec3 size(cells[0] * cellEdge, cells[1] * cellEdge, cells[2] * cellEdge);
    return Box{origin, origin + size};
}

uint64_t predictedMemory(const SampleGrid& grid)
{
    const double samples = double(grid.cells[0] + 1) * double(grid.cells[1] + 1) * double(grid.cells[2] + 1);
    // A surface crosses about (cells)^(2/3) * 6 cells of a filled box; each gives two triangles of 12 bytes
    // and a point of 12 bytes, times two for VTK's copy and ours.
    const double surfaceCells = 6.0 * std::pow(samples, 2.0 / 3.0);
    return uint64_t(samples * 10.0 + surfaceCells * 2.0 * 36.0 * 2.0);
}

SampleGrid sampleGrid(const Box& bounds, const SampleGridOptions& options)
{
    SampleGrid grid;
    const Vec3 extent = bounds.empty() ? Vec3::Zero() : bounds.size();
    const double longest = extent.maxCoeff();
    if (options.cellEdge > 0) {
        if (!std::isfinite(options.cellEdge))
            throw InputError("isosurface: cell edge " + std::to_string(options.cellEdge) + " must be finite");
        grid.cellEdge = options.cellEdge;
    } else {
        if (options.resolution < 4)
            throw InputError("isosurface: resolution " + std::to_string(options.resolution) +
                             " must be at least 4 (one pad cell on each side, two across the liquid)");
        grid.cellEdge = longest > 0 ? longest / double(options.resolution - 2) : 1.0;
    }
    for (int a = 0; a < 3; ++a) {
        // The small slack keeps an exact multiple from gaining a cell through rounding.
        const double across = std::ceil(extent[a] / grid.cellEdge * (1 - 1e-12));
        const double cells = std::max(across, 2.0) + 2.0;
        if (cells > 1e6)
            throw BudgetRefused("isosurface: a cell edge of " + std::to_string(grid.cellEdge) + " makes " +
                                std::to_string(cells) + " cells along one axis");
        grid.cells[a] = int(cells);
    }
    const Vec3 size(grid.cells[0] * grid.cellEdge, grid.cells[1] * grid.cellEdge, grid.cells[2] * grid.cellEdge);
    const Vec3 centre = bounds.empty() ? Vec3::Zero() : bounds.center();
    grid.origin = centre - 0.5 * size;
    const uint64_t bytes = predictedMemory(grid);
    if (bytes > options.memoryBudget)
        throw BudgetRefused("isosurface: a grid of " + std::to_string(grid.cells[0]) + " x " +
                            std::to_string(grid.cells[1]) + " x " + std::to_string(grid.cells[2]) +
                            " cells needs about " + std::to_string(bytes / 1000000) + " MB, past the budget of " +
                            std::to_string(options.memoryBudget / 1000000) + " MB; use a smaller resolution");
    return grid;
}

} // namespace mv
