#include "ui/octree_actors.h"

#include "ui/vtk_building.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <array>

namespace mv::ui {

namespace {

// The 8 corners of a box in VTK hexahedron order, its faces and its edges by corner.
std::array<Vec3, 8> corners(const Box& b)
{
    return {Vec3(b.lo.x(), b.lo.y(), b.lo.z()), Vec3(b.hi.x(), b.lo.y(), b.lo.z()), Vec3(b.hi.x(), b.hi.y(), b.lo.z()),
            Vec3(b.lo.x(), b.hi.y(), b.lo.z()), Vec3(b.lo.x(), b.lo.y(), b.hi.z()), Vec3(b.hi.x(), b.lo.y(), b.hi.z()),
            Vec3(b.hi.x(), b.hi.y(), b.hi.z()), Vec3(b.lo.x(), b.hi.y(), b.hi.z())};
}
constexpr int kFaces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
constexpr int kEdges[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6},
                               {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};

// One actor's polydata as it is filled, with the octree cell behind each of its cells.
struct CellSink {
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> cells;
    std::vector<int> owner;

    void addFaces(const Box& box, int cell)
    {
        const vtkIdType base = addCorners(box);
        for (const auto& f : kFaces) {
            const vtkIdType ids[4] = {base + f[0], base + f[1], base + f[2], base + f[3]};
            cells->InsertNextCell(4, ids);
            owner.push_back(cell);
        }
    }
    void addEdges(const Box& box, int cell)
    {
        const vtkIdType base = addCorners(box);
        for (const auto& e : kEdges) {
            const vtkIdType ids[2] = {base + e[0], base + e[1]};
            cells->InsertNextCell(2, ids);
            owner.push_back(cell);
        }
    }
    vtkIdType addCorners(const Box& box)
    {
        const vtkIdType base = points->GetNumberOfPoints();
        for (const Vec3& v : corners(box))
            points->InsertNextPoint(v.data());
        return base;
    }
    void into(vtkActor* actor, bool faces, std::vector<int>& map)
    {
        vtkNew<vtkPolyData> data;
        data->SetPoints(points);
        faces ? data->SetPolys(cells) : data->SetLines(cells);
        setPolyInput(actor, data);
        map = std::move(owner);
    }
};

} // namespace

OctreeActors::OctreeActors(vtkRenderer* renderer) : inside_(makeActor()), frontier_(makeActor()), outside_(makeActor())
{
    for (vtkActor* a : actors())
        renderer->AddActor(a);
    inside_->GetProperty()->SetEdgeVisibility(true);
    inside_->GetProperty()->SetEdgeColor(0.08, 0.22, 0.45);
    setColour(inside_, kInsideColour);
    frontier_->GetProperty()->SetLineWidth(1.5);
    frontier_->GetProperty()->LightingOff();
    setColour(frontier_, kUndeterminedColour);
    outside_->GetProperty()->SetOpacity(0.5);
    outside_->GetProperty()->LightingOff();
    setColour(outside_, kOutsideColour);
}

void OctreeActors::setCells(const OctreeRecord& octree, int depthLimit)
{
    octree_ = &octree;
    depthLimit_ = depthLimit;
    dirty_ = true;
}

void OctreeActors::show(const LayerSet& layers)
{
    const bool shown = layers[Layer::Octree] || layers[Layer::OutsideCells];
    if (shown && dirty_)
        build();
    inside_->SetVisibility(layers[Layer::Octree]);
    frontier_->SetVisibility(layers[Layer::Octree]);
    outside_->SetVisibility(layers[Layer::OutsideCells]);
}

void OctreeActors::build()
{
    dirty_ = false;
    CellSink inside, frontier, outside;
    const auto& cells = octree_ ? octree_->cells : std::vector<OctreeCell>{};
    for (size_t k = 0; k < cells.size(); ++k) {
        const OctreeCell& c = cells[k];
        if (c.level > depthLimit_)
            continue;
        if (c.state == CellState::Inside)
            inside.addFaces(c.box, int(k));
        else if (c.state == CellState::Outside)
            outside.addEdges(c.box, int(k));
        else if (!c.split || c.level == depthLimit_)
            frontier.addEdges(c.box, int(k));
    }
    inside.into(inside_, true, insideCell_);
    frontier.into(frontier_, false, frontierCell_);
    outside.into(outside_, false, outsideCell_);
}

int OctreeActors::cellAt(const vtkActor* actor, long long id) const
{
    const std::vector<int>* map = actor == inside_.Get()     ? &insideCell_
                                  : actor == frontier_.Get() ? &frontierCell_
                                  : actor == outside_.Get()  ? &outsideCell_
                                                             : nullptr;
    if (!map || id < 0 || size_t(id) >= map->size())
        return -1;
    return (*map)[size_t(id)];
}

} // namespace mv::ui
