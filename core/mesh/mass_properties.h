#pragma once
#include "mesh/triangle_mesh.h"

namespace mv {

struct MassProperties {
    double volume = 0; // vtkMassProperties' volume (it is unsigned: orientation does not matter to it)
    double area = 0;   // surface area
};

// vtkMassProperties on the mesh; zeros for an empty mesh. Its volume is meaningful on a closed mesh only.
MassProperties massProperties(const TriangleMesh& mesh);

} // namespace mv
