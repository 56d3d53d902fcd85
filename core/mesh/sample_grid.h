#pragma once
#include "field/box.h"

#include <cstdint>

namespace mv {

// Default ceiling on the memory of one extraction: the sampled field and Flying Edges' work arrays.
constexpr uint64_t kDefaultMeshMemoryBudget = 2'000'000'000; // bytes

struct SampleGridOptions {
    int resolution = 128; // cells along the grid's longest axis, the two pad cells included (when cellEdge <= 0); >= 4
    double cellEdge = 0;  // > 0: the cells' edge in scene units instead
    uint64_t memoryBudget = kDefaultMeshMemoryBudget; // bytes; a larger grid is refused up front
};

// The lattice an isosurface is sampled on: cubic cells over the influence bounds plus at least one cell on
// every side. Outside the influence spheres F = -T0 < 0, so the outermost samples are outside the liquid and
// the surface Flying Edges draws through them is always closed.
struct SampleGrid {
    Vec3 origin = Vec3::Zero(); // the first sample (scene units)
    double cellEdge = 0;        // scene units
    int cells[3] = {0, 0, 0};   // along x, y, z; samples = cells + 1

    uint64_t samples() const { return uint64_t(cells[0] + 1) * uint64_t(cells[1] + 1) * uint64_t(cells[2] + 1); }
    Box box() const;
};

// Bytes an extraction on the grid needs, about: the sampled values (8 per sample), Flying Edges' edge cases and
// per-row metadata, and the triangles of a surface of that many cells.
uint64_t predictedMemory(const SampleGrid& grid);

// The grid for these bounds (the field's influence bounds). Throws InputError for a resolution below 4 or a
// cell edge that is not positive and finite, and BudgetRefused when predictedMemory passes the budget.
SampleGrid sampleGrid(const Box& bounds, const SampleGridOptions& options);

} // namespace mv
