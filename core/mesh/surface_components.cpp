#include "mesh/surface_components.h"

#include "error.h"

#include <cmath>
#include <string>

namespace mv {

SurfaceComponents matchSurfacesToGraph(const Field& field, const Partition& sets, const std::vector<Vec3>& surfacePoint)
{
    SurfaceComponents r;
    r.sets = sets.size();
    r.surfaces = surfacePoint.size();
    r.surfacesPerSet.assign(sets.size(), 0);
    const std::vector<uint32_t> setOf = setIndex(sets, field.balls().size());
    const BallArrays& balls = field.arrays();
    for (size_t s = 0; s < surfacePoint.size(); ++s) {
        const Vec3& p = surfacePoint[s];
        // The nearest skeleton (centre or capsule segment) in units of R decides; any ball whose sphere holds p gives
        // the same set. A surface point stored in single precision can fall just outside the sphere it lies on (a
        // surface at the spheres themselves, as when T0 is tiny), so the nearest centre counts even when it is past R;
        // a point whose grid bin lists no ball is matched against every ball.
        const auto units = [&](uint32_t i) {
            const double d[3] = {p.x() - balls.x[i], p.y() - balls.y[i], p.z() - balls.z[i]};
            if (balls.elements) {
                double e[3];
                const double units =
                    elementOffset(balls.frame.data() + 9 * size_t(i), balls.half.data() + 3 * size_t(i), d, e) *
                    balls.invRadiusSq[i];
                return balls.density[i] < 0 ? INFINITY : units; // a carver holds no liquid
            }
            if (!balls.capsules)
                return (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) * balls.invRadiusSq[i];
            const double a[3] = {balls.ax[i], balls.ay[i], balls.az[i]};
            return pointSegmentSq(d, a, balls.invAxisSq[i]) * balls.invRadiusSq[i];
        };
        uint32_t set = UINT32_MAX;
        double best = INFINITY;
        const auto consider = [&](uint32_t i) {
            if (const double u = units(i); u < best) {
                best = u;
                set = setOf[i];
            }
        };
        const std::vector<uint32_t>& near = field.index().candidatesAt(p);
        for (uint32_t i : near)
            consider(i);
        if (near.empty())
            for (uint32_t i = 0; i < field.balls().size(); ++i)
                consider(i);
        if (set == UINT32_MAX)
            throw Error("surface " + std::to_string(s) + " was found in a scene without balls");
        r.surfaceSet.push_back(set);
        ++r.surfacesPerSet[set];
    }
    for (uint32_t b = 0; b < r.surfacesPerSet.size(); ++b) {
        if (r.surfacesPerSet[b] >= 2)
            r.severalSurfaces.push_back(b);
        if (r.surfacesPerSet[b] == 0)
            r.noSurface.push_back(b);
    }
    return r;
}

} // namespace mv
