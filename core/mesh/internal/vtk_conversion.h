#pragma once
// For the code that already speaks VTK: core/mesh/*.cpp and the window's 3D view (ui/view/). Never included by
// a public header of the mesh module, whose users see TriangleMesh only.
#include "mesh/triangle_mesh.h"

#include <vtkSmartPointer.h>

class vtkPolyData;

namespace mv {

// The triangles of a polydata (its polys; anything but triangles is refused with IoError). Points are copied as
// float, the precision VTK's contour filters produce.
TriangleMesh toTriangleMesh(vtkPolyData* polyData);

// The mesh as polydata, with its normals as point normals when it has them.
vtkSmartPointer<vtkPolyData> toPolyData(const TriangleMesh& mesh);

} // namespace mv
