#pragma once
#include "field/field.h"
#include "mesh/sample_grid.h"
#include "mesh/triangle_mesh.h"

#include <cstdint>

namespace mv {

struct IsosurfaceOptions {
    SampleGridOptions grid; // resolution (default 128 cells along the longest axis) or cell edge, memory budget
    bool normals = false;   // fill TriangleMesh::normals with -grad F / |grad F| at the points
};

struct Isosurface {
    TriangleMesh mesh;
    SampleGrid grid;
    uint64_t evaluations = 0; // field evaluations (one per sample, plus one per point for normals)
    double sampleSeconds = 0;  // vtkSampleFunction
    double contourSeconds = 0; // vtkFlyingEdges3D and the copy into the mesh
    double normalSeconds = 0;
};

// The surface {F = 0}: F sampled on the grid with vtkSampleFunction, triangulated with vtkFlyingEdges3D. The
// mesh is closed (see SampleGrid) and its triangles face outwards. Every sample and every point depends only on
// the field and the grid, and Flying Edges orders its output by grid rows, so the mesh is identical for any
// thread count. Throws as sampleGrid does.
Isosurface extractIsosurface(const Field& field, const IsosurfaceOptions& options);

} // namespace mv
