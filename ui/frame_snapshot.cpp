#include "ui/frame_snapshot.h"

#include "field/field.h"
#include "field/kernel.h"
#include "volume/error_control.h"

#ifdef METAVOL_WITH_MESH
#include "mesh/cgal_mesh_check.h"
#include "mesh/isosurface.h"
#endif

#include <algorithm>
#include <chrono>

namespace mv::ui {

LayerSet firstLayers()
{
    LayerSet layers;
    layers[Layer::Influence] = false;
    layers[Layer::Surface] = layerAvailable(Layer::Surface);
    return layers;
}

bool surfaceAvailable()
{
#ifdef METAVOL_WITH_MESH
    return true;
#else
    return false;
#endif
}

FrameSnapshot computeSnapshot(const Scene& scene, int frame, const ViewParameters& parameters,
                              const std::vector<Ball>* balls)
{
    const auto start = std::chrono::steady_clock::now();
    FrameSnapshot s;
    s.frame = std::clamp(frame, 0, std::max(0, scene.animation.frames - 1));
    s.balls = balls ? *balls : scene.ballsAtFrame(s.frame);
    s.graph = buildMetaballGraph(s.balls);
    s.sets = connectedComponents(s.graph);
    s.setOf = blockIndex(s.sets, s.balls.size());

    const Field field(s.balls, kernelByName(scene.kernel), scene.threshold);
    SubdivisionOptions recorded = parameters.subdivision;
    if (!parameters.recordOctree)
        recorded.depth = 0; // the root cube alone: the cube layer and the camera still need it
    else if (parameters.relError <= 0)
        recorded.depth = std::min(recorded.depth, parameters.maxRecordedDepth);
    else
        recorded.depth = std::min(6, parameters.maxRecordedDepth);
    recorded.eps = 0;
    recorded.placement = paperPlacement();
    s.leaf = recorded.leaf;
    if (!s.balls.empty()) {
        s.octree = recordOctree(field, recorded, parameters.maxRecordedCells);
        moveToScene(s.octree);
        s.octreeRoot = sceneRoot(s.octree.result.lattice);
    }

    if (s.balls.empty()) {
        s.volume = {};
    } else if (parameters.relError > 0) {
        ErrorControlOptions control;
        control.relError = parameters.relError;
        const ControlledVolume c = refineToRelativeError(field, parameters.subdivision, control);
        s.volume = c.result;
        s.volume.volume = c.estimate.volume;
        s.volume.lower = c.estimate.lower;
        s.volume.upper = c.estimate.upper;
        s.estimatedError = c.estimate.estimatedError;
    } else {
        s.volume = subdivisionVolume(field, parameters.subdivision);
    }

    int deepest = 0;
    for (const OctreeCell& c : s.octree.cells)
        deepest = std::max(deepest, c.level);
    s.levels.assign(s.octree.cells.empty() ? 0 : size_t(deepest) + 1, {});
    for (const OctreeCell& c : s.octree.cells) {
        LevelCounts& l = s.levels[size_t(c.level)];
        if (c.split)
            ++l.split;
        else if (c.state == CellState::Inside)
            ++l.inside;
        else if (c.state == CellState::Outside)
            ++l.outside;
        else
            ++l.undetermined;
    }
#ifdef METAVOL_WITH_MESH
    if (parameters.surface && !s.balls.empty()) {
        const auto surfaceStart = std::chrono::steady_clock::now();
        IsosurfaceOptions options;
        options.grid.resolution = std::max(8, parameters.meshResolution);
        options.normals = true;
        Isosurface iso = extractIsosurface(field, options);
        if (parameters.checkMesh)
            s.cgalVolume = cgalMeshCheck(iso.mesh).volume;
        s.surfacePoints = std::move(iso.mesh.points);
        s.surfaceTriangles = std::move(iso.mesh.triangles);
        s.surfaceNormals = std::move(iso.mesh.normals);
        s.hasSurface = true;
        s.surfaceSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - surfaceStart).count();
    }
#endif
    s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return s;
}

} // namespace mv::ui
