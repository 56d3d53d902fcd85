#pragma once
#include "graph/metaball_graph.h"
#include "scene/scene.h"
#include "ui/view_parameters.h"
#include "volume/octree_picture.h"
#include "work_meter.h"

#include <array>
#include <atomic>
#include <optional>
#include <string>
#include <vector>

namespace mv::ui {

// Everything the view and the panels draw for one frame: core results only, as plain structs, so a
// picture can be redrawn without recomputing.
struct FrameSnapshot {
    int frame = 0;
    std::vector<Ball> balls;
    MetaballGraph graph;
    Partition sets;                      // connected components (Sect. 4.1)
    std::vector<uint32_t> setOf;         // ball -> index in sets
    VolumeResult volume;                 // at the parameters' depth or relative error (volume, lower and upper: the
                                         // error control's estimate and certified bounds)
    double estimatedError = -1;          // with a relative error target; -1 otherwise
    OctreeRecord octree;                 // as pictureOptions records it, with the cells' boxes in scene coordinates
    Box octreeRoot;                      // the recorded octree's root cube, in scene coordinates
    LeafRule leaf = LeafRule::Quadratic; // the rule behind the octree's leaf fractions
    std::vector<RecordedLevel> levels;
    double seconds = 0;      // computing this snapshot
    bool volumeKnown = true; // false when the frame's budget or Cancel stopped the volume before it was known, or a
                             // preview shows its sets' solved total instead (ViewParameters::measureVolume)
    // What the frame left out and why, a line each ("graph edges not drawn: ..."); empty if nothing.
    std::string notice;

    // The isosurface {F = 0} when asked for and the mesh module is built: triangles as plain arrays.
    bool hasSurface = false;
    std::vector<float> surfacePoints;       // x y z per point
    std::vector<uint32_t> surfaceTriangles; // three point indices per triangle, outward
    std::vector<float> surfaceNormals;      // per point, outward
    std::optional<double> cgalVolume;       // CGAL's volume of the mesh, when it is closed
    double surfaceSeconds = 0;
};

// Whether this build can extract isosurfaces (the mesh module is linked).
bool surfaceAvailable();

// Whether the view offers this layer in this build: the isosurface needs the mesh module.
inline bool layerAvailable(Layer layer)
{
    return layer != Layer::Surface || surfaceAvailable();
}

// The layers of the window's first picture: the liquid, the thing MetaVol is about, with the centres, the
// graph and the cube; the influence spheres would hide it.
LayerSet firstLayers();

// A 25th of the command line's default (2e8 kernel terms): each part of a frame stays within a second or two.
constexpr uint64_t kFrameTermBudget = kDefaultTermBudget / 25;

// The work budget of one frame: the octree picture, the volume and the isosurface each get their
// own share of kernel terms, so that one costly part cannot leave the others without, and a stop request
// (Cancel) reaches all three. A part its budget or Cancel stops is left out of the snapshot and named in its
// notice; the frame is still drawn.
class FrameWork {
public:
    explicit FrameWork(uint64_t termsPerPart = kFrameTermBudget);
    void requestStop();
    uint64_t terms() const { return picture.terms() + volume.terms() + surface.terms(); }

    enum class Stage { Graph, Picture, Volume, Surface };
    std::atomic<Stage> stage{Stage::Graph}; // what is being computed, for a progress dialog

    WorkMeter picture, volume, surface;
};

// Computes a frame's snapshot of the scene; throws InputError on an unknown kernel. balls (may be null)
// replaces the frame's keyframed balls, e.g. by the ones preservation adjusted. Without work, nothing is
// metered.
FrameSnapshot computeSnapshot(const Scene& scene, int frame, const ViewParameters& parameters,
                              const std::vector<Ball>* balls = nullptr, FrameWork* work = nullptr);

} // namespace mv::ui
