#pragma once
#include "ui/frame_snapshot.h"
#include "ui/view_parameters.h"

#include <vtkSmartPointer.h>

#include <vector>

class vtkActor;
class vtkRenderer;

namespace mv::ui {

// The octree's layers: inside cells as faces, the undetermined frontier as orange edges, outside cells as
// grey edges. Tens of thousands of cells: built only while a layer shows them (a drag redraws at every move).
class OctreeActors {
public:
    explicit OctreeActors(vtkRenderer* renderer);

    // The cells to draw and the level the subdivision is shown at: inside and outside cells of levels <=
    // limit, and the undetermined cells at the limit. Built at the next show() that needs them.
    void setCells(const OctreeRecord& octree, int depthLimit);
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
    int depthLimit_ = 1 << 20;
    bool dirty_ = true;
    // Polydata cell -> octree cell, per actor, for picking.
    std::vector<int> insideCell_, frontierCell_, outsideCell_;
};

} // namespace mv::ui
