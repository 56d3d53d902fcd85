#include "mesh/internal/vtk_conversion.h"

#include "error.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <string>

namespace mv {

TriangleMesh toTriangleMesh(vtkPolyData* polyData)
{
    TriangleMesh mesh;
    vtkPoints* points = polyData->GetPoints();
    const vtkIdType n = points ? points->GetNumberOfPoints() : 0;
    mesh.points.resize(3 * size_t(n));
    for (vtkIdType i = 0; i < n; ++i) {
        double p[3];
        points->GetPoint(i, p);
        for (int a = 0; a < 3; ++a)
            mesh.points[3 * size_t(i) + a] = float(p[a]);
    }
    vtkCellArray* polys = polyData->GetPolys();
    if (polyData->GetNumberOfVerts() + polyData->GetNumberOfLines() + polyData->GetNumberOfStrips() > 0)
        throw IoError("mesh: the polydata holds vertices, lines or strips, not only triangles");
    if (polys) {
        mesh.triangles.reserve(3 * size_t(polys->GetNumberOfCells()));
        auto it = vtk::TakeSmartPointer(polys->NewIterator());
        for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell()) {
            vtkIdType size = 0;
            const vtkIdType* ids = nullptr;
            it->GetCurrentCell(size, ids);
            if (size != 3)
                throw IoError("mesh: polygon " + std::to_string(it->GetCurrentCellId()) + " has " +
                              std::to_string(size) + " corners, not 3");
            for (int k = 0; k < 3; ++k)
                mesh.triangles.push_back(uint32_t(ids[k]));
        }
    }
    return mesh;
}

vtkSmartPointer<vtkPolyData> toPolyData(const TriangleMesh& mesh)
{
    auto poly = vtkSmartPointer<vtkPolyData>::New();
    vtkNew<vtkPoints> points;
    points->SetDataTypeToFloat();
    points->SetNumberOfPoints(vtkIdType(mesh.pointCount()));
    for (size_t i = 0; i < mesh.pointCount(); ++i)
        points->SetPoint(vtkIdType(i), mesh.points[3 * i], mesh.points[3 * i + 1], mesh.points[3 * i + 2]);
    poly->SetPoints(points);

    vtkNew<vtkIdTypeArray> offsets;
    vtkNew<vtkIdTypeArray> connectivity;
    offsets->SetNumberOfValues(vtkIdType(mesh.triangleCount()) + 1);
    connectivity->SetNumberOfValues(vtkIdType(mesh.triangles.size()));
    for (size_t t = 0; t <= mesh.triangleCount(); ++t)
        offsets->SetValue(vtkIdType(t), 3 * vtkIdType(t));
    for (size_t k = 0; k < mesh.triangles.size(); ++k)
        connectivity->SetValue(vtkIdType(k), vtkIdType(mesh.triangles[k]));
    vtkNew<vtkCellArray> polys;
    polys->SetData(offsets, connectivity);
    poly->SetPolys(polys);

    if (mesh.hasNormals()) {
        vtkNew<vtkFloatArray> normals;
        normals->SetName("Normals");
        normals->SetNumberOfComponents(3);
        normals->SetNumberOfTuples(vtkIdType(mesh.pointCount()));
        for (size_t i = 0; i < mesh.pointCount(); ++i)
            normals->SetTypedTuple(vtkIdType(i), &mesh.normals[3 * i]);
        poly->GetPointData()->SetNormals(normals);
    }
    return poly;
}

} // namespace mv
