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
        s.depth = 6; // the octree picture's: about 20k cells at drops-38, a few ms; never the reported volume's
        return s;
    }();
    // The window's V: certified bounds refined until (upper - lower) / 2 <= relError * lower (VolumeWorker).
    double relError = 1e-3;
    int maxRecordedDepth = 7; // the octree layer and the cell counts stop here (memory and drawing)
    size_t maxRecordedCells = 2'000'000;
    bool surface = false;     // extract the isosurface (the window asks while its layer is on)
    int meshResolution = 64;  // isosurface grid cells along the longest axis
    bool checkMesh = true;    // CGAL's volume of the mesh, for the status bar
    bool recordOctree = true; // the octree's cells for its layers and panel; false: the root cell only
    // Whether the snapshot measures a volume itself: only a preview does (one pass at the picture's depth); a
    // full frame's V is certified apart (VolumeWorker).
    bool measureVolume = true;
    WeightScheme weights = WeightScheme::Walks; // local mode's duties (Sect. 4.2): walk counts or hop classes
    Control control = Control::RQ; // what mu scales: R and q (the paper), q alone (Murta and Miller) or R alone
};

// A cheaper picture while the mouse drags a ball: one pass at the picture's depth without certified bounds
// and with the linear leaf rule, or no volume when the frame's sets come solved (solved: the re-solved drag or
// the preserved series' frame, whose measured total stands for it), a surface half as fine without CGAL's
// check, and the octree's cells only while a layer shows them. The window marks its figures as a preview,
// and draws the full frame when the drag ends.
ViewParameters previewParameters(ViewParameters parameters, bool octreeShown, bool solved);

// A full frame: everything but the volume, which the window certifies in the background.
ViewParameters fullFrameParameters(ViewParameters parameters);

// The scene's window settings (or the defaults when it has none) in place of those of parameters; the rest of
// parameters (layers, weights, control, mesh resolution) is kept.
ViewParameters withWindowSettings(ViewParameters parameters, const std::optional<WindowSettings>& settings);
// The part of parameters a scene file keeps.
WindowSettings windowSettingsOf(const ViewParameters& parameters);

// The scene's preserve block with the window's choices of weights and control on top.
PreserveOptions preserveOptionsFor(const Scene& scene, const ViewParameters& parameters);

} // namespace mv::ui
