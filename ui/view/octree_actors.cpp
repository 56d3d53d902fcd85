#include "ui/view/octree_actors.h"

#include "ui/view/layer.h"
#include "ui/view/vtk_building.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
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
    vtkSmartPointer<vtkUnsignedCharArray> colours = colourArray("colour");
    std::vector<int> owner;

    void addFaces(const Box& box, int cell, const Rgb& colour)
    {
        const vtkIdType base = addCorners(box);
        for (const auto& f : kFaces) {
            const vtkIdType ids[4] = {base + f[0], base + f[1], base + f[2], base + f[3]};
            cells->InsertNextCell(4, ids);
            pushColour(colours, colour);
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
        if (faces) {
            // Each face in its cell's shade.
            data->GetCellData()->AddArray(colours);
            auto* mapper = static_cast<vtkPolyDataMapper*>(actor->GetMapper());
            mapper->SetScalarModeToUseCellFieldData();
            mapper->SelectColorArray("colour");
            mapper->SetColorModeToDirectScalars();
            mapper->ScalarVisibilityOn();
        }
        map = std::move(owner);
    }
};

} // namespace

OctreeActors::OctreeActors(vtkRenderer* renderer) : inside_(makeActor()), frontier_(makeActor()), outside_(makeActor())
{
    for (vtkActor* a : actors())
        renderer->AddActor(a);
    // Thin light edges: at the finest levels a cell is a few pixels wide, and dark edges would paint every
    // level the same dark blue; the shade tells the level, the edges only where one cell ends.
    inside_->GetProperty()->SetEdgeVisibility(true);
    inside_->GetProperty()->SetEdgeColor(0.55, 0.68, 0.85);
    inside_->GetProperty()->SetLineWidth(0.5);
    // Mostly ambient: a face's shade is its level, and the light's angle should not darken it into another.
    inside_->GetProperty()->SetAmbient(0.5);
    inside_->GetProperty()->SetDiffuse(0.55);
    setColour(inside_, kInsideColour);
    frontier_->GetProperty()->SetLineWidth(1.5);
    frontier_->GetProperty()->LightingOff();
    setColour(frontier_, kUndeterminedColour);
    outside_->GetProperty()->SetOpacity(0.5);
    outside_->GetProperty()->LightingOff();
    setColour(outside_, kOutsideColour);
}

void OctreeActors::setCells(const OctreeRecord& octree, const Box& extent, int depthLimit)
{
    octree_ = &octree;
    extent_ = extent;
    depthLimit_ = depthLimit;
    dirty_ = true;
}

void OctreeActors::setSection(const SectionPlane& section)
{
    section_ = section;
    dirty_ = true;
}

void OctreeActors::show(const LayerSet& layers)
{
    if (layers.octree() && dirty_)
        build();
    inside_->SetVisibility(layers[Layer::Octree]);
    frontier_->SetVisibility(layers[Layer::Octree]);
    outside_->SetVisibility(layers[Layer::OutsideCells]);
}

void OctreeActors::build()
{
    dirty_ = false;
    CellSink inside, frontier, outside;
    if (!octree_)
        return;
    const auto [coarsest, finest] = insideLevels(*octree_, depthLimit_);
    const auto& cells = octree_->cells;
    for (size_t k = 0; k < cells.size(); ++k) {
        const OctreeCell& c = cells[k];
        const bool frontierCell = c.state == CellState::Undetermined && (!c.split || c.level == depthLimit_);
        Box box = c.box;
        if (c.level > depthLimit_ || (c.state == CellState::Undetermined && !frontierCell) ||
            !keptPart(section_, extent_, box))
            continue;
        if (c.state == CellState::Inside)
            inside.addFaces(box, int(k), insideShade(c.level, coarsest, finest));
        else if (c.state == CellState::Outside)
            outside.addEdges(box, int(k));
        else
            frontier.addEdges(box, int(k));
    }
    inside.into(inside_, true, insideCell_);
    frontier.into(frontier_, false, frontierCell_);
    outside.into(outside_, false, outsideCell_);
}

std::pair<int, int> insideLevels(const OctreeRecord& octree, int depthLimit)
{
    int coarsest = 1 << 20, finest = -1;
    for (const OctreeCell& c : octree.cells)
        if (c.state == CellState::Inside && c.level <= depthLimit) {
            coarsest = std::min(coarsest, c.level);
            finest = std::max(finest, c.level);
        }
    return finest < 0 ? std::pair{0, 0} : std::pair{coarsest, finest};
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
