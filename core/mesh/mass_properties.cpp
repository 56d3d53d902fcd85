#include "mesh/mass_properties.h"

#include "mesh/internal/vtk_conversion.h"

#include <vtkMassProperties.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

namespace mv {

MassProperties massProperties(const TriangleMesh& mesh)
{
    MassProperties m;
    if (mesh.triangleCount() == 0)
        return m;
    vtkNew<vtkMassProperties> mass;
    mass->SetInputData(toPolyData(mesh));
    mass->Update();
    m.volume = mass->GetVolume();
    m.area = mass->GetSurfaceArea();
    return m;
}

} // namespace mv
