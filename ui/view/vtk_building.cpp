#include "ui/view/vtk_building.h"

#include <vtkRenderer.h>

#include <vtkActor.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>

namespace mv::ui {

vtkSmartPointer<vtkActor> makeActor(vtkPolyData* data)
{
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    if (data)
        mapper->SetInputData(data);
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    return actor;
}

void setColour(vtkActor* actor, const Rgb& c)
{
    actor->GetProperty()->SetColor(c[0], c[1], c[2]);
}

void setPolyInput(vtkActor* actor, vtkPolyData* data)
{
    static_cast<vtkPolyDataMapper*>(actor->GetMapper())->SetInputData(data);
}

void setPolyInputColoured(vtkActor* actor, vtkPolyData* data)
{
    auto* mapper = static_cast<vtkPolyDataMapper*>(actor->GetMapper());
    mapper->SetInputData(data);
    mapper->SetScalarModeToUsePointFieldData();
    mapper->SelectColorArray("colour");
    mapper->SetColorModeToDirectScalars();
    mapper->ScalarVisibilityOn();
}

vtkSmartPointer<vtkUnsignedCharArray> colourArray(const char* name)
{
    auto a = vtkSmartPointer<vtkUnsignedCharArray>::New();
    a->SetName(name);
    a->SetNumberOfComponents(3);
    return a;
}

void pushColour(vtkUnsignedCharArray* a, const Rgb& c)
{
    const unsigned char v[3] = {static_cast<unsigned char>(std::lround(c[0] * 255)),
                                static_cast<unsigned char>(std::lround(c[1] * 255)),
                                static_cast<unsigned char>(std::lround(c[2] * 255))};
    a->InsertNextTypedTuple(v);
}

double worldPerPixel(vtkRenderer* renderer, const Vec3& at)
{
    renderer->SetWorldPoint(at.x(), at.y(), at.z(), 1.0);
    renderer->WorldToDisplay();
    const double* d = renderer->GetDisplayPoint();
    const double dx = d[0], dy = d[1], dz = d[2];
    renderer->SetDisplayPoint(dx + 1.0, dy, dz);
    renderer->DisplayToWorld();
    const double* p = renderer->GetWorldPoint();
    const Vec3 next = Vec3(p[0], p[1], p[2]) / (p[3] != 0 ? p[3] : 1.0);
    return (next - at).norm();
}

} // namespace mv::ui
