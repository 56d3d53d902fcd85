#include "ui/frame_snapshot.h"

#include "error.h"
#include "field/field.h"
#include "field/kernel.h"
#include "number_text.h"
#include "volume/error_control.h"

#ifdef METAVOL_WITH_MESH
#include "mesh/cgal_mesh_check.h"
#include "mesh/extraction_cost.h"
#include "mesh/isosurface.h"
#endif

#include <algorithm>
#include <chrono>

namespace mv::ui {

namespace {
// What the frame budget's messages tell a user to do: the command line measures past it.
constexpr const char* kFrameBudgetOption = "the window's frame budget; metavol volume --term-budget goes further";
} // namespace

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

FrameWork::FrameWork(uint64_t termsPerPart)
    : picture(termsPerPart, kFrameBudgetOption), volume(termsPerPart, kFrameBudgetOption),
      surface(termsPerPart, kFrameBudgetOption)
{
}

void FrameWork::requestStop()
{
    picture.requestStop();
    volume.requestStop();
    surface.requestStop();
}

namespace {

void addNotice(FrameSnapshot& s, const std::string& line)
{
    s.notice += (s.notice.empty() ? "" : "\n") + line;
}

// Why a part of the frame stopped, in the window's words: Cancel, or the frame's budget and what goes further.
std::string stopText(const Error& e, const WorkMeter& meter, const char* further)
{
    if (dynamic_cast<const Interrupted*>(&e))
        return "stopped by Cancel";
    if (dynamic_cast<const BudgetError*>(&e))
        return e.what(); // refused before any work: its message has the prediction, not a count
    return "past the window's frame budget of " + human(double(meter.budget())) + " kernel terms for it (" +
           human(double(meter.terms())) + " summed); " + further + " goes further";
}

void computeGraph(FrameSnapshot& s)
{
    try {
        s.graph = buildMetaballGraph(s.balls);
        s.sets = connectedComponents(s.graph);
    } catch (const BudgetError& e) {
        // Too many overlaps to draw (thousands of coincident balls): the frame goes on without edges, with
        // its sets found without storing any, and says why.
        s.graph.balls = s.balls.size();
        s.graph.neighbours.assign(s.balls.size(), {});
        s.sets = connectedComponents(s.balls);
        addNotice(s, std::string("graph edges not drawn: ") + e.what());
    }
    s.setOf = blockIndex(s.sets, s.balls.size());
}

void computePicture(FrameSnapshot& s, const Field& field, const ViewParameters& parameters, WorkMeter* meter)
{
    SubdivisionOptions recorded = pictureOptions(parameters.subdivision, parameters.recordOctree,
                                                 parameters.relError > 0, parameters.maxRecordedDepth);
    s.leaf = recorded.leaf;
    recorded.meter = meter;
    OctreePicture picture;
    // Past the budget or on Cancel: the root cube alone, which the outline and the camera need.
    const auto rootOnly = [&](const Error& e) {
        picture =
            recordPicture(field, pictureOptions(parameters.subdivision, false, false, 0), parameters.maxRecordedCells);
        addNotice(s, "octree cells not drawn: " + stopText(e, *meter, "a smaller octree depth limit"));
    };
    try {
        picture = recordPicture(field, recorded, parameters.maxRecordedCells);
    } catch (const BudgetStop& e) {
        rootOnly(e);
    } catch (const Interrupted& e) {
        rootOnly(e);
    }
    s.octree = std::move(picture.octree);
    s.octreeRoot = picture.root;
    s.levels = std::move(picture.levels);
}

void computeVolume(FrameSnapshot& s, const Field& field, const ViewParameters& parameters, WorkMeter* meter)
{
    SubdivisionOptions options = parameters.subdivision;
    options.meter = meter;
    const auto unknown = [&](const Error& e) {
        s.volumeKnown = false;
        addNotice(s, "volume not computed: " + stopText(e, *meter, "metavol volume with --term-budget"));
    };
    try {
        const ReportedVolume reported = reportedVolume(field, options, parameters.relError);
        s.volume = reported.result;
        s.estimatedError = reported.estimatedError;
        if (!reported.converged)
            addNotice(s, "volume not converged: " + reported.stopReason);
    } catch (const BudgetStop& e) {
        unknown(e);
    } catch (const BudgetError& e) {
        unknown(e);
    } catch (const Interrupted& e) {
        unknown(e);
    }
}

#ifdef METAVOL_WITH_MESH
void computeSurface(FrameSnapshot& s, const Field& field, const ViewParameters& parameters, WorkMeter* meter)
{
    const auto start = std::chrono::steady_clock::now();
    IsosurfaceOptions options;
    options.grid.resolution = std::max(8, parameters.meshResolution);
    options.normals = true;
    if (meter) {
        const SampleGrid grid = sampleGrid(field.bounds(), options.grid);
        const double terms = predictExtractionTerms(field, grid);
        if (meter->stopRequested()) {
            addNotice(s, "isosurface not drawn: stopped by Cancel");
            return;
        }
        if (terms > double(meter->budget())) {
            addNotice(s, "isosurface not drawn: it would sum about " + human(terms) +
                             " kernel terms, past the window's frame budget of " + human(double(meter->budget())) +
                             "; a coarser mesh resolution, or metavol mesh with --term-budget, goes further");
            return;
        }
    }
    Isosurface iso = extractIsosurface(field, options);
    if (parameters.checkMesh)
        s.cgalVolume = cgalMeshCheck(iso.mesh).volume;
    s.surfacePoints = std::move(iso.mesh.points);
    s.surfaceTriangles = std::move(iso.mesh.triangles);
    s.surfaceNormals = std::move(iso.mesh.normals);
    s.hasSurface = true;
    s.surfaceSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
#endif

} // namespace

FrameSnapshot computeSnapshot(const Scene& scene, int frame, const ViewParameters& parameters,
                              const std::vector<Ball>* balls, FrameWork* work)
{
    const auto start = std::chrono::steady_clock::now();
    const auto stage = [&](FrameWork::Stage st) {
        if (work)
            work->stage = st;
    };
    FrameSnapshot s;
    s.frame = std::clamp(frame, 0, std::max(0, scene.animation.frames - 1));
    s.balls = balls ? *balls : scene.ballsAtFrame(s.frame);
    computeGraph(s);
    const Field field(s.balls, kernelByName(scene.kernel), scene.threshold);
    stage(FrameWork::Stage::Picture);
    computePicture(s, field, parameters, work ? &work->picture : nullptr);
    stage(FrameWork::Stage::Volume);
    if (parameters.measureVolume)
        computeVolume(s, field, parameters, work ? &work->volume : nullptr);
    else
        s.volumeKnown = false;
#ifdef METAVOL_WITH_MESH
    stage(FrameWork::Stage::Surface);
    if (parameters.surface && !s.balls.empty())
        computeSurface(s, field, parameters, work ? &work->surface : nullptr);
#endif
    s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return s;
}

} // namespace mv::ui
