#include "mesh/extraction_error.h"

#include "mesh/mass_properties.h"

#include <Eigen/Geometry>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace mv {

ExtractionError leadingExtractionError(const Field& field, const TriangleMesh& mesh)
{
    const size_t n = mesh.pointCount();
    std::vector<Vec3> normal(n);
    std::vector<double> offset(n); // F / |grad F|: how far inside the liquid the point lies
    tbb::parallel_for(tbb::blocked_range<size_t>(0, n), [&](const tbb::blocked_range<size_t>& range) {
        for (size_t i = range.begin(); i != range.end(); ++i) {
            const Vec3 p(mesh.points[3 * i], mesh.points[3 * i + 1], mesh.points[3 * i + 2]);
            const FieldSample s = field.sample(p);
            const double g = s.gradient.norm();
            normal[i] = g > 0 ? Vec3(-s.gradient / g) : Vec3::Zero();
            offset[i] = g > 0 ? s.value / g : 0.0;
        }
    });

    ExtractionError e;
    for (size_t t = 0; t < mesh.triangleCount(); ++t) {
        const uint32_t* c = &mesh.triangles[3 * t];
        Vec3 p[3];
        for (int k = 0; k < 3; ++k)
            p[k] = Vec3(mesh.points[3 * c[k]], mesh.points[3 * c[k] + 1], mesh.points[3 * c[k] + 2]);
        const double area = 0.5 * (p[1] - p[0]).cross(p[2] - p[0]).norm();
        double bending = 0; // sum over the edges of II(e, e)
        double inside = 0, insideAbs = 0;
        for (int k = 0; k < 3; ++k) {
            const int a = k, b = (k + 1) % 3;
            bending += (normal[c[b]] - normal[c[a]]).dot(p[b] - p[a]);
            inside += offset[c[k]] / 3;
            insideAbs += std::abs(offset[c[k]]) / 3;
        }
        const double chordHeight = -bending / 24;
        e.area += area;
        e.chord += area * chordHeight;
        e.corner -= area * inside;
        e.chordMagnitude += area * std::abs(chordHeight);
        e.cornerMagnitude += area * insideAbs;
    }
    e.signedEstimate = e.chord + e.corner;
    return e;
}

ExtractionError extractionError(const Field& field, const Isosurface& surface, double meshVolume)
{
    ExtractionError e = leadingExtractionError(field, surface.mesh);
    e.correctedVolume = meshVolume - e.signedEstimate;

    IsosurfaceOptions coarseOptions;
    coarseOptions.grid.cellEdge = 2 * surface.grid.cellEdge;
    coarseOptions.grid.memoryBudget = UINT64_MAX; // an eighth of the fine grid, which passed the budget
    const Isosurface coarse = extractIsosurface(field, coarseOptions);
    const ExtractionError c = leadingExtractionError(field, coarse.mesh);
    const double coarseCorrected = massProperties(coarse.mesh).volume - c.signedEstimate;

    e.residual = std::abs(e.correctedVolume - coarseCorrected);
    e.expected = std::abs(e.signedEstimate) + e.residual;
    return e;
}

} // namespace mv
