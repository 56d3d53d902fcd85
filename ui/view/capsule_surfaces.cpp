#include "ui/view/capsule_surfaces.h"

#include "ui/view/element_surfaces.h"

#include <Eigen/Geometry>
#include <vtkAppendPolyData.h>
#include <vtkCapsuleSource.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>
#include <numbers>

namespace mv::ui {

namespace {

// The rotation taking the unit vector from to the unit vector u, as an angle about an axis (from x u):
// VTK's RotateWXYZ.
void turnOnto(vtkTransform* t, const Vec3& from, const Vec3& u)
{
    const Vec3 axis = from.cross(u);
    const double angle = std::atan2(axis.norm(), from.dot(u)) * 180 / std::numbers::pi;
    if (axis.norm() > 1e-12)
        t->RotateWXYZ(angle, axis.x(), axis.y(), axis.z());
    else if (from.dot(u) < 0) { // u is -from: a half turn about any perpendicular
        const Vec3 other = std::fabs(from.x()) < 0.5 ? Vec3::UnitX() : Vec3::UnitY();
        const Vec3 perpendicular = from.cross(other).normalized();
        t->RotateWXYZ(180, perpendicular.x(), perpendicular.y(), perpendicular.z());
    }
}

// The source's cylinder axis: its longest extent. VTK's releases differ on which axis that is.
Vec3 sourceAxis(vtkCapsuleSource* source)
{
    source->Update();
    double b[6];
    source->GetOutput()->GetBounds(b);
    int longest = 0;
    for (int a = 1; a < 3; ++a)
        if (b[2 * a + 1] - b[2 * a] > b[2 * longest + 1] - b[2 * longest])
            longest = a;
    return Vec3::Unit(longest);
}

vtkSmartPointer<vtkPolyData> oneCapsule(const Ball& b, const Rgb& colour, int resolution)
{
    vtkNew<vtkCapsuleSource> source;
    source->SetRadius(b.radius);
    source->SetCylinderLength(2 * b.axis.norm());
    source->SetThetaResolution(resolution);
    source->SetPhiResolution(resolution);
    vtkNew<vtkTransform> t;
    t->Translate(b.center.x(), b.center.y(), b.center.z());
    turnOnto(t, sourceAxis(source), b.axis.normalized());
    vtkNew<vtkTransformPolyDataFilter> moved;
    moved->SetTransform(t);
    moved->SetInputConnection(source->GetOutputPort());
    moved->Update();
    vtkSmartPointer<vtkPolyData> out = moved->GetOutput();
    auto colours = colourArray("colour");
    for (vtkIdType p = 0; p < out->GetNumberOfPoints(); ++p)
        pushColour(colours, colour);
    out->GetPointData()->AddArray(colours);
    return out;
}

} // namespace

vtkSmartPointer<vtkPolyData> capsuleSurfaces(const std::vector<Ball>& balls, const std::vector<Rgb>& colours,
                                             int resolution)
{
    vtkNew<vtkAppendPolyData> all;
    for (size_t i = 0; i < balls.size(); ++i)
        if (regionDrawing(balls[i]) == RegionDrawing::Capsule)
            all->AddInputData(oneCapsule(balls[i], colours[i], resolution));
    if (all->GetNumberOfInputConnections(0) == 0)
        return vtkSmartPointer<vtkPolyData>::New();
    all->Update();
    return all->GetOutput();
}

} // namespace mv::ui
