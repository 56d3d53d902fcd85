#pragma once
#include "field/field.h"

#include <cstdint>

namespace mv {

// Default ceiling on the field evaluations of one uniform sampling (about a minute on 2 cores).
constexpr uint64_t kDefaultSampleBudget = 2'000'000'000;

struct UniformSamplingOptions {
    int resolution = 128; // cells along the longest axis of the influence bounds (used when cellEdge <= 0)
    double cellEdge = 0;  // > 0: the cells' edge in scene units
    uint64_t sampleBudget = kDefaultSampleBudget; // evaluations; a larger job is refused up front
};

struct UniformSamplingResult {
    double volume = 0;        // inside * cellEdge^3
    uint64_t inside = 0;      // cell centres with F > 0
    uint64_t evaluations = 0; // one per cell centre
    double cellEdge = 0;      // scene units
    int cells[3] = {0, 0, 0}; // along x, y, z
    Box grid;                 // the sampled cells' union (it holds the influence bounds)
    double seconds = 0;
};

// The baseline the subdivision is measured against: the volume of {F > 0} as the number of cell centres
// with F > 0 times the cell volume, on a grid of cubic cells over the influence bounds. Its error is of the
// order of surface area * cellEdge, with no bound on either side. Parallel over z slabs with TBB; the counts
// are integers, so the result does not depend on the thread count. Throws BudgetRefused up front when the
// grid would pass options.sampleBudget.
UniformSamplingResult uniformSamplingVolume(const Field& field, const UniformSamplingOptions& options);

} // namespace mv
