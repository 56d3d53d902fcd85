#pragma once
#include "field/field.h"
#include "graph/metaball_graph.h"

#include <cstdint>
#include <vector>

namespace mv {

// The mesh's separate surfaces set against the metaball graph's components (Sect. 4.1). A component may hold
// several isolated surfaces (Fig. 4: influence spheres that overlap, a field that stays below T0 between them);
// it is still adjusted as a whole. A component may also hold none, when its balls are too weak to pass T0.
struct SurfaceComponents {
    size_t graphComponents = 0;                 // blocks of connectedComponents(buildMetaballGraph(balls))
    size_t surfaces = 0;                        // connected components of the mesh
    std::vector<uint32_t> surfacesPerComponent; // per graph component, in connectedComponents' order
    std::vector<uint32_t> surfaceComponent;     // per surface: the graph component it lies in
    std::vector<uint32_t> severalSurfaces;      // graph components with two surfaces or more (Fig. 4)
    std::vector<uint32_t> noSurface;            // graph components with no surface
};

// surfacePoint[s] is a point of surface s (a mesh corner); it lies where F = 0 > -T0, so inside some
// ball's influence sphere, and every ball whose sphere holds that point is in the same graph component.
// Each surface goes to the component of the ball whose centre is nearest to one of its points, in units of R.
SurfaceComponents matchSurfacesToGraph(const Field& field, const Partition& components,
                                       const std::vector<Vec3>& surfacePoint);

} // namespace mv
