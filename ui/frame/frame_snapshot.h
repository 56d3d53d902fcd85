#pragma once
#include "graph/metaball_graph.h"
#include "mesh/triangle_mesh.h"
#include "scene/scene.h"
#include "volume/octree_picture.h"
#include "volume/octree_volume.h"

#include <array>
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
    VolumeResult volume;                 // measured when the parameters ask (a preview's, at the picture's depth)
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

    // The isosurface {F = 0} when asked for, with outward normals.
    bool hasSurface = false;
    TriangleMesh surface;
    std::optional<double> cgalVolume; // CGAL's volume of the mesh, when it is closed
    double meshError = -1;            // how far that may be from the liquid's (ExtractionError::expected); -1 unknown
    double surfaceSeconds = 0;
};

} // namespace mv::ui
