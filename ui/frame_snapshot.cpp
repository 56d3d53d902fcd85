#include "ui/frame_snapshot.h"

#include "error.h"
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
    try {
        s.graph = buildMetaballGraph(s.balls);
        s.sets = connectedComponents(s.graph);
    } catch (const BudgetError& e) {
        // Too many overlaps to draw (thousands of coincident balls): the frame goes on without edges, with
        // its sets found without storing any, and says why.
        s.graph.balls = s.balls.size();
        s.graph.neighbours.assign(s.balls.size(), {});
        s.sets = connectedComponents(s.balls);
        s.notice = std::string("graph edges not drawn: ") + e.what();
    }
    s.setOf = blockIndex(s.sets, s.balls.size());

    const Field field(s.balls, kernelByName(scene.kernel), scene.threshold);
    const SubdivisionOptions recorded = pictureOptions(parameters.subdivision, parameters.recordOctree,
                                                       parameters.relError > 0, parameters.maxRecordedDepth);
    s.leaf = recorded.leaf;
    OctreePicture picture = recordPicture(field, recorded, parameters.maxRecordedCells);
    s.octree = std::move(picture.octree);
    s.octreeRoot = picture.root;
    s.levels = std::move(picture.levels);

    const ReportedVolume reported = reportedVolume(field, parameters.subdivision, parameters.relError);
    s.volume = reported.result;
    s.estimatedError = reported.estimatedError;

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
