#include "ui/view/element_surfaces.h"

#include <Eigen/Geometry>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSphereSource.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>
#include <numbers>

namespace mv::ui {

namespace {

// How a unit sphere's vertex u lands on an element's region boundary: at R u + sign(u) h, or for an
// ellipsoid R size u, in the element's frame (rotation, centre).
struct RegionMap {
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    Vec3 centre = Vec3::Zero();
    Vec3 half = Vec3::Zero();
    Vec3 stretch = Vec3::Ones();
    double radius = 1.0;

    Vec3 point(const Vec3& u) const
    {
        // A vertex on a great circle through the poles has a component of 1e-16, not 0: it belongs in the
        // middle of its flat side (as the pole does), not at one of the side's edges.
        constexpr double kOnCircle = 1e-9;
        Vec3 local = radius * stretch.cwiseProduct(u);
        for (int k = 0; k < 3; ++k)
            local[k] += u[k] > kOnCircle ? half[k] : (u[k] < -kOnCircle ? -half[k] : 0.0);
        return centre + rotation * local;
    }
    // The sphere's normal at u is the rounded box's at the moved vertex; scaling takes the inverse transpose.
    Vec3 normal(const Vec3& u) const { return rotation * u.cwiseQuotient(stretch).normalized(); }
};

RegionMap regionMap(const Ball& b)
{
    RegionMap m;
    m.centre = b.center;
    m.radius = b.radius;
    switch (b.type()) {
    case Shape::Ball: break;
    case Shape::Capsule:
        m.rotation = Eigen::Quaterniond::FromTwoVectors(Vec3::UnitX(), b.axis).toRotationMatrix();
        m.half = Vec3(b.axis.norm(), 0, 0);
        break;
    case Shape::Plane:
        m.rotation = b.rotation.toRotationMatrix();
        m.half = Vec3(b.size.x(), b.size.y(), 0);
        break;
    case Shape::Cube:
        m.rotation = b.rotation.toRotationMatrix();
        m.half = b.size;
        break;
    case Shape::Ellipsoid:
        m.rotation = b.rotation.toRotationMatrix();
        m.stretch = b.size;
        break;
    }
    return m;
}

} // namespace

RegionDrawing regionDrawing(const Ball& ball)
{
    if (ball.isNegative())
        return RegionDrawing::Negative;
    switch (ball.type()) {
    case Shape::Ball: return RegionDrawing::Sphere;
    case Shape::Capsule: return RegionDrawing::Capsule;
    case Shape::Plane:
    case Shape::Ellipsoid:
    case Shape::Cube: break;
    }
    return RegionDrawing::Element;
}

vtkSmartPointer<vtkPolyData> elementSurfaces(const std::vector<Ball>& balls, const std::vector<Rgb>& colours,
                                             int resolution, RegionDrawing which)
{
    vtkNew<vtkSphereSource> sphere;
    sphere->SetRadius(1.0);
    sphere->SetThetaResolution(resolution);
    sphere->SetPhiResolution(resolution);
    sphere->Update();
    vtkPolyData* unit = sphere->GetOutput();
    const vtkIdType perElement = unit->GetNumberOfPoints();

    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    vtkNew<vtkFloatArray> normals;
    normals->SetNumberOfComponents(3);
    normals->SetName("Normals");
    auto colourValues = colourArray("colour");
    vtkNew<vtkCellArray> polys;
    vtkNew<vtkIdList> cell;
    vtkIdType first = 0;
    for (size_t i = 0; i < balls.size(); ++i) {
        if (regionDrawing(balls[i]) != which)
            continue;
        const RegionMap map = regionMap(balls[i]);
        for (vtkIdType p = 0; p < perElement; ++p) {
            double u[3];
            unit->GetPoint(p, u);
            // The source's points are floats: on the unit sphere only to 1e-8, the surface not quite at R.
            const Vec3 unitPoint = Vec3(u[0], u[1], u[2]).normalized();
            const Vec3 at = map.point(unitPoint), n = map.normal(unitPoint);
            points->InsertNextPoint(at.data());
            normals->InsertNextTuple3(n.x(), n.y(), n.z());
            pushColour(colourValues, colours[i]);
        }
        vtkCellArray* triangles = unit->GetPolys();
        for (vtkIdType c = 0; c < triangles->GetNumberOfCells(); ++c) {
            triangles->GetCellAtId(c, cell);
            for (vtkIdType k = 0; k < cell->GetNumberOfIds(); ++k)
                cell->SetId(k, cell->GetId(k) + first);
            polys->InsertNextCell(cell);
        }
        first += perElement;
    }
    auto out = vtkSmartPointer<vtkPolyData>::New();
    out->SetPoints(points);
    out->SetPolys(polys);
    out->GetPointData()->SetNormals(normals);
    out->GetPointData()->AddArray(colourValues);
    return out;
}

vtkSmartPointer<vtkPolyData> elementOutlines(const std::vector<Ball>& balls, int resolution, RegionDrawing which)
{
    const int meridians = std::max(4, resolution), parallels = std::max(2, resolution / 2);
    auto unitAt = [&](int i, int j) {
        const double theta = 2 * std::numbers::pi * i / meridians, phi = std::numbers::pi * j / parallels;
        return Vec3(std::sin(phi) * std::cos(theta), std::sin(phi) * std::sin(theta), std::cos(phi));
    };
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    vtkNew<vtkCellArray> lines;
    for (const Ball& b : balls) {
        if (regionDrawing(b) != which)
            continue;
        const RegionMap map = regionMap(b);
        auto polyline = [&](int count, auto unitOf) {
            lines->InsertNextCell(count);
            for (int k = 0; k < count; ++k)
                lines->InsertCellPoint(points->InsertNextPoint(map.point(unitOf(k)).data()));
        };
        for (int j = 1; j < parallels; ++j)
            polyline(meridians + 1, [&](int i) { return unitAt(i % meridians, j); });
        for (int i = 0; i < meridians; ++i)
            polyline(parallels + 1, [&](int j) { return unitAt(i, j); });
    }
    auto out = vtkSmartPointer<vtkPolyData>::New();
    out->SetPoints(points);
    out->SetLines(lines);
    return out;
}

} // namespace mv::ui
