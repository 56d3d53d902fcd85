#include "mesh/frame_cross_check.h"

#include "graph/metaball_graph.h"
#include "mesh/cgal_mesh_check.h"
#include "mesh/mass_properties.h"
#include "wall_clock.h"

#include <chrono>
#include <cmath>

namespace mv {

SubdivisionVolume subdivisionVolumeOf(const VolumeResult& result, double estimatedError)
{
    return SubdivisionVolume{result.volume, result.lower, result.upper, estimatedError};
}

FrameCrossCheck crossCheckSurface(const Field& field, const Isosurface& surface, const SubdivisionVolume& subdivision)
{
    const auto start = Clock::now();
    const TriangleMesh& mesh = surface.mesh;
    FrameCrossCheck c;
    c.subdivision = subdivision;
    c.points = mesh.pointCount();
    c.triangles = mesh.triangleCount();
    c.cellEdge = surface.grid.cellEdge;
    c.extractionSeconds = surface.sampleSeconds + surface.contourSeconds + surface.normalSeconds;

    const CgalMeshCheck cgal = cgalMeshCheck(mesh);
    c.closed = cgal.closed;
    c.rejectedTriangles = cgal.rejectedTriangles;
    c.borderEdges = cgal.borderEdges;
    c.volumeCgal = cgal.volume;

    const MassProperties mass = massProperties(mesh);
    c.volumeVtk = mass.volume;
    c.area = mass.area;
    c.extraction = extractionError(field, surface, c.volumeCgal.value_or(c.volumeVtk));

    std::vector<Vec3> surfacePoint(cgal.components, Vec3::Zero());
    std::vector<bool> seen(cgal.components, false);
    for (size_t t = 0; t < mesh.triangleCount(); ++t) {
        const uint32_t s = cgal.triangleComponent[t];
        if (s == CgalMeshCheck::kRejected || seen[s])
            continue;
        seen[s] = true;
        const float* p = &mesh.points[3 * mesh.triangles[3 * t]];
        surfacePoint[s] = Vec3(p[0], p[1], p[2]);
    }
    c.components = matchSurfacesToGraph(field, connectedComponents(field.balls()), surfacePoint);

    c.allowedDifference = c.extraction.expected + subdivision.error;
    if (c.volumeCgal) {
        const double v = *c.volumeCgal;
        const double diff = std::abs(v - subdivision.volume);
        c.relativeDifference =
            subdivision.volume != 0 ? diff / std::abs(subdivision.volume) : (v == 0 ? 0.0 : INFINITY);
        c.libraryDifference = v != 0 ? std::abs(v - c.volumeVtk) / std::abs(v) : std::abs(c.volumeVtk);
        c.withinExpectedError = diff <= c.allowedDifference;
    }
    c.checkSeconds = secondsSince(start);
    return c;
}

} // namespace mv
