#include "mesh/surface_components.h"

#include "error.h"

#include <string>

namespace mv {

SurfaceComponents matchSurfacesToGraph(const Field& field, const Partition& components,
                                       const std::vector<Vec3>& surfacePoint)
{
    SurfaceComponents r;
    r.graphComponents = components.size();
    r.surfaces = surfacePoint.size();
    r.surfacesPerComponent.assign(components.size(), 0);
    const std::vector<uint32_t> blockOf = blockIndex(components, field.balls().size());
    const BallArrays& balls = field.arrays();
    for (size_t s = 0; s < surfacePoint.size(); ++s) {
        const Vec3& p = surfacePoint[s];
        uint32_t block = UINT32_MAX;
        // The nearest centre in units of R decides; any ball whose sphere holds p gives the same block.
        double best = 1;
        for (uint32_t i : field.index().candidatesAt(p)) {
            const double u = ((p.x() - balls.x[i]) * (p.x() - balls.x[i]) + (p.y() - balls.y[i]) * (p.y() - balls.y[i]) +
                              (p.z() - balls.z[i]) * (p.z() - balls.z[i])) *
                             balls.invRadiusSq[i];
            if (u < best) {
                best = u;
                block = blockOf[i];
            }
        }
        if (block == UINT32_MAX)
            throw Error("surface " + std::to_string(s) + " lies outside every influence sphere");
        r.surfaceComponent.push_back(block);
        ++r.surfacesPerComponent[block];
    }
    for (uint32_t b = 0; b < r.surfacesPerComponent.size(); ++b) {
        if (r.surfacesPerComponent[b] >= 2)
            r.severalSurfaces.push_back(b);
        if (r.surfacesPerComponent[b] == 0)
            r.noSurface.push_back(b);
    }
    return r;
}

} // namespace mv
