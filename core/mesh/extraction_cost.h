#pragma once
#include "field/field.h"
#include "mesh/sample_grid.h"

#include <string>

namespace mv {

// Kernel terms an extraction on this grid sums, predicted before it runs: the samples times the mean number
// of balls near a sample, counted on a probe lattice of at most 17^3 of them (a few milliseconds). Without
// the narrow band every sample is evaluated; with it the prediction is an upper bound.
double predictExtractionTerms(const Field& field, const SampleGrid& grid);

// Mesh files store single-precision points, so a grid whose coordinates or cells a float cannot hold would
// give a mesh of infinite, zero or merged points. Throws InputError saying how to scale the scene when so.
void checkFloatRange(const SampleGrid& grid, const std::string& scenePath);

} // namespace mv
