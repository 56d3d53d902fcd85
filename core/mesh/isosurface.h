#pragma once
#include "field/field.h"
#include "mesh/sample_grid.h"
#include "mesh/triangle_mesh.h"

#include <cstdint>

namespace mv {

struct IsosurfaceOptions {
    SampleGridOptions grid; // resolution (default 128 cells along the longest axis) or cell edge, memory budget
    bool normals = false;   // fill TriangleMesh::normals with -grad F / |grad F| at the points
    // Evaluate F only in blocks of kBandBlock^3 cells that the tight inclusion (Sect. 3.2) cannot certify inside
    // or outside; the other samples get a value of the right sign. The surface only crosses grid edges in such
    // blocks, so the triangles are the same as with vtkSampleFunction over the whole grid.
    bool narrowBand = false;
};

constexpr int kBandBlock = 4; // cells along a narrow band block's edge

struct Isosurface {
    TriangleMesh mesh;
    SampleGrid grid;
    uint64_t evaluations = 0;  // field evaluations (one per sample evaluated, plus one per point for normals)
    double sampleSeconds = 0;  // vtkSampleFunction, or the narrow band's classification and evaluation
    double contourSeconds = 0; // vtkFlyingEdges3D and the copy into the mesh
    double normalSeconds = 0;
};

// The surface {F = 0}: F sampled on the grid with vtkSampleFunction, triangulated with vtkFlyingEdges3D. The
// mesh is closed (see SampleGrid) and its triangles face outwards. Every sample and every point depends only on
// the field and the grid, and Flying Edges orders its output by grid rows, so the mesh is identical for any
// thread count. Throws as sampleGrid does.
Isosurface extractIsosurface(const Field& field, const IsosurfaceOptions& options);

} // namespace mv
