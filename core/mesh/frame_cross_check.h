#pragma once
#include "field/field.h"
#include "mesh/extraction_error.h"
#include "mesh/isosurface.h"
#include "mesh/surface_components.h"
#include "volume/octree_volume.h"

#include <optional>

namespace mv {

// The subdivision volume as the caller measured it (metavol mesh, or a frame of the animation).
struct SubdivisionVolume {
    double volume = 0; // the estimate
    double lower = 0;  // the enclosure: lower <= V <= upper
    double upper = 0;
    double error = 0; // estimated absolute error of volume (error control's estimate; 0 if unknown)
};

// One frame's cross-check: the subdivision's volume against two measures of the extracted surface.
struct FrameCrossCheck {
    SubdivisionVolume subdivision;
    size_t points = 0;
    size_t triangles = 0;
    bool closed = false; // CGAL::is_closed and every triangle accepted
    size_t rejectedTriangles = 0;
    size_t borderEdges = 0;
    SurfaceComponents components;
    double volumeVtk = 0;             // vtkMassProperties (meaningless when not closed)
    std::optional<double> volumeCgal; // PMP::volume; empty when not closed: never measured then
    double area = 0;                  // vtkMassProperties' surface area
    ExtractionError extraction;       // the error model at this cell edge (its corrected volume too)
    double cellEdge = 0;
    // |volumeCgal - subdivision.volume| / subdivision.volume (0 when both are 0); empty when not closed.
    std::optional<double> relativeDifference;
    // |volumeCgal - volumeVtk| / volumeCgal: two libraries, one mesh; empty when not closed.
    std::optional<double> libraryDifference;
    // The difference the models allow: extraction.expected + subdivision.error.
    double allowedDifference = 0;
    bool withinExpectedError = false; // closed and |volumeCgal - subdivision.volume| <= allowedDifference
    double extractionSeconds = 0;     // sampling and contouring
    double checkSeconds = 0;          // CGAL, vtkMassProperties, the error model and the components
};

// Checks an extracted surface against the subdivision volume of the same field.
FrameCrossCheck crossCheckSurface(const Field& field, const Isosurface& surface, const SubdivisionVolume& subdivision);

// The subdivision volume of a VolumeResult, with an estimated error.
SubdivisionVolume subdivisionVolumeOf(const VolumeResult& result, double estimatedError);

} // namespace mv
