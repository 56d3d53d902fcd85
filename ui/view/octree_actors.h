#pragma once
#include "ui/frame/frame_snapshot.h"
#include "ui/frame/view_parameters.h"
#include "ui/view/layer.h"
#include "ui/view/section_plane.h"

#include <vtkSmartPointer.h>

#include <utility>
#include <vector>

class vtkActor;
class vtkRenderer;

namespace mv::ui {

// The octree's layers: inside cells as faces shaded by level (lighter as coarser), the undetermined frontier
// as orange edges, outside cells as grey edges, all cut by the section plane when there is one. Tens of
// thousands of cells: built only while a layer shows them (a drag redraws at every move).
class OctreeActors {
public:
    explicit OctreeActors(vtkRenderer* renderer);

    // The cells to draw and the level the subdivision is shown at: inside and outside cells of levels <=
    // limit, and the undetermined cells at the limit. Built at the next show() that needs them.
    // extent: what the section's position is a fraction of (SectionPlane).
    void setCells(const OctreeRecord& octree, const Box& extent, int depthLimit);
    void setSection(const SectionPlane& section);
    void show(const LayerSet& layers);
    // The octree cell (index into the record's cells) drawn as polydata cell `id` of `actor`, or -1.
    int cellAt(const vtkActor* actor, long long id) const;
    std::vector<vtkActor*> actors() const { return {inside_, frontier_, outside_}; }

private:
    void build();

    vtkSmartPointer<vtkActor> inside_;
    vtkSmartPointer<vtkActor> frontier_;
    vtkSmartPointer<vtkActor> outside_;
    const OctreeRecord* octree_ = nullptr;
    Box extent_;
    int depthLimit_ = 1 << 20;
    SectionPlane section_;
    bool dirty_ = true;
    // Polydata cell -> octree cell, per actor, for picking.
    std::vector<int> insideCell_, frontierCell_, outsideCell_;
};

// The coarsest and finest levels of the inside cells drawn at this depth limit; {0, 0} when there are none.
std::pair<int, int> insideLevels(const OctreeRecord& octree, int depthLimit);

} // namespace mv::ui
