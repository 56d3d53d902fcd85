#pragma once
#include "field/field.h"
#include "graph/metaball_graph.h"

#include <cstdint>
#include <vector>

namespace mv {

// The mesh's separate surfaces matched to the sets, the metaball graph's connected components (Sect. 4.1). A
// set may hold several isolated surfaces (Fig. 4: influence spheres that overlap, a field that stays below T0
// between them); it is still adjusted as a whole. A set may also hold none, when its balls are too weak to
// pass T0.
struct SurfaceComponents {
    size_t sets = 0;                       // connectedComponents(buildMetaballGraph(balls)).size()
    size_t surfaces = 0;                   // connected components of the mesh
    std::vector<uint32_t> surfacesPerSet;  // per set, in connectedComponents' order
    std::vector<uint32_t> surfaceSet;      // per surface: the set it lies in
    std::vector<uint32_t> severalSurfaces; // sets with two surfaces or more (Fig. 4)
    std::vector<uint32_t> noSurface;       // sets with no surface
};

// surfacePoint[s] is a point of surface s (a mesh corner); it lies where F = 0 > -T0, so inside some
// ball's influence sphere, and every ball whose sphere holds that point is in the same set.
// Each surface goes to the set of the ball whose centre is nearest to one of its points, in units of R.
SurfaceComponents matchSurfacesToGraph(const Field& field, const Partition& sets,
                                       const std::vector<Vec3>& surfacePoint);

} // namespace mv
