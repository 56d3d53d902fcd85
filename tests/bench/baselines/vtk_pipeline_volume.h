#pragma once
#include "field/field.h"

#include <cstdint>

namespace mv {

struct VtkPipelineVolume {
    double volume = 0;        // vtkMassProperties' volume of the Flying Edges surface
    double seconds = 0;       // the whole pipeline: sampling, contouring, measuring
    uint64_t evaluations = 0; // one per sample
    uint64_t triangles = 0;
    double cellEdge = 0; // scene units
};

// The volume the plain VTK pipeline gives, a baseline for the subdivision (metavol_volume_bench):
// vtkSampleFunction of -F on the grid of sampleGrid(resolution) (resolution cells along the longest axis, a pad
// cell on each side), vtkFlyingEdges3D at 0, vtkMassProperties. Its error is that of the extraction, of the
// order of area * cellEdge^2 / (radius of curvature). Throws as sampleGrid does.
VtkPipelineVolume vtkPipelineVolume(const Field& field, int resolution);

} // namespace mv
