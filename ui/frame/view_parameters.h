#pragma once
#include "graph/weights.h"
#include "preserve/animation.h"
#include "preserve/mu_solver.h"
#include "volume/octree_volume.h"

namespace mv::ui {

// What the window computes for a frame; not part of the scene file.
struct ViewParameters {
    SubdivisionOptions subdivision = [] {
        SubdivisionOptions s;
        s.depth = 6; // interactive at drops-38: about 20k cells, a few ms
        return s;
    }();
    double relError = 0;      // > 0: refine the volume until this estimated relative error (depth ignored)
    int maxRecordedDepth = 7; // the octree layer and the cell counts stop here (memory and drawing)
    size_t maxRecordedCells = 2'000'000;
    bool surface = false;      // extract the isosurface (the window asks while its layer is on)
    int meshResolution = 64;   // isosurface grid cells along the longest axis
    bool checkMesh = true;     // CGAL's volume of the mesh, for the status bar
    bool recordOctree = true;  // the octree's cells for its layers and panel; false: the root cell only
    bool measureVolume = true; // false: the frame's sets were just measured by the solver, whose total is shown
    WeightScheme weights = WeightScheme::Walks; // local mode's duties (Sect. 4.2): walk counts or hop classes
    Control control = Control::RQ; // what mu scales: R and q (the paper), q alone (Murta and Miller) or R alone
};

// A cheaper picture while the mouse drags a ball: the volume without certified bounds and with the linear
// leaf rule, or not measured again when the frame's sets come solved (solved: the re-solved drag or the
// preserved series' frame, whose measured total stands for it), a surface half as fine without CGAL's
// check, and the octree's cells only while a layer shows them. The window says so while it lasts, and
// draws the full frame when the drag ends.
ViewParameters previewParameters(ViewParameters parameters, bool octreeShown, bool solved);

// The scene's preserve block with the window's choices of weights and control on top.
PreserveOptions preserveOptionsFor(const Scene& scene, const ViewParameters& parameters);

} // namespace mv::ui
